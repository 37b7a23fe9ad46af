#include "TimeFolder.h"

#include "Checksum.h"
#include "core/Error.h"
#include "core/Fault.h"
#include "core/NumberText.h"
#include "core/TimeName.h"
#include "tabletsim/BuildInfo.h"
#include "tabletsim/GitRevision.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>

namespace tabletsim::io {

namespace fs = std::filesystem;

namespace {

std::string nowUtc() {
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return buf;
}

} // namespace

TimeFolderWriter::TimeFolderWriter(const fs::path& parent, double time) : parent_(parent) {
    fs::create_directories(parent_);
    std::vector<double> others;
    for (const auto& e : listTimes(parent_)) others.push_back(e.time);
    name_ = timeName(time, distinctTimePrecision(time, others));
    tmp_ = parent_ / (name_ + ".tmp");
    fs::remove_all(tmp_);
    fs::create_directory(tmp_);
}

TimeFolderWriter::~TimeFolderWriter() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(tmp_, ec);
    }
}

void TimeFolderWriter::addStateFile(const std::string& fileName) {
    if (!fs::is_regular_file(tmp_ / fileName))
        throw Error("state file " + (tmp_ / fileName).string() + " was not written");
    stateFiles_.push_back(fileName);
    faultPoint("timeFolder.stateFile");
}

fs::path TimeFolderWriter::commit(TimeInfo info) {
    info.version = TABLETSIM_VERSION;
    info.gitRevision = TABLETSIM_GIT_REVISION;
    info.written = nowUtc();
    info.files.clear();
    for (const auto& f : stateFiles_) info.files.push_back({f, fs::file_size(tmp_ / f), hex(fileChecksum(tmp_ / f))});

    YAML::Emitter y;
    y << YAML::BeginMap;
    y << YAML::Key << "format" << YAML::Value << 1;
    y << YAML::Key << "time" << YAML::Value << exactText(info.time);
    y << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << name_;
    y << YAML::Key << "step" << YAML::Value << info.step;
    y << YAML::Key << "dt" << YAML::Value << exactText(info.dt);
    y << YAML::Key << "application" << YAML::Value << info.application;
    y << YAML::Key << "input" << YAML::Value << (info.input.empty() ? "none" : info.input);
    y << YAML::Key << "version" << YAML::Value << info.version;
    y << YAML::Key << "gitRevision" << YAML::Value << info.gitRevision;
    y << YAML::Key << "written" << YAML::Value << info.written;
    y << YAML::Key << "files" << YAML::Value << YAML::BeginSeq;
    for (const auto& f : info.files)
        y << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << f.name << YAML::Key << "bytes"
          << YAML::Value << f.bytes << YAML::Key << "checksum" << YAML::Value << f.checksum << YAML::EndMap;
    y << YAML::EndSeq;
    if (info.extra.IsDefined() && !info.extra.IsNull()) y << YAML::Key << "state" << YAML::Value << info.extra;
    y << YAML::EndMap;
    {
        std::ofstream out(tmp_ / "time.yaml");
        out << y.c_str() << '\n';
        out.close();
        if (!out) throw Error("cannot write " + (tmp_ / "time.yaml").string());
    }
    faultPoint("timeFolder.beforeRename");
    const fs::path final = parent_ / name_;
    if (fs::exists(final)) { // rewriting a time: keep the old one until the new one is in place
        const fs::path old = parent_ / (name_ + ".old.tmp");
        fs::remove_all(old);
        fs::rename(final, old);
        faultPoint("timeFolder.betweenRenames");
        fs::rename(tmp_, final);
        fs::remove_all(old);
    } else {
        fs::rename(tmp_, final);
    }
    committed_ = true;
    return final;
}

