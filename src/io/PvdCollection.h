#pragma once
// A ParaView .pvd collection: one entry per written dataset, keyed by time and part (several
// datasets at one time, e.g. part 0 the fields and part 1 the paddle surface). The whole file is
// rewritten atomically after every add, so ParaView can open it while a run is going and a
// killed run leaves a valid file.
#include <filesystem>
#include <string>
#include <vector>

namespace tabletsim::io {

struct PvdEntry {
    double time = 0.0;
    std::string file; // relative to the .pvd's folder, '/' separated
    int part = 0;
    std::string group;
};

class PvdCollection {
public:
    // An empty collection; nothing is written until add() or write().
    explicit PvdCollection(std::filesystem::path pvd);

    // Reads an existing .pvd (one written by this class or by VTK); throws tabletsim::Error
    // naming the file if it is missing or not a VTK collection.
    static PvdCollection load(const std::filesystem::path& pvd);
    // load() if the file exists, else an empty collection: what a (re)started run wants.
    static PvdCollection loadOrCreate(const std::filesystem::path& pvd);

    // Appends and rewrites the file. An absolute `file` is made relative to the .pvd's folder.
    void add(double time, const std::filesystem::path& file, int part = 0, const std::string& group = {});
    // Drops entries with time > t (a run restarted from t) and rewrites the file.
    void dropAfter(double time);
    // Writes <pvd>.tmp and renames it over <pvd>.
    void write() const;

    const std::filesystem::path& path() const { return path_; }
    const std::vector<PvdEntry>& entries() const { return entries_; }

private:
    std::filesystem::path path_;
    std::vector<PvdEntry> entries_;
};

} // namespace tabletsim::io
