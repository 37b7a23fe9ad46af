#include "BondNetwork.h"

#include <atom.h>
#include <fix_contact_property_atom.h>
#include <fix_external.h>
#include <fix_property_atom.h>
#include <lammps.h>
#include <force.h>
#include <modify.h>
#include <pair_gran.h>
#include <neighbor.h>
#include <update.h>

#include "core/Error.h"
#include "dem/ParticleContacts.h"
#include "io/StateFile.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace tabletsim::dem {

namespace {

// One row of the state file per bond (doubles; tags are exact up to 2^53).
constexpr std::size_t columns = 20;
const std::string stateKind = "dem.parallelBonds";

void toRow(const ParallelBond& b, double* r) {
    const double v[columns] = {double(b.tagI),      double(b.tagJ),      double(b.pair),      b.radius0,
                               b.radiusI0,          b.radiusJ0,          b.length0,           b.normalStiffness,
                               b.shearStiffness,    b.tensileStrength,   b.shearStrength,     b.shearForce[0],
                               b.shearForce[1],     b.shearForce[2],     b.bendingMoment[0],  b.bendingMoment[1],
                               b.bendingMoment[2],  b.twistingMoment,    b.brokenAt,          double(b.failure)};
    std::copy(v, v + columns, r);
}

ParallelBond fromRow(const double* r) {
    ParallelBond b;
    b.tagI = static_cast<std::int32_t>(r[0]);
    b.tagJ = static_cast<std::int32_t>(r[1]);
    b.pair = static_cast<std::int32_t>(r[2]);
    b.radius0 = r[3];
    b.radiusI0 = r[4];
    b.radiusJ0 = r[5];
    b.length0 = r[6];
    b.normalStiffness = r[7];
    b.shearStiffness = r[8];
    b.tensileStrength = r[9];
    b.shearStrength = r[10];
    b.shearForce = {r[11], r[12], r[13]};
    b.bendingMoment = {r[14], r[15], r[16]};
    b.twistingMoment = r[17];
    b.brokenAt = r[18];
    b.failure = static_cast<std::int32_t>(r[19]);
    return b;
}

void fixExternalCallback(void* self, LAMMPS_NS::bigint step, int nlocal, int*, double**, double** force) {
    static_cast<BondNetwork*>(self)->apply(static_cast<long long>(step), nlocal, force);
}

LAMMPS_NS::PairGran* granularPair(LAMMPS_NS::LAMMPS& lmp) {
    auto* pair = lmp.force->pair_match("gran", 0);
    if (!pair) throw Error("bonds need LIGGGHTS' pair_style gran, which this run does not have");
    return static_cast<LAMMPS_NS::PairGran*>(pair);
}

// Each contact's force and torque on its particle, by partner tag (this step's pair compute).
LAMMPS_NS::FixContactPropertyAtom* contactForces(LAMMPS_NS::LAMMPS& lmp) {
    return granularPair(lmp)->fix_contact_forces();
}

LAMMPS_NS::FixPropertyAtom* wetnessFix(LAMMPS_NS::LAMMPS& lmp) {
    const int i = lmp.modify->find_fix(BondNetwork::wetnessFixId);
    return i < 0 ? nullptr : static_cast<LAMMPS_NS::FixPropertyAtom*>(lmp.modify->fix[i]);
}

} // namespace

double wetStrengthFactor(const BondSettings& s, double wetnessI, double wetnessJ) {
    const double w = std::clamp(0.5 * (wetnessI + wetnessJ), 0.0, 1.0);
    return 1.0 - (1.0 - s.wetStrengthFraction) * std::min(1.0, w / s.fullyWetAt);
}

BondNetwork::BondNetwork(const BondSettings& settings, MPI_Comm comm) : settings_(settings), comm_(comm) {
    MPI_Comm_size(comm, &ranks_);
}

