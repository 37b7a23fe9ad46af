#include "core/TimeLoop.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <thread>

using namespace tabletsim;

TEST(TimeLoop, WritesAtEveryIntervalAndAtTheEnd) {
    test::CaptureCout quiet;
    Control control;
    const StageControl stage{1.0, 0.25};
    TimeLoop loop(0.0, 0, 0.01, stage, control);
    std::vector<double> writes;
    long long steps = 0;
    while (loop.run()) {
        ++steps;
        if (loop.writeNow()) writes.push_back(loop.time());
    }
    EXPECT_EQ(steps, 100);
    ASSERT_EQ(writes.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(writes[i], 0.25 * (i + 1), 1e-12);
    EXPECT_TRUE(loop.endReached());
    EXPECT_FALSE(loop.clockLimitReached());
}

TEST(TimeLoop, ContinuesFromAStartTimeOnTheSameWriteGrid) {
    test::CaptureCout quiet;
    Control control;
    TimeLoop loop(0.5, 50, 0.01, StageControl{1.0, 0.25}, control);
    std::vector<double> writes;
    while (loop.run())
        if (loop.writeNow()) writes.push_back(loop.time());
    ASSERT_EQ(writes.size(), 2u);
    EXPECT_NEAR(writes[0], 0.75, 1e-12);
    EXPECT_EQ(loop.step(), 100);
}

TEST(TimeLoop, MaxClockTimeWritesThenStops) {
    test::CaptureCout quiet;
    Control control;
    control.maxClockTime = 0.05; // s of wall time
    TimeLoop loop(0.0, 0, 0.01, StageControl{1000.0, 500.0}, control);
    long long steps = 0;
    bool wroteLast = false;
    while (loop.run()) {
        ++steps;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        wroteLast = loop.writeNow();
    }
    EXPECT_TRUE(loop.clockLimitReached());
    EXPECT_TRUE(wroteLast) << "the step that hits maxClockTime writes a time folder";
    EXPECT_LT(steps, 1000);
    EXPECT_NE(quiet.text.str().find("maxClockTime"), std::string::npos);
}
