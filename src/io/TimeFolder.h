#pragma once
// Time folders, OpenFOAM style: <t>/ named from physical seconds, holding time.yaml (what
// wrote it, from what, and every state file with its size and checksum). A folder is written
// as <t>.tmp/ and renamed when complete, so no stage ever reads a half-written one and a
// killed run continues from its last complete folder.
#include "core/Control.h"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tabletsim::io {

struct StateFileEntry {
    std::string name;
    std::uintmax_t bytes = 0;
    std::string checksum; // 16 hex digits (io/Checksum.h)
};

struct TimeInfo {
    double time = 0; // s
    long long step = 0;
    double dt = 0; // s
    std::string application;
    std::string input;                         // the folder this run started from ("none" from rest)
    std::string version, gitRevision, written; // filled in by commit()
    std::vector<StateFileEntry> files;         // filled in by commit()
    YAML::Node extra;                          // application state, e.g. {paddleAngle: 1.2}
};

class TimeFolderWriter {
public:
    // Creates <parent>/<name>.tmp/, removing a stale one a killed run left behind. The name
    // gets more digits when 6 would collide with a folder already in `parent`.
    TimeFolderWriter(const std::filesystem::path& parent, double time);
    ~TimeFolderWriter(); // not committed: the .tmp folder is removed
    TimeFolderWriter(const TimeFolderWriter&) = delete;
    TimeFolderWriter& operator=(const TimeFolderWriter&) = delete;

    const std::filesystem::path& path() const { return tmp_; } // write files here
    const std::string& name() const { return name_; }
    // A file in path() that a continued run needs: listed in time.yaml with size and checksum.
    void addStateFile(const std::string& fileName);
    // Writes time.yaml and renames <name>.tmp to <name> (replacing an older <name>).
    std::filesystem::path commit(TimeInfo info);

private:
    std::filesystem::path parent_, tmp_;
    std::string name_;
    std::vector<std::string> stateFiles_;
    bool committed_ = false;
};

struct TimeEntry {
    double time;
    std::filesystem::path folder;
};

// Complete time folders in `parent` (a number as name, time.yaml inside), by time.
std::vector<TimeEntry> listTimes(const std::filesystem::path& parent);

// The folder a run starts from under control.yaml's startFrom, or none (start from rest).
std::optional<TimeEntry> startTime(const std::filesystem::path& parent, const Control& control);

// Reads time.yaml; with `verify`, refuses a state file whose size or checksum differs.
TimeInfo readTimeInfo(const std::filesystem::path& folder, bool verify = true);

} // namespace tabletsim::io
