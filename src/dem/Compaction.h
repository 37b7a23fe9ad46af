#pragma once
// Compaction of a tablet in a die with LIGGGHTS: pour, press to a stop (force, displacement or
// solid fraction), hold, unload, eject. planCompaction() derives and checks everything LIGGGHTS
// would otherwise die on; runCompaction() drives it and writes the outputs:
//   compaction/liggghts/         in.compaction (the generated input), log.liggghts, meshes
//   compaction/<t>/              particles.vtp, liggghts.restart, tablet.yaml (last folder), time.yaml
//   postProcessing/compaction/0/ punch.csv, force-displacement.png, heckel.yaml, heckel.csv
#include "dem/ContactLaw.h"
#include "dem/DemSettings.h"

#include <mpi.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tabletsim {
class Case;
}

namespace tabletsim::dem {

struct InsertClass {
    int type = 1;       // LIGGGHTS atom type (1-based, one per dem.yaml particle type)
    double radius = 0;  // m
    double density = 0; // kg/m³
    long long count = 0;
};

struct CompactionPlan {
    double dieRadius = 0, dieDepth = 0; // m, die bottom (lower punch face) at z = 0
    double punchClearance = 2e-5;       // m
    std::vector<InsertClass> classes;
    long long particleCount = 0;
    double solidVolume = 0, mass = 0; // m³, kg of the fill
    double minRadius = 0, maxRadius = 0;
    double insertTop = 0; // m, top of the insertion region
    double feedTop = 0;   // m, the lid of the feed tube above the die
    // Every wall is in one LIGGGHTS wall fix from the pour to the end (LIGGGHTS allows one mesh
    // wall fix, and remaking it drops the wall contact history): the upper punch waits above the
    // feed lid during the pour, and the feed is lifted out of the ejected tablet's way after it.
    double upperPark = 0; // m, the upper punch during the pour
    double feedShift = 0; // m, how far the feed is lifted after the pour
    double timeStep = 0;
    ContactTime contact; // the stiffest contact, that set or bounds the step
    int particleTypes = 0, dieWallType = 0, punchType = 0;
    int seed = 0;                 // prime above 10000 for LIGGGHTS
    std::string dieStl, punchStl; // empty: generated cylinder and discs
};

// A case's DEM input: dem.yaml and compression.yaml read and checked (unknown keys refused), and
// the plan made from them.
struct DemCase {
    DemSettings dem;
    CompressionSettings compression;
    CompactionPlan plan;
};
DemCase readDemCase(const Case& c);

// Reads the die (system/geometry.yaml, compression.yaml or constant/geometry STL) and checks the
// fill, the step and the seeds. InputError at the key to change.
CompactionPlan planCompaction(const Case& c, const DemSettings& dem, const CompressionSettings& compression,
                              const Dict& compressionDict);

// The LIGGGHTS set-up commands up to and including the insertion (meshes in `meshDir`). With
// `restart`, the particles come from that LIGGGHTS restart (a poured bed) and nothing is
// inserted.
std::vector<std::string> setupCommands(const CompactionPlan& plan, const DemSettings& dem,
                                       const CompressionSettings& compression, const std::filesystem::path& meshDir,
                                       const std::filesystem::path& restart = {});
// The per-type material properties and the pair style (particle types, then die wall and punch
// types), as setupCommands() gives them: for any run that continues from a compaction restart.
struct ContactCommands {
    std::vector<std::string> properties; // fix property/global ..., pair_style, pair_coeff
    std::string model, settings;         // for fix wall/gran: "model ... " and its on/off settings
};
ContactCommands contactCommands(const CompactionPlan& plan, const DemSettings& dem,
                                const CompressionSettings& compression);

// Writes the meshes the commands read: dieA/dieB (wall halves x >= 0, x < 0), feed, punch.
void writeMeshes(const CompactionPlan& plan, const std::filesystem::path& meshDir);

struct CompactionSummary {
    long long particleCount = 0;
    double mass = 0, maxForce = 0, maxPressure_MPa = 0, minHeight = 0, height = 0, solidFraction = 0;
    double maxSolidFraction = 0, residualDisplacement = 0, maxDisplacement = 0, ejectionForce = 0;
    double elasticRecovery = 0, meanCoordination = 0, wallTime = 0;
    double stopForce = 0; // N, upper punch at the stop (end of loading)
    double heldForce = 0; // N, upper punch, mean over the second half of the hold
    long long steps = 0;
};

// Starts from rest, or continues from the latest compaction/<t>/ of the pour (system/control.yaml
// startFrom); a case whose latest folder holds the ejected tablet is complete.
CompactionSummary runCompaction(const Case& c, MPI_Comm comm, const DemSettings& dem,
                                const CompressionSettings& compression, const CompactionPlan& plan);

// Smallest prime above 10000 + 1000·seed: distinct seeds give distinct LIGGGHTS seeds.
int liggghtsSeed(long long packingSeed);

} // namespace tabletsim::dem
