#pragma once
// system/control.yaml: where a stage starts, when it ends and writes, wall-clock limits, and
// the function objects (probes, sampling zone, torque) that write postProcessing/.
#include "Dict.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace tabletsim {

enum class StartFrom { latestTime, startTime, firstTime };

struct StageControl {
    double endTime = 0;       // s
    double writeInterval = 0; // s
};

struct FunctionObject {
    std::string name;
    std::string type;                                    // probes | samplingZone | profiles | torque
    std::map<std::string, std::array<double, 3>> points; // probes: named points (m)
    std::vector<std::string> fields;                     // probes: what to sample
    std::vector<double> heights;                         // profiles: heights above the vessel bottom (m)
    double writeInterval = 0;                            // s; 0: every step that writes
};

// When the spin-up counts the flow as developed: over the last `window` revolutions the trend of
// the revolution means of the volume-mean kinetic energy and of the paddle torque, each a
// least-squares line, moves the mean by less than `tolerance` (relative) over the window, or by
// less than its own 95 % confidence half-width (the trend is lost in the scatter); and at least
// minimumRevolutions counted. The energy is sampled `samplesPerRevolution` times a revolution,
// the torque once per degree.
struct DevelopedFlow {
    double tolerance = 0.01;
    int samplesPerRevolution = 36;
    int minimumRevolutions = 3;
    int window = 5;
};

struct Control {
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    double maxClockTime = 0; // s; 0: none
    double progressInterval = 10;
    bool binaryVtk = true;
    StageControl spinUp, dissolution;
    DevelopedFlow developedFlow; // spinUp: developedFlow
    double particleSampleInterval = 0; // dissolution: sampleInterval (s between postProcessing/particles rows)
    std::vector<FunctionObject> functions;
};

Control readControl(const Dict& control);
const std::vector<std::string>& functionObjectTypes();

} // namespace tabletsim
