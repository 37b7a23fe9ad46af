#include "VesselFlow.h"

#include "RotatingPaddle.h"
#include "core/Error.h"
#include "coupling/ParticleOverlay.h"
#include "coupling/UnresolvedCoupling.h"
#include "geometry/Voxelise.h"
#include "io/StateFile.h"
#include "io/VtkWriters.h"
#include "lbm/Boundary.h"
#include "lbm/Halo.h"
#include "lbm/Kernels.h"
#include "lbm/MomentumExchange.h"

#include <algorithm>
#include <cmath>

namespace tabletsim::flow {

std::string stateFileName(int rank) { return "populations.r" + std::to_string(rank) + ".state"; }

double bytesPerCell(bool doublePrecision) {
    // Solver's members: field_ (19 per cell), fraction_ (float), flags_ (uint8_t).
    return 19.0 * (doublePrecision ? 8 : 4) + sizeof(float) + sizeof(std::uint8_t);
}

namespace {

template <class T>
class Solver final : public VesselFlow {
public:
    Solver(const FlowSetup& s, MPI_Comm comm)
        : setup_(s), comm_(comm), slab_(split(s, comm)), global_(s.lattice.box), local_(localBox(s, slab_)),
          field_({0, 0, 0}), halo_(slab_, comm, local_.n[0], local_.n[1]), paddle_(s.paddle, s.dims, local_) {
        MPI_Comm_rank(comm, &rank_);
        const auto& f = s.fluid;
        kernel_ = lbm::selectKernel<T>({f.collision, f.les, true, false});
        forcedKernel_ = lbm::selectKernel<T>({f.collision, f.les, true, true}); // unresolved particles' reaction
        params_.omega = 1.0 / s.units.tau;
        params_.magic = f.magicParameter > 0 ? f.magicParameter : 3.0 / 16.0;
        params_.smagorinsky = f.les ? f.smagorinskyConstant : 0.0;
        params_.zFirst = 1;
        params_.zEnd = slab_.count + 1;
        // Walls: everything outside the liquid space, the space above the surface included.
        fraction_ = insideFraction(s.vessel, local_, 4, s.lattice.fillHeight);
        for (float& e : fraction_) e = 1.0f - e;
        // The free-slip plane, when this rank holds the surface layer (its ghost above is fine).
        const int top = slab_.toLocal(s.lattice.surfaceLayer);
        if (slab_.owns(s.lattice.surfaceLayer)) surface_ = lbm::LinkPass(lbm::freeSlipLinks(local_.n, top), local_.n);
        axis_ = {-local_.origin[0] / local_.dx, -local_.origin[1] / local_.dx};
        paddle_.place(0.0, fraction_, flags_);
        classifyWalls(s.lattice.surfaceLayer);
        surfaceLocal_ = slab_.toLocal(s.lattice.surfaceLayer);
        // Cells deep inside the resting walls (a third of the box: the corners outside the
        // cylinder, below the bowl, the dead layer above) are not updated. The paddle's cells are
        // flagged turning: none of them counts as resting (the blade sweeps only liquid).
        rows_ = lbm::liveRows(fraction_, flags_, local_.n);
        params_.rows = rows_.data();
        // The populations last, once the geometry's temporaries are gone: they set the peak.
        field_ = lbm::FlowField<T>(local_.n);
    }