std::vector<TimeEntry> listTimes(const fs::path& parent) {
    std::vector<TimeEntry> out;
    if (!fs::is_directory(parent)) return out;
    // A run killed between the two renames of a rewrite left the complete old folder as
    // <t>.old.tmp and no <t>: put it back. Every rank of a run lists the times, so another may
    // have put it back first: then this rename finds nothing to move, and <t> is there.
    for (const auto& e : fs::directory_iterator(parent)) {
        const std::string n = e.path().filename().string();
        if (n.size() > 8 && n.ends_with(".old.tmp") && fs::exists(e.path() / "time.yaml")) {
            const fs::path original = parent / n.substr(0, n.size() - 8);
            std::error_code failed;
            if (!fs::exists(original)) fs::rename(e.path(), original, failed);
            if (failed && !fs::exists(original))
                throw Error("cannot put the complete time folder " + e.path().string() + " back as " +
                            original.string() + ": " + failed.message());
        }
    }
    for (const auto& e : fs::directory_iterator(parent)) {
        if (!e.is_directory()) continue;
        const auto t = parseTimeName(e.path().filename().string());
        if (t && fs::exists(e.path() / "time.yaml")) out.push_back({*t, e.path()});
    }
    std::sort(out.begin(), out.end(), [](const TimeEntry& a, const TimeEntry& b) { return a.time < b.time; });
    return out;
}

std::optional<TimeEntry> startTime(const fs::path& parent, const Control& control) {
    const auto times = listTimes(parent);
    if (times.empty()) {
        if (control.startFrom == StartFrom::startTime && control.startTime > 0)
            throw InputError("startFrom: startTime asks for time " + timeName(control.startTime) + " but " +
                             parent.string() + " holds no complete time folder");
        return std::nullopt;
    }
    switch (control.startFrom) {
    case StartFrom::latestTime:
        return times.back();
    case StartFrom::firstTime:
        return times.front();
    case StartFrom::startTime:
        for (const auto& t : times)
            if (timeName(t.time, 12) == timeName(control.startTime, 12)) return t;
        if (control.startTime == 0) return std::nullopt;
        {
            std::string have;
            for (const auto& t : times) have += " " + t.folder.filename().string();
            throw InputError("startTime " + timeName(control.startTime) + " has no complete time folder in " +
                             parent.string() + "; available:" + have);
        }
    }
    return std::nullopt;
}

TimeInfo readTimeInfo(const fs::path& folder, bool verify) {
    const fs::path file = folder / "time.yaml";
    YAML::Node y;
    try {
        y = YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) {
        throw Error(file.string() + ": cannot read: " + e.what());
    }
    TimeInfo info;
    try {
        info.time = y["time"].as<double>();
        info.step = y["step"].as<long long>();
        info.dt = y["dt"].as<double>();
        info.application = y["application"].as<std::string>();
        info.input = y["input"].as<std::string>();
        info.version = y["version"].as<std::string>();
        info.gitRevision = y["gitRevision"].as<std::string>();
        info.written = y["written"].as<std::string>();
        for (const auto& f : y["files"])
            info.files.push_back(
                {f["name"].as<std::string>(), f["bytes"].as<std::uintmax_t>(), f["checksum"].as<std::string>()});
        if (y["state"]) info.extra = y["state"];
    } catch (const YAML::Exception& e) {
        throw Error(file.string() + ": incomplete or damaged (" + e.what() + ")");
    }
    if (verify)
        for (const auto& f : info.files) {
            const fs::path p = folder / f.name;
            if (!fs::exists(p)) throw Error(p.string() + ": listed in time.yaml but missing");
            if (fs::file_size(p) != f.bytes)
                throw Error(p.string() + ": size " + std::to_string(fs::file_size(p)) + " bytes, time.yaml lists " +
                            std::to_string(f.bytes) + ": the file is truncated or was replaced");
            if (const std::string sum = hex(fileChecksum(p)); sum != f.checksum)
                throw Error(p.string() + ": checksum " + sum + " differs from " + f.checksum +
                            " in time.yaml: the file is corrupted");
        }
    return info;
}

} // namespace tabletsim::io
