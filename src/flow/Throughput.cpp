#include "Throughput.h"

#include "io/AtomicFile.h"
#include "core/Case.h"
#include "core/Dict.h"
#include "core/Error.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tabletsim::flow {

namespace fs = std::filesystem;

fs::path measuredThroughputFile() {
    if (const char* f = std::getenv("TABLETSIM_THROUGHPUT")) return f;
    const char* home = std::getenv("HOME");
    return fs::path(home ? home : "/tmp") / ".tabletsim" / "throughput.yaml";
}

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
        }
    return "unknown";
}

namespace {

Throughput parse(const fs::path& file) {
    const YAML::Node y = YAML::LoadFile(file.string());
    Throughput t;
    t.vesselMlups = y["vessel"].as<double>();
    for (const auto& kv : y["box"]) t.box[kv.first.as<std::string>()] = kv.second.as<double>();
    if (y["demParticleStep"]) t.demParticleStep = y["demParticleStep"].as<double>();
    if (y["demTabletParticleStep"]) t.demTabletParticleStep = y["demTabletParticleStep"].as<double>();
    t.source = file.string() + " (" + y["cpu"].as<std::string>() + ", " + std::to_string(y["threads"].as<int>()) +
               " threads, " + y["measured"].as<std::string>() + ")";
    return t;
}

} // namespace

Throughput readThroughput() {
    const fs::path measured = measuredThroughputFile();
    if (fs::exists(measured)) {
        try {
            const YAML::Node y = YAML::LoadFile(measured.string());
            if (y["cpu"] && y["cpu"].as<std::string>() == cpuModel()) {
                Throughput t = parse(measured);
                const Throughput etc = parse(etcDir() / "throughput.yaml");
                if (t.demParticleStep <= 0) t.demParticleStep = etc.demParticleStep;
                if (t.demTabletParticleStep <= 0) t.demTabletParticleStep = etc.demTabletParticleStep;
                return t;
            }
        } catch (const YAML::Exception&) {
            // a broken measurement file: fall back to the default, as if none were there
        }
    }
    Throughput t = parse(etcDir() / "throughput.yaml");
    t.source += "; the default (run build/bin/lbmThroughput to measure this machine)";
    return t;
}

void writeThroughput(const fs::path& file, const Throughput& t, const std::string& cpu, int threads) {
    YAML::Emitter y;
    y << YAML::BeginMap << YAML::Key << "format" << YAML::Value << 1;
    y << YAML::Key << "cpu" << YAML::Value << cpu << YAML::Key << "threads" << YAML::Value << threads;
    y << YAML::Key << "measured" << YAML::Value << t.source;
    y << YAML::Key << "vessel" << YAML::Value << t.vesselMlups;
    y << YAML::Key << "box" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : t.box) y << YAML::Key << k << YAML::Value << v;
    y << YAML::EndMap << YAML::EndMap;
    fs::create_directories(file.parent_path());
    io::writeTextAtomically(file, std::string("# written by lbmThroughput; checkCase estimates run times from it\n") +
                                  y.c_str() + "\n");
}

double expectedVesselMlups(const Throughput& t, const lbm::FluidSettings& f) {
    const std::string key = f.collision + (f.les ? "+les" : "") + (f.doublePrecision ? " fp64" : " fp32");
    const auto ref = t.box.find("trt+les fp32"), own = t.box.find(key);
    if (ref == t.box.end() || own == t.box.end() || ref->second <= 0) return t.vesselMlups;
    return t.vesselMlups * own->second / ref->second;
}

} // namespace tabletsim::flow