    void step(double angle, double omega, bool measureTorque, bool measureDissipation) override {
        paddle_.place(angle, fraction_, flags_);
        lbm::SolidField solid = solidField(omega * setup_.units.dt);
        const bool withParticles = !particles_.empty();
        if (withParticles) { // over the paddle where it is now; taken off again after the step
            overlay_->apply(particles_, fraction_, flags_, solid.spin, bodies_);
            solid = overlay_->solid(solid);
            particleLoads_ = overlay_->loads(field_, solid, params_);
        }
        lbm::KernelParameters params = params_;
        const bool withUnresolved = !unresolved_.empty();
        if (withUnresolved) {
            const double nu = (setup_.units.tau - 0.5) / 3.0;
            unresolvedLoads_ = unresolvedCoupling_->loads(field_, unresolved_, solid, params, nu);
            unresolvedCoupling_->forceInto(params);
        }
        const int z0 = params_.zFirst, z1 = params_.zEnd;
        lbm::SolidLoad paddle, wall;
        measureTorque = measureTorque || measureDissipation;
        if (measureDissipation) {
            const double watt = torqueUnit() / setup_.units.dt; // (N·m per lattice unit) per step
            const lbm::Dissipation d = lbm::viscousDissipation(field_, solid, params_);
            power_.viscous = d.fromStrain * watt;
            power_.viscousFromStress = d.fromStress * watt;
        }
        if (measureTorque) {
            paddle = lbm::psmLoad(field_, paddle_.cells(), solid, params, axis_[0], axis_[1]);
            wall = lbm::psmLoad(field_, wallPartial_, solid, params, axis_[0], axis_[1]);
            torque_ = paddle.torqueZ * torqueUnit();
            const double watt = torqueUnit() / setup_.units.dt;
            power_.input = paddle.work * watt;
            power_.solidTerm = (paddle.dissipation + wall.dissipation) * watt;
        }
        (withUnresolved ? forcedKernel_ : kernel_)(field_, params, solid);
        halo_.exchange(field_);
        surface_.apply(field_);
        if (measureTorque) {
            // What reached the liquid, read from the populations the next step collides.
            const auto links = [&](const std::vector<std::size_t>& covered) {
                return lbm::linkTorque(field_, covered, solid, axis_[0], axis_[1], z0, z1);
            };
            liquid_.paddle = (links(paddle_.cells()) - paddle.torqueZPartial) * torqueUnit();
            liquid_.wall = (links(wallCovered_) - wall.torqueZPartial) * torqueUnit();
            liquid_.surface = links(surfaceCovered_) * torqueUnit();
        }
        if (withParticles) overlay_->remove(fraction_, flags_);
    }
    void setParticles(const std::vector<FlowParticle>& particles, double kernelHalfWidth,
                      const std::vector<FlowBody>& bodies) override {
        const double dx = local_.dx, dt = setup_.units.dt;
        particles_.clear();
        bodies_.clear();
        for (const FlowBody& b : bodies) {
            coupling::Body q = b;
            for (int a = 0; a < 3; ++a) {
                q.centre[a] = (b.centre[a] - local_.origin[a]) / dx;
                q.envelopeCentre[a] = (b.envelopeCentre[a] - local_.origin[a]) / dx;
                q.velocity[a] = b.velocity[a] * dt / dx;
                q.spin[a] = b.spin[a] * dt;
            }
            q.envelopeRadius = b.envelopeRadius / dx;
            q.halfHeight = b.halfHeight / dx;
            q.gap = b.gap / dx;
            bodies_.push_back(q);
        }
        unresolved_.clear();
        order_.clear();
        for (const FlowParticle& p : particles) {
            coupling::Particle q;
            for (int a = 0; a < 3; ++a) {
                q.centre[a] = (p.centre[a] - local_.origin[a]) / dx;
                q.velocity[a] = p.velocity[a] * dt / dx;
                q.spin[a] = p.spin[a] * dt;
            }
            q.radius = p.radius / dx;
            q.body = p.body;
            if (p.body >= int(bodies.size()) || (p.body >= 0 && !p.resolved))
                throw Error("setParticles: a particle of body " + std::to_string(p.body) + " of " +
                            std::to_string(bodies.size()) + (p.resolved ? "" : ", unresolved"));
            auto& list = p.resolved ? particles_ : unresolved_;
            order_.push_back({p.resolved, list.size()});
            list.push_back(q);
        }
        // The per-cell arrays (16 bytes a cell for the overlay, 16 for the unresolved) only once
        // there are particles of that kind.
        if ((!particles_.empty() || !bodies_.empty()) && !overlay_)
            overlay_ = std::make_unique<coupling::ParticleOverlay>(local_.n, std::array<bool, 3>{false, false, false});
        if (!unresolved_.empty() && (!unresolvedCoupling_ || kernelHalfWidth != kernelHalfWidth_)) {
            unresolvedCoupling_ = std::make_unique<coupling::UnresolvedCoupling>(
                local_.n, std::array<bool, 3>{false, false, false}, kernelHalfWidth, comm_);
            kernelHalfWidth_ = kernelHalfWidth;
        }
        particleLoads_.assign(particles_.size() + bodies_.size(), {});
        unresolvedLoads_.assign(unresolved_.size(), {});
    }
    std::vector<FlowParticleLoad> particleLoads() const override {
        // Resolved loads are this rank's layers' shares (summed here); unresolved ones are the
        // same on every rank already (their sums were reduced in the step).
        std::vector<double> mine(6 * particleLoads_.size()), all(mine.size());
        for (std::size_t i = 0; i < particleLoads_.size(); ++i)
            for (int a = 0; a < 3; ++a) {
                mine[6 * i + a] = particleLoads_[i].force[a];
                mine[6 * i + 3 + a] = particleLoads_[i].torque[a];
            }
        MPI_Allreduce(mine.data(), all.data(), int(mine.size()), MPI_DOUBLE, MPI_SUM, comm_);
        // Lattice force (mass · cell / step²) → N: ρ_f dx⁴/dt²; torque one dx more.
        const double force = torqueUnit() / setup_.units.dx;
        std::vector<FlowParticleLoad> loads(order_.size() + bodies_.size());
        for (std::size_t k = 0; k < order_.size(); ++k) {
            const auto [resolved, i] = order_[k];
            for (int a = 0; a < 3; ++a) {
                loads[k].force[a] = (resolved ? all[6 * i + a] : unresolvedLoads_[i].force[a]) * force;
                loads[k].torque[a] = resolved ? all[6 * i + 3 + a] * torqueUnit() : 0.0;
            }
        }
        for (std::size_t b = 0; b < bodies_.size(); ++b) // after the resolved particles in particleLoads_
            for (int a = 0; a < 3; ++a) {
                const std::size_t i = particles_.size() + b;
                loads[order_.size() + b].force[a] = all[6 * i + a] * force;
                loads[order_.size() + b].torque[a] = all[6 * i + 3 + a] * torqueUnit();
            }
        return loads;
    }
    void placePaddle(double angle) override { paddle_.place(angle, fraction_, flags_); }
    long long steps() const override { return field_.steps(); }
    void setSteps(long long s) override { field_.setSteps(s); }
    double paddleTorque() const override {
        double torque = 0;
        MPI_Allreduce(&torque_, &torque, 1, MPI_DOUBLE, MPI_SUM, comm_);
        return torque;
    }
    LiquidTorques liquidTorques() const override {
        double in[3] = {liquid_.paddle, liquid_.wall, liquid_.surface}, out[3];
        MPI_Allreduce(in, out, 3, MPI_DOUBLE, MPI_SUM, comm_);
        return {out[0], out[1], out[2]};
    }
    LiquidPower liquidPower() const override {
        double in[4] = {power_.input, power_.solidTerm, power_.viscous, power_.viscousFromStress}, out[4];
        MPI_Allreduce(in, out, 4, MPI_DOUBLE, MPI_SUM, comm_);
        return {out[0], out[1], out[2], out[3]};
    }
    double liquidAngularMomentum() const override {
        const double mine = lbm::liquidAngularMomentum(field_, solidField(0.0), axis_[0], axis_[1], params_.zFirst,
                                                       params_.zEnd);
        double all = 0;
        MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, comm_);
        // Lattice (mass · cell² / step) → kg m²/s: ρ_f dx³ · dx² / dt.
        return all * setup_.fluid.density * std::pow(setup_.units.dx, 5) / setup_.units.dt;
    }

