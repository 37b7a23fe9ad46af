#include "Liggghts.h"

#include <atom.h>
#include <fix.h>
#include <input.h>
#include <lammps.h>
#include <modify.h>
#include <update.h>

#include "core/Error.h"
#include "io/Checksum.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tabletsim::dem {

namespace {

Particles sortedByTag(const Particles& raw) {
    std::vector<std::size_t> order(raw.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto i, auto j) { return raw.tag[i] < raw.tag[j]; });
    Particles all = raw;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        all.tag[k] = raw.tag[i];
        all.type[k] = raw.type[i];
        all.radius[k] = raw.radius[i];
        all.mass[k] = raw.mass[i];
        for (int d = 0; d < 3; ++d) {
            all.x[3 * k + d] = raw.x[3 * i + d];
            all.v[3 * k + d] = raw.v[3 * i + d];
            all.f[3 * k + d] = raw.f[3 * i + d];
            all.omega[3 * k + d] = raw.omega[3 * i + d];
        }
    }
    return all;
}

} // namespace

void Liggghts::Deleter::operator()(LAMMPS_NS::LAMMPS* p) const {
    delete p;
}

Liggghts::Liggghts(MPI_Comm comm, const std::filesystem::path& logFile) : comm_(comm) {
    const std::string log = logFile.string();
    // Not "-screen none": it crashes when an STL is read (DESIGN.md §5); the screen pointer
    // is switched instead.
    std::vector<std::string> args{"liggghts", "-log", log, "-echo", "none"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    lmp_.reset(new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), comm_));
    screen_ = lmp_->screen;
}

Liggghts::~Liggghts() {
    if (lmp_) lmp_->screen = screen_; // LAMMPS closes what it opened
}

void Liggghts::command(const std::string& line) {
    script_.push_back(line);
    execute(line);
}

void Liggghts::execute(const std::string& line) {
    // Commands always see the screen: reading an STL without one crashes.
    lmp_->screen = screen_;
    lmp_->input->one(line.c_str());
}

void Liggghts::commands(const std::vector<std::string>& lines) {
    for (const auto& l : lines) command(l);
}

void Liggghts::run(long long steps, bool setup) {
    const bool pre = setup || !setUp_;
    const std::string line = "run " + std::to_string(steps) + (pre ? " post no" : " pre no post no");
    // Runs are not part of the saved script (it records the set-up); the log has them.
    lmp_->screen = quietRuns_ && !pre ? nullptr : screen_; // a set-up may read meshes
    lmp_->input->one(line.c_str());
    lmp_->screen = screen_;
    setUp_ = true;
}

void Liggghts::screenOn(bool on) {
    quietRuns_ = !on;
}

double Liggghts::fixVector(const std::string& fixId, int index) const {
    const int i = lmp_->modify->find_fix(fixId.c_str());
    if (i < 0) throw Error("LIGGGHTS has no fix '" + fixId + "'");
    return lmp_->modify->fix[i]->compute_vector(index);
}

long long Liggghts::particleCount() const {
    return static_cast<long long>(lmp_->atom->natoms);
}

long long Liggghts::step() const {
    return static_cast<long long>(lmp_->update->ntimestep);
}

