#include "core/TimeName.h"

#include <gtest/gtest.h>

using namespace tabletsim;

TEST(TimeName, OpenFoamStyle) {
    EXPECT_EQ(timeName(0.0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.5), "0.5");
    EXPECT_EQ(timeName(1.25), "1.25");
    EXPECT_EQ(timeName(10.0), "10");
    EXPECT_EQ(timeName(1e-5), "1e-05");
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3"); // round-off does not leak into the name
}

TEST(TimeName, PrecisionRaisedOnlyWhenNamesCollide) {
    const std::vector<double> existing{1.0, 1.0000001};
    EXPECT_EQ(timeName(1.0000001), timeName(1.0)); // at 6 digits both are "1"
    const int p = distinctTimePrecision(1.0000001, existing);
    EXPECT_EQ(p, 8);
    EXPECT_EQ(timeName(1.0000001, p), "1.0000001");
    EXPECT_EQ(distinctTimePrecision(2.5, existing), defaultTimePrecision);
}

TEST(TimeName, ParsesOnlyWholeNumbers) {
    EXPECT_EQ(parseTimeName("0.5").value(), 0.5);
    EXPECT_EQ(parseTimeName("1e-05").value(), 1e-5);
    EXPECT_FALSE(parseTimeName("0.5.tmp"));
    EXPECT_FALSE(parseTimeName("constant"));
    EXPECT_FALSE(parseTimeName(""));
}