    FlowMeans means() const override {
        double ke = 0, volume = 0, mass = 0;
        const int nx = local_.n[0], ny = local_.n[1];
        // The density furthest from 1, per thread, then across threads and ranks; of equal ones
        // the first cell (so the report does not depend on the thread count).
        struct Extreme {
            double deviation = -1, rho = 1;
            std::size_t cell = 0;
            int x = 0, y = 0, z = 0;
            bool before(const Extreme& o) const {
                return deviation > o.deviation || (deviation == o.deviation && cell < o.cell);
            }
        } extreme;
#pragma omp parallel reduction(+ : ke, volume, mass)
        {
            Extreme mine;
#pragma omp for collapse(2) schedule(static) nowait
            for (int z = 1; z <= slab_.count; ++z)
                for (int y = 0; y < ny; ++y) {
                    const auto row = field_.arrivingRow(y, z);
                    const float* eps = fraction_.data() + local_.index(0, y, z);
                    // The watch looks at the cells the kernel updates below the surface: the
                    // skipped deep wall cells and the solid layer above only hold what they bounce
                    // back or pass on.
                    const lbm::RowSpan live = z <= surfaceLocal_ ? rows_[std::size_t(y) + std::size_t(ny) * z]
                                                                 : lbm::RowSpan{};
                    for (int x = 0; x < nx; ++x) {
                        double rho, j[3];
                        row.moments(x, rho, j);
                        const double w = 1.0 - eps[x];
                        ke += w * 0.5 * (j[0] * j[0] + j[1] * j[1] + j[2] * j[2]) / (rho * rho);
                        volume += w;
                        if (x < live.begin || x >= live.end) continue;
                        // NaN counts as furthest.
                        const double d = std::isnan(rho) ? INFINITY : std::abs(rho - 1.0);
                        if (d > mine.deviation) mine = {d, rho, local_.index(x, y, z), x, y, z};
                    }
                }
#pragma omp critical
            if (mine.before(extreme)) extreme = mine;
        }
        // The mass: every slot of the layers below the surface as stored, which at either parity
        // holds what streaming and collisions keep — what arrives at the layer above the surface
        // the free-slip pass sends down, and the bottom rank's ghost layer holds what is on its
        // way back from the deep wall below (a never-updated layer bounces back, two steps later).
        const int massFrom = slab_.first == 0 ? 0 : 1, massTo = std::min(surfaceLocal_, slab_.count);
        if (massTo >= massFrom) {
            const std::size_t begin = local_.index(0, 0, massFrom), end = local_.index(0, 0, massTo + 1);
            for (int i = 0; i < lbm::D3Q19::q; ++i) {
                const T* v = field_.slot(i);
#pragma omp parallel for reduction(+ : mass) schedule(static)
                for (std::size_t c = begin; c < end; ++c) mass += double(v[c]);
            }
            mass += double(end - begin); // the populations are stored shifted: ρ = 1 + Σ f
        }
        double in[3] = {ke, volume, mass}, out[3];
        MPI_Allreduce(in, out, 3, MPI_DOUBLE, MPI_SUM, comm_);
        const double c = setup_.units.dx / setup_.units.dt;
        FlowMeans m;
        m.kineticEnergy = out[1] > 0 ? out[0] / out[1] * c * c : 0.0;
        m.liquidVolume = out[1] * std::pow(setup_.units.dx, 3);
        m.mass = out[2];
        struct {
            double deviation;
            int rank;
        } mine{extreme.deviation, 0}, worst{};
        MPI_Comm_rank(comm_, &mine.rank);
        MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm_);
        double where[5] = {0, 0, 0, 0, 0};
        if (mine.rank == worst.rank) {
            const std::array<double, 3> at = centre(extreme.x, extreme.y, extreme.z);
            where[0] = extreme.rho;
            for (int a = 0; a < 3; ++a) where[1 + a] = at[std::size_t(a)];
            where[4] = fraction_[extreme.cell];
        }
        MPI_Bcast(where, 5, MPI_DOUBLE, worst.rank, comm_);
        m.extremeDensity = where[0];
        m.extremeAt = {where[1], where[2], where[3]};
        m.extremeSolidFraction = where[4];
        return m;
    }