double Liggghts::maxSpeed() const {
    const auto& a = *lmp_->atom;
    double local = 0;
    for (int i = 0; i < a.nlocal; ++i) {
        const double* v = a.v[i];
        local = std::max(local, v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
    double global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return std::sqrt(global);
}

double Liggghts::rmsSpeed() const {
    const auto& a = *lmp_->atom;
    double local[2] = {0, static_cast<double>(a.nlocal)}, global[2] = {0, 0};
    for (int i = 0; i < a.nlocal; ++i)
        local[0] += a.v[i][0] * a.v[i][0] + a.v[i][1] * a.v[i][1] + a.v[i][2] * a.v[i][2];
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, comm_);
    return global[1] > 0 ? std::sqrt(global[0] / global[1]) : 0.0;
}

double Liggghts::maxTop() const {
    const auto& a = *lmp_->atom;
    double local = -1e300;
    for (int i = 0; i < a.nlocal; ++i) local = std::max(local, a.x[i][2] + a.radius[i]);
    double global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return global;
}

long long Liggghts::countOutside(double radius) const {
    const auto& a = *lmp_->atom;
    long long local = 0;
    for (int i = 0; i < a.nlocal; ++i) local += a.x[i][0] * a.x[i][0] + a.x[i][1] * a.x[i][1] > radius * radius;
    long long global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    return global;
}

std::string particleHash(const Particles& p) {
    io::Fnv1a64 h;
    h.update(p.tag.data(), p.tag.size() * sizeof(std::int32_t));
    h.update(p.x.data(), p.x.size() * sizeof(double));
    h.update(p.v.data(), p.v.size() * sizeof(double));
    h.update(p.radius.data(), p.radius.size() * sizeof(double));
    return io::hex(h.value());
}

Particles Liggghts::gather() const {
    const auto& a = *lmp_->atom;
    const int n = a.nlocal;
    Particles local;
    for (int i = 0; i < n; ++i) {
        local.tag.push_back(a.tag[i]);
        local.type.push_back(a.type[i]);
        for (int d = 0; d < 3; ++d) {
            local.x.push_back(a.x[i][d]);
            local.v.push_back(a.v[i][d]);
            local.f.push_back(a.f[i][d]);
            local.omega.push_back(a.omega[i][d]);
        }
        local.radius.push_back(a.radius[i]);
        local.mass.push_back(a.rmass[i]);
    }
    int rank = 0, size = 1;
    MPI_Comm_rank(comm_, &rank);
    MPI_Comm_size(comm_, &size);
    std::vector<int> counts(size), offsets(size);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
    int total = 0;
    for (int r = 0; r < size; ++r) {
        offsets[r] = total;
        total += counts[r];
    }
    const auto gatherInt = [&](const std::vector<std::int32_t>& in, std::vector<std::int32_t>& out) {
        out.resize(rank == 0 ? total : 0);
        MPI_Gatherv(in.data(), n, MPI_INT32_T, out.data(), counts.data(), offsets.data(), MPI_INT32_T, 0, comm_);
    };
    const auto gatherDouble = [&](const std::vector<double>& in, std::vector<double>& out, int k) {
        std::vector<int> c(size), o(size);
        for (int r = 0; r < size; ++r) {
            c[r] = k * counts[r];
            o[r] = k * offsets[r];
        }
        out.resize(rank == 0 ? std::size_t(k) * total : 0);
        MPI_Gatherv(in.data(), k * n, MPI_DOUBLE, out.data(), c.data(), o.data(), MPI_DOUBLE, 0, comm_);
    };
    Particles raw;
    if (size == 1) {
        raw = local;
    } else {
        gatherInt(local.tag, raw.tag);
        gatherInt(local.type, raw.type);
        gatherDouble(local.x, raw.x, 3);
        gatherDouble(local.v, raw.v, 3);
        gatherDouble(local.f, raw.f, 3);
        gatherDouble(local.omega, raw.omega, 3);
        gatherDouble(local.radius, raw.radius, 1);
        gatherDouble(local.mass, raw.mass, 1);
        if (rank != 0) return local;
    }
    return sortedByTag(raw);
}

Particles Liggghts::gatherAll() const {
    Particles all = gather();
    int size = 1;
    MPI_Comm_size(comm_, &size);
    if (size == 1) return all;
    long long n = static_cast<long long>(all.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm_);
    const auto share = [&](auto& v, std::size_t k, MPI_Datatype type) {
        v.resize(k * n);
        MPI_Bcast(v.data(), static_cast<int>(k * n), type, 0, comm_);
    };
    share(all.tag, 1, MPI_INT32_T);
    share(all.type, 1, MPI_INT32_T);
    share(all.x, 3, MPI_DOUBLE);
    share(all.v, 3, MPI_DOUBLE);
    share(all.f, 3, MPI_DOUBLE);
    share(all.omega, 3, MPI_DOUBLE);
    share(all.radius, 1, MPI_DOUBLE);
    share(all.mass, 1, MPI_DOUBLE);
    return all;
}

std::string Liggghts::script() const {
    std::string s = "# LIGGGHTS input generated by compactTablet from system/dem.yaml and system/compression.yaml\n"
                    "# (the set-up commands; the runs are chunked by compactTablet, see log.liggghts)\n";
    for (const auto& l : script_) s += l + '\n';
    return s;
}

} // namespace tabletsim::dem