std::vector<std::string> BondNetwork::commands() {
    // Wetness: kept in restarts, sent to ghosts (a bond's strength needs both partners'), 0 = dry.
    return {std::string("fix ") + wetnessFixId + " all property/atom wetness scalar yes yes no 0.0",
            std::string("fix ") + fixId + " all external pf/callback 1 1"};
}

void BondNetwork::attach(Liggghts& lig) {
    auto& lmp = lig.lammps();
    const int i = lmp.modify->find_fix(fixId);
    if (i < 0) throw Error("LIGGGHTS has no fix '" + std::string(fixId) + "': run BondNetwork::commands() first");
    static_cast<LAMMPS_NS::FixExternal*>(lmp.modify->fix[i])->set_callback(fixExternalCallback, this);
    // Before the first run: LIGGGHTS makes the store of contact forces at its set-up.
    granularPair(lmp)->do_store_contact_forces();
    lig_ = &lig;
    lastStep_ = lig.step(); // the set-up of the next run re-evaluates this step, it does not advance
}

void BondNetwork::form(const Particles& all, const ContactStiffness& contactStiffness) {
    if (!bonds_.empty()) throw Error("the bonds of this compact were formed already");
    std::vector<std::array<double, 3>> axes; // unit axis from I to J of each bond
    for (const auto& [i, j] : touchingPairs(all)) {
        const BondPairSettings* s = settings_.pair(all.type[i] - 1, all.type[j] - 1);
        if (!s) continue;
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(all.x[3 * j + k] - all.x[3 * i + k], 2);
        const double d = std::sqrt(d2), ri = all.radius[i], rj = all.radius[j];
        // The circle where the two spheres intersect: its radius grows with the overlap.
        const double along = (d2 + ri * ri - rj * rj) / (2.0 * d);
        const double circle2 = ri * ri - along * along;
        if (circle2 <= 0) continue;
        ParallelBond b;
        const bool ordered = all.tag[i] < all.tag[j];
        const std::size_t I = ordered ? i : j, J = ordered ? j : i;
        b.tagI = all.tag[I];
        b.tagJ = all.tag[J];
        b.pair = static_cast<std::int32_t>(s - settings_.pairs.data());
        b.radius0 = settings_.radiusMultiplier * std::sqrt(circle2);
        b.radiusI0 = all.radius[I];
        b.radiusJ0 = all.radius[J];
        b.length0 = d;
        const double area = std::numbers::pi * b.radius0 * b.radius0;
        b.normalStiffness = s->youngsModulus > 0
                                ? s->youngsModulus / (ri + rj)
                                : contactStiffness(all.type[I] - 1, all.type[J] - 1, b.radiusI0, b.radiusJ0,
                                                   ri + rj - d) / area;
        if (!(b.normalStiffness > 0))
            throw Error("bond between particles " + std::to_string(b.tagI) + " and " + std::to_string(b.tagJ) +
                        ": the contact model gives no unloading stiffness to take over; give bonds.pairs "
                        "youngsModulus in system/dem.yaml");
        b.shearStiffness = s->shearStiffnessRatio * b.normalStiffness;
        b.tensileStrength = s->tensileStrength;
        b.shearStrength = s->shearStrength;
        bonds_.push_back(b);
        axes.push_back({(all.x[3 * J] - all.x[3 * I]) / d, (all.x[3 * J + 1] - all.x[3 * I + 1]) / d,
                        (all.x[3 * J + 2] - all.x[3 * I + 2]) / d});
    }
    authority_.assign(bonds_.size(), 0);
    peak_.assign(bonds_.size(), 0.0);
    now_.assign(bonds_.size(), {});
    // The force each contact carried on its particle I: its normal part becomes the bond's
    // compression (a shorter rest length), its tangential part the bond's shear force. Read on
    // the rank that owns I, shared with every rank.
    if (!lig_) return;
    auto& lmp = lig_->lammps();
    LAMMPS_NS::FixContactPropertyAtom* stored = contactForces(lmp);
    if (!stored) return; // no step run yet: no contact carries anything
    std::vector<double> carried(3 * bonds_.size(), 0.0), sum(carried.size());
    for (std::size_t k = 0; k < bonds_.size(); ++k) {
        const int i = lmp.atom->map(bonds_[k].tagI);
        if (i < 0 || i >= lmp.atom->nlocal) continue;
        const int c = stored->has_partner(i, bonds_[k].tagJ);
        if (c < 0) continue;
        const double* f = stored->contacthistory(i, c);
        for (int d = 0; d < 3; ++d) carried[3 * k + d] = f[d];
    }
    MPI_Allreduce(carried.data(), sum.data(), static_cast<int>(sum.size()), MPI_DOUBLE, MPI_SUM, comm_);
    for (std::size_t k = 0; k < bonds_.size(); ++k) {
        ParallelBond& b = bonds_[k];
        const double* f = &sum[3 * k];
        const double along = f[0] * axes[k][0] + f[1] * axes[k][1] + f[2] * axes[k][2]; // < 0: pushed apart
        const double area = std::numbers::pi * b.radius0 * b.radius0;
        b.length0 -= along / (b.normalStiffness * area); // compression −along at the formation length
        for (int d = 0; d < 3; ++d) b.shearForce[d] = f[d] - along * axes[k][d];
    }
}

