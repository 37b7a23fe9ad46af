#include "io/AtomicFile.h"

#include "core/Error.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace tabletsim::io {

AtomicReplace::AtomicReplace(std::filesystem::path target)
    : target_(std::move(target)), temporary_(target_.string() + ".tmp") {}

AtomicReplace::~AtomicReplace() {
    if (!committed_) {
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
    }
}

void AtomicReplace::commit() {
    std::error_code ec;
    std::filesystem::rename(temporary_, target_, ec);
    if (ec) throw Error("cannot rename '" + temporary_.string() + "' to '" + target_.string() + "': " + ec.message());
    committed_ = true;
}

void writeTextAtomically(const std::filesystem::path& path, std::string_view text) {
    AtomicReplace file(path);
    {
        std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
        if (!out) throw Error("cannot open '" + file.temporary().string() + "' for writing: " + std::strerror(errno));
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.close();
        if (!out) throw Error("write error on '" + file.temporary().string() + "'");
    }
    file.commit();
}

} // namespace tabletsim::io
