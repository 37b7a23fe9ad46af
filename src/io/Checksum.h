#pragma once
// 64-bit FNV-1a checksums (Fowler–Noll–Vo, http://www.isthe.com/chongo/tech/comp/fnv/):
// simple, byte-order independent and with published test vectors, which is all a restart
// file needs to catch truncation and bit rot. It is not a cryptographic hash, and it runs at
// roughly 0.8 GB/s (one byte per step), which is small beside writing the state itself.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace tabletsim::io {

class Fnv1a64 {
public:
    static constexpr std::uint64_t offsetBasis = 0xcbf29ce484222325ULL;
    static constexpr std::uint64_t prime = 0x100000001b3ULL;

    void update(const void* data, std::size_t n) noexcept;
    void update(std::span<const std::byte> bytes) noexcept { update(bytes.data(), bytes.size()); }
    void update(std::string_view text) noexcept { update(text.data(), text.size()); }
    std::uint64_t value() const noexcept { return state_; }

private:
    std::uint64_t state_ = offsetBasis;
};

// The checksum used throughout io (state files, time.yaml records).
using Checksum = Fnv1a64;

std::uint64_t checksum(const void* data, std::size_t n) noexcept;

// Streams the whole file; throws tabletsim::Error naming the file if it cannot be read.
std::uint64_t fileChecksum(const std::filesystem::path& file);

// 16 lower-case hex digits, zero padded, as written to time.yaml and error messages.
std::string hex(std::uint64_t value);

} // namespace tabletsim::io
