#pragma once
// What checkCase estimates run times from: the MLUPS lbmThroughput measured on this machine,
// stored in $HOME/.tabletsim/throughput.yaml (or $TABLETSIM_THROUGHPUT), else the documented
// default in etc/throughput.yaml (measured on the project's 2-core machine, docs/performance.md).
#include "lbm/FluidSettings.h"

#include <filesystem>
#include <map>
#include <string>

namespace tabletsim::flow {

struct Throughput {
    std::string source;                  // the file it came from and what measured it
    double vesselMlups = 0;              // fp32 trt+les with the paddle, all cores, bounding-box cells
    std::map<std::string, double> box;   // "<op>[+les] <fp32|fp64>" → MLUPS, all cores, periodic box
    // Wall seconds per particle per DEM step of the coupled stage (one thread, a moving heap with
    // Hertz contacts and the vessel's walls; 0: not measured). lbmThroughput does not measure
    // it: a machine's own file takes it from etc/throughput.yaml.
    double demParticleStep = 0;
    // The same for a compacted tablet at rest on the vessel bottom: the compaction's contacts
    // (EEPA) and its bonds (dem::BondNetwork), the walls of the vessel and the paddle.
    double demTabletParticleStep = 0;
};

std::filesystem::path measuredThroughputFile();

// The measured file when there is one for this CPU, else etc/throughput.yaml.
Throughput readThroughput();
void writeThroughput(const std::filesystem::path& file, const Throughput& t, const std::string& cpu, int threads);

// This machine's CPU model, as /proc/cpuinfo names it ("unknown" when it does not).
std::string cpuModel();

// MLUPS expected for the settings' operator, LES and precision in the vessel: the vessel figure
// scaled by the box ratio of this kernel to fp32 trt+les.
double expectedVesselMlups(const Throughput& t, const lbm::FluidSettings& f);

} // namespace tabletsim::flow