    FlowSample sample(const std::array<double, 3>& p) const override {
        double v[4] = {0, 0, 0, 0}, out[4];
        int cell[3];
        for (int a = 0; a < 3; ++a) cell[a] = int(std::floor((p[a] - global_.origin[a]) / global_.dx));
        const bool inside = cell[0] >= 0 && cell[0] < global_.n[0] && cell[1] >= 0 && cell[1] < global_.n[1] &&
                            cell[2] >= 0 && cell[2] < global_.n[2];
        if (!inside) throw Error("probe point outside the lattice");
        if (slab_.owns(cell[2])) {
            double rho, u[3];
            moments(cell[0], cell[1], slab_.toLocal(cell[2]), rho, u);
            toSi(rho, u, v);
        }
        MPI_Allreduce(v, out, 4, MPI_DOUBLE, MPI_SUM, comm_);
        return {{out[0], out[1], out[2]}, out[3]};
    }

    std::array<double, 5> ringMean(double z0, double halfHeight, double r0, double r1) const override {
        double sum[6] = {0, 0, 0, 0, 0, 0}, out[6];
        forOwned([&](int x, int y, int z, std::size_t c) {
            const double cx = local_.origin[0] + (x + 0.5) * local_.dx, cy = local_.origin[1] + (y + 0.5) * local_.dx;
            const double cz = local_.origin[2] + (z + 0.5) * local_.dx, r = std::hypot(cx, cy);
            if (std::abs(cz - z0) > halfHeight || r < r0 || r > r1 || fraction_[c] > 0.0f) return;
            double rho, u[3], v[4];
            moments(x, y, z, rho, u);
            toSi(rho, u, v);
            const double er[2] = {cx / r, cy / r};
            sum[0] += v[0] * er[0] + v[1] * er[1];
            sum[1] += -v[0] * er[1] + v[1] * er[0];
            sum[2] += v[2];
            sum[3] += std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            sum[4] += v[3];
            sum[5] += 1;
        });
        MPI_Allreduce(sum, out, 6, MPI_DOUBLE, MPI_SUM, comm_);
        if (out[5] == 0) throw Error("the sampling ring holds no liquid cell: widen it or refine the lattice");
        return {out[0] / out[5], out[1] / out[5], out[2] / out[5], out[3] / out[5], out[4] / out[5]};
    }

