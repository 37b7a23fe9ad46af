// Time folders: names, time.yaml, atomic commit, fault in the middle of a write, checksum
// refusal of a damaged state file, startFrom.
#include "io/TimeFolder.h"
#include "core/Error.h"
#include "io/StateFile.h"

#include "TestSupport.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <numeric>

using namespace tabletsim;
namespace fs = std::filesystem;

namespace {

struct TimeFolders : ::testing::Test {
    test::TempDir dir;

    // A folder at time t with two state files of n floats each.
    fs::path write(double t, std::size_t n = 1000) {
        io::TimeFolderWriter w(dir, t);
        std::vector<float> f(n);
        std::iota(f.begin(), f.end(), float(t));
        io::writeState(w.path() / "populations.state", "lbm.populations", std::span<const float>(f));
        w.addStateFile("populations.state");
        io::writeState(w.path() / "solid.state", "lbm.solidFraction", std::span<const float>(f));
        w.addStateFile("solid.state");
        io::TimeInfo info;
        info.time = t;
        info.step = static_cast<long long>(t * 100);
        info.dt = 0.01;
        info.application = "timeFolderTest";
        info.input = "none";
        info.extra = YAML::Load("{paddleAngle: 1.25}");
        return w.commit(info);
    }
};

} // namespace

TEST_F(TimeFolders, CommitWritesTimeYamlAndRenames) {
    const fs::path p = write(0.5);
    EXPECT_EQ(p.filename(), "0.5");
    EXPECT_FALSE(fs::exists(dir / "0.5.tmp"));
    const io::TimeInfo info = io::readTimeInfo(p);
    EXPECT_EQ(info.time, 0.5);
    EXPECT_EQ(info.step, 50);
    EXPECT_EQ(info.application, "timeFolderTest");
    EXPECT_FALSE(info.version.empty());
    EXPECT_FALSE(info.gitRevision.empty());
    ASSERT_EQ(info.files.size(), 2u);
    EXPECT_EQ(info.files[0].checksum.size(), 16u);
    EXPECT_EQ(info.extra["paddleAngle"].as<double>(), 1.25);
}

TEST_F(TimeFolders, NameGetsMoreDigitsWhenTimesCollide) {
    write(1.0);
    const fs::path p = write(1.0000001);
    EXPECT_EQ(p.filename(), "1.0000001");
    const auto times = io::listTimes(dir);
    ASSERT_EQ(times.size(), 2u);
    EXPECT_EQ(times[1].time, 1.0000001);
}

TEST_F(TimeFolders, UncommittedFolderIsRemovedAndIgnored) {
    write(0.1);
    {
        io::TimeFolderWriter w(dir, 0.2);
        std::ofstream(w.path() / "partial") << "x";
        EXPECT_TRUE(fs::exists(dir / "0.2.tmp"));
    } // an exception unwinding here leaves nothing behind
    EXPECT_FALSE(fs::exists(dir / "0.2.tmp"));
    ASSERT_EQ(io::listTimes(dir).size(), 1u);
}

TEST_F(TimeFolders, FaultInTheMiddleLeavesLastCompleteFolderAndNextStartContinues) {
    write(0.1);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // Killed after the first of two state files of the folder 0.2 (no cleanup runs).
        setenv("TABLETSIM_FAULT_AT", "timeFolder.stateFile", 1);
        setenv("TABLETSIM_FAULT_COUNT", "1", 1);
        write(0.2);
        std::_Exit(0); // not reached
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 86) << "the fault was not injected";
    EXPECT_TRUE(fs::exists(dir / "0.2.tmp")); // the half-written folder stays as .tmp
    EXPECT_FALSE(fs::exists(dir / "0.2"));

    Control control; // startFrom: latestTime
    const auto start = io::startTime(dir, control);
    ASSERT_TRUE(start);
    EXPECT_EQ(start->time, 0.1);
    EXPECT_NO_THROW(io::readTimeInfo(start->folder)); // readable and its checksums hold
    const fs::path again = write(0.2);                // the continued run writes 0.2 over the stale .tmp
    EXPECT_FALSE(fs::exists(dir / "0.2.tmp"));
    EXPECT_NO_THROW(io::readTimeInfo(again));
    EXPECT_EQ(io::startTime(dir, control)->time, 0.2);
}

TEST_F(TimeFolders, FaultWhileRewritingATimeKeepsTheOldFolder) {
    for (const char* point : {"timeFolder.beforeRename", "timeFolder.betweenRenames"}) {
        write(0.3);
        const pid_t child = fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            setenv("TABLETSIM_FAULT_AT", point, 1);
            write(0.3);
            std::_Exit(0);
        }
        int status = 0;
        waitpid(child, &status, 0);
        ASSERT_EQ(WEXITSTATUS(status), 86) << point;
        const auto times = io::listTimes(dir); // recovers the old folder if need be
        ASSERT_EQ(times.size(), 1u) << point;
        EXPECT_NO_THROW(io::readTimeInfo(dir / "0.3")) << point;
    }
}

TEST_F(TimeFolders, DamagedStateFileIsRefusedWithItsName) {
    const fs::path p = write(0.4);
    {
        std::fstream f(p / "solid.state", std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(200);
        f.put('\x7f');
    }
    try {
        io::readTimeInfo(p);
        FAIL() << "a corrupted state file was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("solid.state"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("corrupted"), std::string::npos) << e.what();
    }
    fs::resize_file(p / "populations.state", 100);
    try {
        io::readTimeInfo(p);
        FAIL() << "a truncated state file was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("populations.state"), std::string::npos) << e.what();
    }
}

TEST_F(TimeFolders, StartFromChoices) {
    write(0.1);
    write(0.2);
    write(0.3);
    Control c;
    c.startFrom = StartFrom::firstTime;
    EXPECT_EQ(io::startTime(dir, c)->time, 0.1);
    c.startFrom = StartFrom::latestTime;
    EXPECT_EQ(io::startTime(dir, c)->time, 0.3);
    c.startFrom = StartFrom::startTime;
    c.startTime = 0.2;
    EXPECT_EQ(io::startTime(dir, c)->time, 0.2);
    c.startTime = 0.25;
    EXPECT_THROW(io::startTime(dir, c), InputError);
}
