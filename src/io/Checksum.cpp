#include "io/Checksum.h"

#include "core/Error.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace tabletsim::io {

void Fnv1a64::update(const void* data, std::size_t n) noexcept {
    const auto* bytes = static_cast<const unsigned char*>(data);
    std::uint64_t h = state_;
    for (std::size_t i = 0; i < n; ++i) {
        h ^= bytes[i];
        h *= prime;
    }
    state_ = h;
}

std::uint64_t checksum(const void* data, std::size_t n) noexcept {
    Fnv1a64 h;
    h.update(data, n);
    return h.value();
}

std::uint64_t fileChecksum(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error("cannot open '" + file.string() + "' for reading: " + std::strerror(errno));
    Fnv1a64 h;
    std::array<char, 1 << 16> buffer{};
    while (in) {
        in.read(buffer.data(), buffer.size());
        h.update(buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw Error("read error in '" + file.string() + "'");
    return h.value();
}

std::string hex(std::uint64_t value) {
    static constexpr char digits[] = "0123456789abcdef";
    std::string out(16, '0');
    for (int i = 15; i >= 0; --i, value >>= 4) out[static_cast<std::size_t>(i)] = digits[value & 0xf];
    return out;
}

} // namespace tabletsim::io