    std::vector<std::array<double, 4>> radialSums(double z) const override {
        const double dx = global_.dx;
        const int bins = int(std::ceil(0.5 * setup_.dims.vesselDiameter / dx)) + 1;
        std::vector<double> sum(4 * std::size_t(bins), 0.0), out(sum.size());
        const int layer = int(std::floor((z - global_.origin[2]) / dx));
        if (layer >= 0 && layer < global_.n[2] && slab_.owns(layer)) {
            const int lz = slab_.toLocal(layer);
            for (int y = 0; y < local_.n[1]; ++y) {
                const auto row = field_.arrivingRow(y, lz);
                for (int x = 0; x < local_.n[0]; ++x) {
                    if (fraction_[local_.index(x, y, lz)] > 0.0f) continue;
                    const double cx = local_.origin[0] + (x + 0.5) * dx, cy = local_.origin[1] + (y + 0.5) * dx;
                    const double r = std::hypot(cx, cy);
                    const int b = int(r / dx);
                    if (b >= bins || r == 0) continue;
                    double rho, u[3], v[4];
                    row.moments(x, rho, u);
                    for (int a = 0; a < 3; ++a) u[a] /= rho;
                    toSi(rho, u, v);
                    double* s = sum.data() + 4 * std::size_t(b);
                    s[0] += (v[0] * cx + v[1] * cy) / r;
                    s[1] += (-v[0] * cy + v[1] * cx) / r;
                    s[2] += v[2];
                    s[3] += 1;
                }
            }
        }
        MPI_Allreduce(sum.data(), out.data(), int(out.size()), MPI_DOUBLE, MPI_SUM, comm_);
        auto bins4 = std::vector<std::array<double, 4>>(std::size_t(bins));
        for (std::size_t b = 0; b < bins4.size(); ++b)
            for (int k = 0; k < 4; ++k) bins4[b][std::size_t(k)] = out[4 * b + std::size_t(k)];
        return bins4;
    }

