// Progress lines at a fixed wall-clock interval with time, steps/s, MLUPS, percent and ETA;
// warnings counted; the run ends with End.
#include "core/Log.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <thread>

using namespace tabletsim;
using tabletsim::test::CaptureCout;

TEST(Progress, PrintsAtTheIntervalWithRateMlupsPercentAndEta) {
    CaptureCout capture;
    Progress progress(1.0, 1e6, 0.05); // 1 s simulated, 1e6 cells, a line every 50 ms
    const auto start = std::chrono::steady_clock::now();
    int lines = 0;
    double firstAt = -1;
    for (int step = 0; step <= 100; ++step) {
        if (progress.update(step * 0.01, step)) {
            ++lines;
            if (firstAt < 0) firstAt = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(3));
    }
    const std::string out = capture.text.str();
    EXPECT_GE(lines, 3) << out;
    EXPECT_LT(firstAt, 0.05 + 0.02) << "the first line comes within one interval";
    const std::regex line(
        R"(Time = [0-9.e+-]+ s  step [0-9]+  [0-9.]+ %  [0-9.]+ steps/s  [0-9.]+ MLUPS  ETA \d\d:\d\d:\d\d)");
    EXPECT_TRUE(std::regex_search(out, line)) << out;
}

TEST(Log, WarningsAreCountedAndEndIsLast) {
    CaptureCout capture;
    const int before = Log::warnings();
    Log::warning("latticeTipVelocity = 0.2 gives Ma = 0.35: lower latticeTipVelocity in system/fluid.yaml");
    EXPECT_EQ(Log::warnings(), before + 1);
    Log::end();
    const std::string out = capture.text.str();
    EXPECT_NE(out.find("--> Warning: latticeTipVelocity"), std::string::npos);
    EXPECT_NE(out.find("ExecutionTime = "), std::string::npos);
    EXPECT_EQ(out.substr(out.size() - 4), "End\n");
}

TEST(Log, ClockFormat) {
    EXPECT_EQ(formatClock(0), "00:00:00");
    EXPECT_EQ(formatClock(3723), "01:02:03");
    EXPECT_EQ(formatClock(-1), "--:--:--");
}

TEST(Log, BannerProgressAndEndInOneLog) {
    CaptureCout capture;
    printBanner({"spinUpFlow", {"spinUpFlow", "-case", "c"}, "/tmp/c", 2});
    Progress progress(1.0, 0.0, 0.01);
    for (int step = 1; step <= 5; ++step) {
        std::this_thread::sleep_for(std::chrono::milliseconds(12));
        progress.update(0.1 * step, step);
    }
    Log::end();
    const std::string out = capture.text.str();
    for (const char* field :
         {"Application   : spinUpFlow", "Version       : ", "(git ", "Command       : spinUpFlow -case c",
          "Date          : ", "Host          : ", "Ranks         : 2", "Case          : /tmp/c",
          "Libraries     : LIGGGHTS ", "VTK 9", "yaml-cpp 0.7", "MPI"})
        EXPECT_NE(out.find(field), std::string::npos) << field << "\n" << out;
    EXPECT_NE(out.find("Time = "), std::string::npos) << out;
    EXPECT_NE(out.find(" steps/s"), std::string::npos) << out;
    EXPECT_EQ(out.substr(out.size() - 4), "End\n");
}
