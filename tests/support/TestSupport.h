#pragma once
// Helpers shared by every test: a scratch folder per test, reading a whole file, capturing
// std::cout, and checking the message of a tabletsim::Error.
#include "core/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <unistd.h>

namespace tabletsim::test {

// A fresh folder under the system temporary directory, named after the process and the
// running test so that parallel ctest runs never share one; removed with everything in it.
class TempDir {
public:
    TempDir() : TempDir(static_cast<long>(::getpid()), true) {}

    // Named after `processId` instead of this process: the ranks of one MPI job pass rank 0's
    // pid to share a folder, and only the `owner` rank creates and removes it.
    TempDir(long processId, bool owner) : owner_(owner) {
        std::string name = "tabletsim-test-" + std::to_string(processId);
        if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
            name += std::string("-") + info->test_suite_name() + "-" + info->name();
        for (char& c : name)
            if (c == '/') c = '_'; // typed and parameterised tests: "Suite/0"
        path_ = std::filesystem::temp_directory_path() / name;
        if (owner_) {
            std::filesystem::remove_all(path_);
            std::filesystem::create_directories(path_);
        }
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    ~TempDir() {
        std::error_code ignored;
        if (owner_) std::filesystem::remove_all(path_, ignored);
    }

    const std::filesystem::path& path() const { return path_; }
    operator const std::filesystem::path&() const { return path_; }
    std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
    bool owner_;
};

// The whole file as bytes; empty when it cannot be opened.
inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Captures std::cout in `text` for the lifetime of the object.
struct CaptureCout {
    std::ostringstream text;
    std::streambuf* old = std::cout.rdbuf(text.rdbuf());
    CaptureCout() = default;
    CaptureCout(const CaptureCout&) = delete;
    CaptureCout& operator=(const CaptureCout&) = delete;
    ~CaptureCout() { std::cout.rdbuf(old); }
};

// Runs f, expecting tabletsim::Error whose message contains every one of `parts`.
template <class F>
void expectErrorContaining(F&& f, std::initializer_list<std::string> parts) {
    try {
        f();
        ADD_FAILURE() << "expected tabletsim::Error";
    } catch (const tabletsim::Error& e) {
        const std::string what = e.what();
        for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    }
}

} // namespace tabletsim::test