    void writeFields(const std::filesystem::path& pvti) const override {
        // In pieces of at most about 2 M cells (32 MiB of U and p): a 0.5 mm slab written whole
        // took 16 bytes a cell beyond what stepping holds (docs/performance.md, memory).
        const int nx = local_.n[0], ny = local_.n[1];
        const int perPiece = std::max(1, (1 << 21) / (nx * ny));
        std::vector<io::CellBox> pieces;
        for (int z = 0; z < slab_.count; z += perPiece)
            pieces.push_back({{0, 0, slab_.first + z}, {nx, ny, slab_.first + std::min(slab_.count, z + perPiece)}});
        std::vector<float> U, p;
        const auto fieldsOf = [&](std::size_t k) {
            const int z0 = pieces[k].lo[2] - slab_.first + 1, z1 = pieces[k].hi[2] - slab_.first + 1; // local layers
            const std::size_t n = std::size_t(nx) * ny * std::size_t(z1 - z0);
            U.resize(3 * n);
            p.resize(n);
#pragma omp parallel for collapse(2) schedule(static)
            for (int z = z0; z < z1; ++z)
                for (int y = 0; y < ny; ++y) {
                    const auto row = field_.arrivingRow(y, z);
                    std::size_t c = std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * std::size_t(z - z0));
                    for (int x = 0; x < nx; ++x, ++c) {
                        double rho, u[3], v[4];
                        row.moments(x, rho, u);
                        for (int a = 0; a < 3; ++a) u[a] /= rho;
                        toSi(rho, u, v);
                        for (int a = 0; a < 3; ++a) U[3 * c + a] = float(v[a]);
                        p[c] = float(v[3]);
                    }
                }
            // ε is written in place: the piece's layers are contiguous in the rank's array.
            return std::vector<io::CellField>{{"U [m/s]", 3, static_cast<const float*>(U.data())},
                                              {"p [Pa]", 1, static_cast<const float*>(p.data())},
                                              {"solidFraction [-]", 1, fraction_.data() + local_.index(0, 0, z0)}};
        };
        io::ImageGrid grid{{global_.origin[0], global_.origin[1], global_.origin[2]}, global_.dx, global_.n};
        io::writeImageData(comm_, pvti, grid, pieces, fieldsOf);
    }

    void setEquilibrium(const std::function<FlowSample(const std::array<double, 3>&)>& at) override {
        const double c = setup_.units.dx / setup_.units.dt;
        // Each cell's store writes slots of its own (at either parity): the cells are independent.
#pragma omp parallel for collapse(2) schedule(static)
        for (int z = 0; z < local_.n[2]; ++z)
            for (int y = 0; y < local_.n[1]; ++y)
                for (int x = 0; x < local_.n[0]; ++x) {
                    T f[lbm::D3Q19::q];
                    const FlowSample s = at(centre(x, y, z));
                    // The inverse of toSi().
                    const T rho = T(1.0 + 3.0 * s.p / (setup_.fluid.density * c * c));
                    const T u[3] = {T(s.U[0] / c), T(s.U[1] / c), T(s.U[2] / c)};
                    for (int i = 0; i < lbm::D3Q19::q; ++i) f[i] = lbm::Cell<T>::equilibrium(i, rho, u);
                    field_.store(x, y, z, f);
                }
    }

    std::string writeState(const std::filesystem::path& folder) const override {
        const std::string name = stateFileName(rank_);
        const auto& n = local_.n;
        std::vector<std::span<const T>> slots;
        for (int i = 0; i < 19; ++i) slots.emplace_back(field_.slot(i), field_.cells());
        io::writeState(folder / name, "lbm.populations", std::span<const std::span<const T>>(slots),
                       {std::uint64_t(n[0]), std::uint64_t(n[1]), std::uint64_t(n[2]), 19});
        return name;
    }

    void readState(const std::filesystem::path& folder) override {
        const std::filesystem::path file = folder / stateFileName(rank_);
        const io::StateArrayInfo info = io::inspectState(file);
        const auto& n = local_.n;
        const io::Extents want{std::uint64_t(n[0]), std::uint64_t(n[1]), std::uint64_t(n[2]), 19};
        if (info.extents != want)
            throw Error(file.string() + ": the populations are for another lattice or decomposition (" +
                        std::to_string(info.extents[0]) + " x " + std::to_string(info.extents[1]) + " x " +
                        std::to_string(info.extents[2]) + " cells on this rank, here " + std::to_string(n[0]) +
                        " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) +
                        "); continue with the same resolution and numberOfRanks, or start from rest (folders of "
                        "tabletsim before 2026-12-15 have rows of 2 + 8k cells, now whole sets of 16)");
        // Straight into the slots: no second copy of the populations (docs/performance.md, memory).
        std::vector<std::span<T>> slots;
        for (int i = 0; i < 19; ++i) slots.emplace_back(field_.slot(i), field_.cells());
        io::readStateInto<T>(file, "lbm.populations", std::span<const std::span<T>>(slots));
    }

    double cells() const override { return double(global_.cells()); }
    std::size_t localCells() const override { return local_.cells(); }
    std::size_t annulusCells() const override { return paddle_.annulusCells(); }

