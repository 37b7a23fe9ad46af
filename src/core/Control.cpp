#include "Control.h"

namespace tabletsim {

const std::vector<std::string>& functionObjectTypes() {
    static const std::vector<std::string> types{"probes", "samplingZone", "profiles", "torque"};
    return types;
}

namespace {

StageControl readStage(const Dict& d) {
    StageControl s;
    s.endTime = d.number("endTime", Range::positive());
    s.writeInterval = d.number("writeInterval", Range::positive());
    if (s.writeInterval > s.endTime) d.fail("writeInterval", "is longer than endTime: no time folder would be written");
    return s;
}

FunctionObject readFunction(const std::string& name, const Dict& d) {
    FunctionObject f;
    f.name = name;
    f.type = d.word("type", functionObjectTypes());
    if (d.has("writeInterval")) f.writeInterval = d.number("writeInterval", Range::atLeast(0));
    if (f.type == "probes") {
        const Dict points = d.sub("points");
        for (const auto& p : points.userKeys()) {
            const auto v = points.vector(p, 3);
            f.points[p] = {v[0], v[1], v[2]};
        }
        if (f.points.empty()) d.fail("points", "give at least one named point, e.g. points: {top: [0, 0, 0.1]}");
        f.fields = d.has("fields") ? d.words("fields", {"U", "p", "C"}) : std::vector<std::string>{"U", "p"};
    }
    if (f.type == "profiles") f.heights = d.numbers("heights", Range::positive(), 1);
    return f;
}

} // namespace

Control readControl(const Dict& d) {
    Control c;
    const std::string from = d.word("startFrom", {"latestTime", "startTime", "firstTime"});
    c.startFrom = from == "latestTime"  ? StartFrom::latestTime
                  : from == "startTime" ? StartFrom::startTime
                                        : StartFrom::firstTime;
    c.startTime = d.number("startTime", Range::atLeast(0));
    c.maxClockTime = d.number("maxClockTime", Range::atLeast(0));
    c.progressInterval = d.number("progressInterval", Range::above(0));
    c.binaryVtk = d.word("writeFormat", {"binary", "ascii"}) == "binary";
    c.spinUp = readStage(d.sub("spinUp"));
    const Dict developed = d.sub("spinUp").sub("developedFlow");
    c.developedFlow.tolerance = developed.number("tolerance", Range{0.0, 1.0, true, true});
    c.developedFlow.samplesPerRevolution =
        static_cast<int>(developed.integer("samplesPerRevolution", Range::between(1, 10000)));
    c.developedFlow.minimumRevolutions = static_cast<int>(developed.integer("minimumRevolutions", Range::between(2, 100000)));
    // A line through fewer than 5 means has too little scatter left to judge it by.
    c.developedFlow.window = static_cast<int>(developed.integer("window", Range::between(5, 1000)));
    c.dissolution = readStage(d.sub("dissolution"));
    c.particleSampleInterval = d.sub("dissolution").number("sampleInterval", Range::positive());
    const Dict functions = d.sub("functions");
    for (const auto& name : functions.userKeys()) c.functions.push_back(readFunction(name, functions.sub(name)));
    return c;
}

} // namespace tabletsim