void BondNetwork::relax(const Particles& all) {
    gatherState();
    std::map<std::int32_t, std::size_t> byTag;
    for (std::size_t i = 0; i < all.size(); ++i) byTag[all.tag[i]] = i;
    for (auto& b : bonds_) {
        if (!b.intact()) continue;
        const std::size_t i = byTag.at(b.tagI), j = byTag.at(b.tagJ);
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(all.x[3 * j + k] - all.x[3 * i + k], 2);
        b.length0 = std::sqrt(d2);
        b.shearForce = b.bendingMoment = Vector{};
        b.twistingMoment = 0;
    }
}

BondNetwork::LoadNow BondNetwork::loadsNow() const {
    // Each bond's from the rank that owns its lower tag (the others hold zeros).
    std::vector<double> flat(4 * now_.size()), sum(flat.size());
    for (std::size_t k = 0; k < now_.size(); ++k)
        for (int c = 0; c < 4; ++c) flat[4 * k + c] = authority_[k] ? now_[k][c] : 0.0;
    MPI_Allreduce(flat.data(), sum.data(), static_cast<int>(flat.size()), MPI_DOUBLE, MPI_SUM, comm_);
    LoadNow l;
    for (std::size_t k = 0; k < now_.size(); ++k) {
        if (!bonds_[k].intact()) continue;
        l.pull.push_back(sum[4 * k]);
        l.bending.push_back(sum[4 * k + 1]);
        l.sliding.push_back(sum[4 * k + 2]);
        l.twist.push_back(sum[4 * k + 3]);
    }
    return l;
}

std::vector<double> BondNetwork::peakLoads() const {
    std::vector<double> peak(peak_.size());
    MPI_Allreduce(peak_.data(), peak.data(), static_cast<int>(peak.size()), MPI_DOUBLE, MPI_MAX, comm_);
    for (std::size_t k = 0; k < bonds_.size(); ++k)
        if (!bonds_[k].intact()) peak[k] = std::max(peak[k], 1.0);
    return peak;
}

