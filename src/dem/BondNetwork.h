#pragma once
// The bonds of a compact (dem.yaml bonds:), evaluated by us and applied in LIGGGHTS' own DEM
// step: `fix external pf/callback 1 1` calls apply() in post_force of every step, after the
// contact forces and before the final velocity update, so a bond force acts in the step whose
// positions made it. Forces go through fix external's array, torques straight onto
// atom->torque. Per-particle wetness lives in LIGGGHTS (`fix property/atom`, in its restart).
//
// A bonded pair feels the bond only: the bond is the welded contact. LIGGGHTS keeps computing
// the contact (its history goes on, for when the bond breaks) and stores each contact's force
// and torque per partner (PairGran::do_store_contact_forces); apply() takes them off again for
// bonded pairs. So the contact's own unloading rule (EEPA resets its plastic overlap whenever a
// contact opens, which a bond holding it there turns into a ratchet) no longer acts on them.
//
// Across ranks: every rank keeps every bond (a tablet has a few thousand). A bond is evaluated
// on each rank that owns one of its particles, with the same ghost positions and velocities,
// so both get the same numbers; the owner of the lower tag is its authority, and when LIGGGHTS
// re-neighbours (the only time particles change rank) every rank takes the authorities' history.
#include "dem/DemSettings.h"
#include "dem/Liggghts.h"
#include "dem/ParallelBond.h"

#include <mpi.h>

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tabletsim::dem {

// The weakening rule (dem.yaml bonds.wetting): a bond keeps 1 − (1 − wetStrengthFraction)·
// min(1, w/fullyWetAt) of its dry strength, w the mean wetness of its two particles, clamped to
// 0..1 (van der Waals bonding across water keeps ~0.14 of it, DESIGN.md §4).
double wetStrengthFactor(const BondSettings& settings, double wetnessI, double wetnessJ);

struct BondCounts {
    long long intact = 0, broken = 0;
    std::array<long long, 5> brokenBy{}; // by ParallelBond::Failure
    double meanRadius = 0;        // m, intact bonds
    double meanBreakingForce = 0; // N, dry tensile strength × area of the intact bonds
};

class BondNetwork {
public:
    BondNetwork(const BondSettings& settings, MPI_Comm comm);
    BondNetwork(const BondNetwork&) = delete;
    BondNetwork& operator=(const BondNetwork&) = delete;

    // The LIGGGHTS fixes a bonded run declares before its first run (fresh or from a restart).
    static std::vector<std::string> commands();
    // Hooks apply() into the declared fix external; call after commands() ran.
    void attach(Liggghts& lig);

    // The normal stiffness (N/m) a bond takes from its contact: the contact's unloading
    // stiffness for particle types (0-based) and radii at this overlap.
    using ContactStiffness = std::function<double(int typeI, int typeJ, double radiusI, double radiusJ, double overlap)>;
    // Collective: a bond at every touching pair of particles whose types bond (`all`: every
    // particle, the same on every rank, e.g. gathered and broadcast), sized from its overlap now
    // and carrying the force its contact carried (so nothing jumps when it takes over).
    void form(const Particles& all, const ContactStiffness& contactStiffness);
    // Every intact bond takes the state it is in as its rest state (the residual stress a tablet
    // sheds as it rests after ejection, by creep of its welded contacts). `all` as for form().
    void relax(const Particles& all);
    // Collective: the bonds as a binary, checksummed state file (rank 0 writes).
    void write(const std::filesystem::path& file);
    void read(const std::filesystem::path& file);

    // Every particle's wetness (0 dry .. 1 soaked); collective.
    void setWetness(double wetness);

    const std::vector<ParallelBond>& bonds() const { return bonds_; }
    // Collective: every rank's copy brought up to date (before counting on rank 0 or writing).
    void gatherState() {
        if (ranks_ > 1) synchronise();
    }
    BondCounts counts(int pair = -1) const; // pair -1: all pairs; of this rank's copy
    // Of `tags`, those in the largest set joined by intact bonds (a particle without an intact
    // bond is a set of its own); sorted. Of this rank's copy.
    std::vector<std::int32_t> largestCluster(const std::vector<std::int32_t>& tags) const;
    // Collective: per bond, the largest of tensile/strength and shear/strength it carried since
    // it formed (1 for a broken one), on every rank: how near the compact came to breaking.
    std::vector<double> peakLoads() const;
    // Collective: the same for the last step only (tensile and shear parts apart), intact bonds.
    struct LoadNow {
        std::vector<double> pull, bending, sliding, twist; // stress / strength
    };
    LoadNow loadsNow() const;
    const BondSettings& settings() const { return settings_; }
    // Bonds the run broke because a partner was past the ghost cut-off (should stay 0).
    long long lostPartners() const { return lostPartners_; }

    static constexpr const char* fixId = "bonds";
    static constexpr const char* wetnessFixId = "wetness";

    // What fix external's callback runs in post_force: the bond loads onto the local particles.
    void apply(long long step, int nlocal, double** force);

private:
    void synchronise();

    BondSettings settings_;
    MPI_Comm comm_;
    int ranks_ = 1;
    Liggghts* lig_ = nullptr;
    std::vector<ParallelBond> bonds_;
    std::vector<char> authority_; // this rank owned the bond's lower tag at the last evaluation
    std::vector<double> peak_;    // largest load / strength seen here (diagnostic, not in the state)
    std::vector<std::array<double, 4>> now_; // pull, bending, sliding, twist / strength at the last step
    long long lastStep_ = -1;
    long long lostPartners_ = 0;
};

} // namespace tabletsim::dem