private:
    static lbm::Slab split(const FlowSetup& s, MPI_Comm comm) {
        int rank, ranks;
        MPI_Comm_rank(comm, &rank);
        MPI_Comm_size(comm, &ranks);
        return lbm::splitSlabs(s.lattice.box.n[2], rank, ranks);
    }
    static LatticeBox localBox(const FlowSetup& s, const lbm::Slab& slab) {
        LatticeBox b = s.lattice.box;
        b.n[2] = slab.localLayers();
        b.origin[2] = s.lattice.box.origin[2] + (slab.first - 1) * b.dx;
        return b;
    }
    // The resting solid's cells that meet the liquid, for its books (liquidTorques): partly
    // covered ones, and wholly covered ones beside a liquid cell — of the vessel wall, and of the
    // layer above the free surface apart. The paddle never comes near either (its annulus keeps
    // a cell from the walls), so they are classified once, with the paddle placed at angle 0.
    void classifyWalls(int surfaceLayer) {
        const auto& n = local_.n;
        const int above = slab_.toLocal(surfaceLayer + 1); // may lie outside this rank's box
        for (int z = 0; z < n[2]; ++z)
            for (int y = 0; y < n[1]; ++y)
                for (int x = 0; x < n[0]; ++x) {
                    const std::size_t c = local_.index(x, y, z);
                    if (fraction_[c] <= 0.0f || (flags_[c] & lbm::solidTurning)) continue;
                    if (fraction_[c] < 1.0f) {
                        wallPartial_.push_back(c);
                        continue;
                    }
                    bool nearLiquid = false;
                    for (int i = 1; i < lbm::D3Q19::q && !nearLiquid; ++i) {
                        const int xz = z + lbm::D3Q19::cz[i];
                        if (xz < 0 || xz >= n[2]) continue;
                        const std::size_t x1 = local_.index(wrapped(x + lbm::D3Q19::cx[i], 0),
                                                            wrapped(y + lbm::D3Q19::cy[i], 1), xz);
                        nearLiquid = fraction_[x1] < 1.0f;
                    }
                    if (nearLiquid) (z == above ? surfaceCovered_ : wallCovered_).push_back(c);
                }
    }
    int wrapped(int v, int a) const { return v < 0 ? v + local_.n[a] : (v >= local_.n[a] ? v - local_.n[a] : v); }

    // omegaLattice: the paddle's ω in rad per step; its cells are flagged turning.
    lbm::SolidField solidField(double omegaLattice) const {
        lbm::SolidField solid;
        solid.fraction = fraction_.data();
        solid.flags = flags_.data();
        solid.spin.omega = omegaLattice;
        solid.spin.axis[0] = axis_[0];
        solid.spin.axis[1] = axis_[1];
        solid.weighting = setup_.fluid.solidWeighting;
        solid.coveredRelaxation = setup_.fluid.coveredRelaxation;
        return solid;
    }
    template <class F>
    void forOwned(F&& f) const {
        for (int z = 1; z <= slab_.count; ++z)
            for (int y = 0; y < local_.n[1]; ++y)
                for (int x = 0; x < local_.n[0]; ++x) f(x, y, z, local_.index(x, y, z));
    }
    void moments(int x, int y, int z, double& rho, double u[3]) const {
        field_.arrivingRow(y, z).moments(x, rho, u);
        for (int a = 0; a < 3; ++a) u[a] /= rho;
    }
    // The centre (m) of this rank's cell (x, y, z), z counting its lower ghost layer as 0.
    std::array<double, 3> centre(int x, int y, int z) const {
        return {local_.origin[0] + (x + 0.5) * local_.dx, local_.origin[1] + (y + 0.5) * local_.dx,
                local_.origin[2] + (z + 0.5) * local_.dx};
    }
    // Lattice (ρ, u) → SI velocity and the pressure above the reference, p = c_s² (ρ − 1) ρ_f c².
    void toSi(double rho, const double u[3], double v[4]) const {
        const double c = setup_.units.dx / setup_.units.dt;
        for (int a = 0; a < 3; ++a) v[a] = u[a] * c;
        v[3] = (rho - 1.0) / 3.0 * setup_.fluid.density * c * c;
    }
    // Lattice torque (mass · cell² / step²) → N·m: ρ_f dx³ · dx² / dt².
    double torqueUnit() const {
        const double dx = setup_.units.dx, dt = setup_.units.dt;
        return setup_.fluid.density * std::pow(dx, 5) / (dt * dt);
    }

    FlowSetup setup_;
    MPI_Comm comm_;
    int rank_ = 0;
    lbm::Slab slab_;
    LatticeBox global_, local_;
    lbm::FlowField<T> field_;
    lbm::Halo<T> halo_;
    RotatingPaddle paddle_;
    lbm::KernelFunction<T> kernel_ = nullptr;
    lbm::KernelParameters params_;
    std::vector<lbm::RowSpan> rows_; // the live span of each row (params_.rows points here)
    std::vector<float> fraction_;
    std::vector<std::uint8_t> flags_; // lbm::SolidFlag bits: the paddle's cells turn; interiors
    lbm::LinkPass surface_;
    std::array<double, 2> axis_{0, 0};
    double torque_ = 0; // this rank's, N·m, of the last step that measured it
    LiquidTorques liquid_; // this rank's, the same step
    LiquidPower power_;    // this rank's, the last step that measured the dissipation
    int surfaceLocal_ = 0; // the surface layer in this rank's layers (maybe outside them)
    std::vector<std::size_t> wallPartial_, wallCovered_, surfaceCovered_; // classifyWalls()
    std::unique_ptr<coupling::ParticleOverlay> overlay_;
    std::vector<coupling::Particle> particles_;          // resolved; lattice units, this rank's box
    std::vector<coupling::Body> bodies_;                 // the same
    std::vector<coupling::ParticleLoad> particleLoads_;  // this rank's layers, the last step
    std::unique_ptr<coupling::UnresolvedCoupling> unresolvedCoupling_;
    std::vector<coupling::Particle> unresolved_;
    std::vector<coupling::ParticleLoad> unresolvedLoads_; // the whole lattice's (reduced in the step)
    double kernelHalfWidth_ = 0;
    std::vector<std::pair<bool, std::size_t>> order_;     // setParticles' order: resolved?, index
    lbm::KernelFunction<T> forcedKernel_ = nullptr;
};

} // namespace

std::unique_ptr<VesselFlow> makeVesselFlow(const FlowSetup& setup, MPI_Comm comm) {
    if (setup.fluid.doublePrecision) return std::make_unique<Solver<double>>(setup, comm);
    return std::make_unique<Solver<float>>(setup, comm);
}

} // namespace tabletsim::flow
