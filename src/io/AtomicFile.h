#pragma once
// Every io writer writes "<file>.tmp" and renames it over <file> only when complete: rename is
// atomic on POSIX, so a reader (ParaView, a restarted run) never sees a half-written file and a
// killed run leaves the previous version intact.
#include <filesystem>
#include <string_view>

namespace tabletsim::io {

class AtomicReplace {
public:
    explicit AtomicReplace(std::filesystem::path target);
    AtomicReplace(const AtomicReplace&) = delete;
    AtomicReplace& operator=(const AtomicReplace&) = delete;
    // Removes the temporary unless commit() succeeded, so failed writes leave no debris.
    ~AtomicReplace();

    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temporary() const { return temporary_; }
    // Renames temporary() to target(); throws tabletsim::Error naming both on failure.
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    bool committed_ = false;
};

// Writes text to path via AtomicReplace; throws tabletsim::Error naming the file.
void writeTextAtomically(const std::filesystem::path& path, std::string_view text);

} // namespace tabletsim::io
