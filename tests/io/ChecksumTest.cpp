#include "io/Checksum.h"

#include "TestSupport.h"

#include <fstream>

using namespace tabletsim::io;
namespace test = tabletsim::test;

// Published FNV-1a 64 test vectors (Landon Curt Noll's FNV page, "test_fnv.c").
TEST(Checksum, KnownAnswers) {
    EXPECT_EQ(checksum("", 0), 0xcbf29ce484222325ULL);
    EXPECT_EQ(checksum("a", 1), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(checksum("foobar", 6), 0x85944171f73967e8ULL);
}

TEST(Checksum, IncrementalEqualsOneShot) {
    const std::string text = "lbm.populations and some more bytes";
    Fnv1a64 h;
    h.update(text.substr(0, 7));
    h.update(text.data() + 7, text.size() - 7);
    EXPECT_EQ(h.value(), checksum(text.data(), text.size()));
}

TEST(Checksum, Hex) {
    EXPECT_EQ(hex(0), "0000000000000000");
    EXPECT_EQ(hex(0xaf63dc4c8601ec8cULL), "af63dc4c8601ec8c");
}

TEST(Checksum, FileStreamsWholeFile) {
    test::TempDir dir;
    // Larger than the read buffer, so several reads are chained.
    std::string content(200000, '\0');
    for (std::size_t i = 0; i < content.size(); ++i) content[i] = static_cast<char>(i * 7 + 3);
    std::ofstream(dir / "blob", std::ios::binary) << content;
    EXPECT_EQ(fileChecksum(dir / "blob"), checksum(content.data(), content.size()));
    test::expectErrorContaining([&] { fileChecksum(dir / "missing"); }, {"missing"});
}