void BondNetwork::apply(long long step, int nlocal, double** force) {
    auto& lmp = lig_->lammps();
    auto& a = *lmp.atom;
    for (int i = 0; i < nlocal; ++i) force[i][0] = force[i][1] = force[i][2] = 0.0;
    LAMMPS_NS::FixPropertyAtom* wet = wetnessFix(lmp);
    if (lmp.neighbor->ago == 0) {
        // Particles may have changed rank: take the authorities' history, refresh ghost wetness.
        if (ranks_ > 1) synchronise();
        if (wet) wet->do_forward_comm();
    }
    const bool advance = step != lastStep_;
    const double dt = advance ? lmp.update->dt : 0.0;
    const double time = lmp.update->atime + double(lmp.update->ntimestep - lmp.update->atimestep) * lmp.update->dt;
    const auto body = [&](int k) {
        return BondBody{{a.x[k][0], a.x[k][1], a.x[k][2]},
                        {a.v[k][0], a.v[k][1], a.v[k][2]},
                        {a.omega[k][0], a.omega[k][1], a.omega[k][2]},
                        a.radius[k],
                        a.rmass[k]};
    };
    LAMMPS_NS::FixContactPropertyAtom* stored = contactForces(lmp);
    if (stored && stored->restart_global + stored->restart_peratom > 0) {
        // Kept out of restarts: this step's forces mean nothing to a continued run, and LIGGGHTS
        // 3.8 restoring this fix from a restart corrupts its memory (seen as a crash at exit).
        if (stored->restart_peratom) lmp.atom->delete_callback(stored->id, 1);
        stored->restart_global = stored->restart_peratom = 0;
    }
    // The contact of an intact bond is the bond: its force and torque come off again.
    const auto cancelContact = [&](int i, int partner, double** f) {
        if (!stored) return;
        const int c = stored->has_partner(i, partner);
        if (c < 0) return;
        const double* h = stored->contacthistory(i, c);
        for (int d = 0; d < 3; ++d) {
            f[i][d] -= h[d];
            a.torque[i][d] -= h[3 + d];
        }
    };
    for (std::size_t n = 0; n < bonds_.size(); ++n) {
        ParallelBond& b = bonds_[n];
        const int i = a.map(b.tagI), j = a.map(b.tagJ);
        const bool localI = i >= 0 && i < nlocal, localJ = j >= 0 && j < nlocal;
        authority_[n] = localI; // broken ones too: the break must reach every rank
        if (!b.intact() || (!localI && !localJ)) continue;
        if (i < 0 || j < 0) {
            // The partner is farther than the ghost cut-off: stretched far past any strength.
            if (localI) {
                b.brokenAt = time;
                b.failure = ParallelBond::tensionByPull;
                ++lostPartners_;
            }
            continue;
        }
        const double factor = wet ? wetStrengthFactor(settings_, wet->vector_atom[i], wet->vector_atom[j]) : 1.0;
        const BondLoad load =
            evaluate(b, body(i), body(j), dt, factor, settings_.dampingRatio, time, settings_.momentContribution);
        peak_[n] = std::max({peak_[n], load.tensileStress / (factor * b.tensileStrength),
                             load.shearStress / (factor * b.shearStrength)});
        if (localI)
            now_[n] = {load.pullStress / (factor * b.tensileStrength), load.bendingStress / (factor * b.tensileStrength),
                       load.slidingStress / (factor * b.shearStrength), load.twistStress / (factor * b.shearStrength)};
        if (load.broke) continue; // from this step on the contact acts again
        if (localI) cancelContact(i, b.tagJ, force);
        if (localJ) cancelContact(j, b.tagI, force);
        if (localI)
            for (int k = 0; k < 3; ++k) {
                force[i][k] += load.forceOnI[k];
                a.torque[i][k] += load.torqueOnI[k];
            }
        if (localJ)
            for (int k = 0; k < 3; ++k) {
                force[j][k] -= load.forceOnI[k];
                a.torque[j][k] += load.torqueOnJ[k];
            }
    }
    lastStep_ = step;
}

void BondNetwork::synchronise() {
    // Each bond's row from its authority (the one rank that owned its lower tag); a bond no rank
    // evaluated since the last exchange is the same everywhere and stays as it is.
    const std::size_t n = bonds_.size();
    std::vector<double> rows(n * (columns + 1), 0.0), sum(rows.size());
    for (std::size_t k = 0; k < n; ++k)
        if (authority_[k]) {
            toRow(bonds_[k], &rows[k * (columns + 1)]);
            rows[k * (columns + 1) + columns] = 1.0;
        }
    MPI_Allreduce(rows.data(), sum.data(), static_cast<int>(rows.size()), MPI_DOUBLE, MPI_SUM, comm_);
    for (std::size_t k = 0; k < n; ++k)
        if (sum[k * (columns + 1) + columns] > 0) bonds_[k] = fromRow(&sum[k * (columns + 1)]);
}

void BondNetwork::write(const std::filesystem::path& file) {
    gatherState();
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    if (rank != 0) return;
    std::vector<double> rows(bonds_.size() * columns);
    for (std::size_t k = 0; k < bonds_.size(); ++k) toRow(bonds_[k], &rows[k * columns]);
    io::writeState(file, stateKind, std::span<const double>(rows), {columns, bonds_.size(), 1, 1});
}

void BondNetwork::read(const std::filesystem::path& file) {
    io::StateArrayInfo info;
    const std::vector<double> rows = io::readState<double>(file, stateKind, &info);
    if (info.extents[0] != columns)
        throw Error(file.string() + ": a bond file of " + std::to_string(info.extents[0]) + " columns, expected " +
                    std::to_string(columns));
    bonds_.clear();
    for (std::size_t k = 0; k < info.extents[1]; ++k) {
        bonds_.push_back(fromRow(&rows[k * columns]));
        if (bonds_.back().pair < 0 || bonds_.back().pair >= static_cast<int>(settings_.pairs.size()))
            throw Error(file.string() + ": bond " + std::to_string(k) + " names bond pair " +
                        std::to_string(bonds_.back().pair) + ", dem.yaml bonds.pairs has " +
                        std::to_string(settings_.pairs.size()));
    }
    authority_.assign(bonds_.size(), 0);
    peak_.assign(bonds_.size(), 0.0);
    now_.assign(bonds_.size(), {});
    if (lig_) lastStep_ = lig_->step();
}

void BondNetwork::setWetness(double wetness) {
    if (!lig_) throw Error("setWetness before the bonds were attached to LIGGGHTS");
    auto& lmp = lig_->lammps();
    LAMMPS_NS::FixPropertyAtom* wet = wetnessFix(lmp);
    if (!wet) throw Error("LIGGGHTS has no fix '" + std::string(wetnessFixId) + "'");
    for (int i = 0; i < lmp.atom->nlocal; ++i) wet->vector_atom[i] = wetness;
    wet->do_forward_comm();
}

BondCounts BondNetwork::counts(int pair) const {
    BondCounts c;
    for (const auto& b : bonds_) {
        if (pair >= 0 && b.pair != pair) continue;
        if (!b.intact()) {
            ++c.broken;
            ++c.brokenBy[b.failure];
            continue;
        }
        ++c.intact;
        c.meanRadius += b.radius0;
        c.meanBreakingForce += b.tensileStrength * std::numbers::pi * b.radius0 * b.radius0;
    }
    if (c.intact > 0) {
        c.meanRadius /= c.intact;
        c.meanBreakingForce /= c.intact;
    }
    return c;
}

std::vector<std::int32_t> BondNetwork::largestCluster(const std::vector<std::int32_t>& tags) const {
    std::vector<std::int32_t> sorted = tags;
    std::sort(sorted.begin(), sorted.end());
    const auto index = [&](std::int32_t tag) {
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), tag);
        return it != sorted.end() && *it == tag ? std::size_t(it - sorted.begin()) : sorted.size();
    };
    std::vector<std::size_t> parent(sorted.size());
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    const auto root = [&](std::size_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    for (const auto& b : bonds_) {
        if (!b.intact()) continue;
        const std::size_t i = index(b.tagI), j = index(b.tagJ);
        if (i < sorted.size() && j < sorted.size()) parent[root(i)] = root(j);
    }
    std::vector<std::size_t> size(sorted.size(), 0);
    std::size_t largest = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i)
        if (++size[root(i)] > size[largest]) largest = root(i);
    std::vector<std::int32_t> out;
    for (std::size_t i = 0; i < sorted.size(); ++i)
        if (root(i) == largest) out.push_back(sorted[i]);
    return out;
}

} // namespace tabletsim::dem
