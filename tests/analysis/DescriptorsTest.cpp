#include "TestData.h"
#include "analysis/Descriptors.h"
#include "analysis/UspAcceptance.h"
#include "core/Error.h"

#include <gtest/gtest.h>

using namespace tabletsim;
using namespace tabletsim::analysis;
using namespace tabletsim::analysis::test;

// MDT and DE of the reference profile, by hand: MDT = (5*20 + 15*20 + 25*20 + 37.5*20) / 80 = 20.625 min;
// DE = area (100 + 300 + 500 + 1050 = 1950 %min) / (100 % * 45 min) = 43.33 %.
TEST(Descriptors, MdtAndDe) {
    const std::vector<double> t{0, 10, 20, 30, 45}, F{0, 20, 40, 60, 80};
    EXPECT_NEAR(meanDissolutionTime(t, F), 20.625, 1e-12);
    EXPECT_NEAR(dissolutionEfficiency(t, F), 100.0 * 1950.0 / 4500.0, 1e-12);
    EXPECT_NEAR(dissolutionEfficiency(t, F, 20), 100.0 * 400.0 / 2000.0, 1e-12);
}

// data/usp711.yaml: each stage of Acceptance Tables 1 and 2 passed and failed.
TEST(UspAcceptance, Stages) {
    for (const auto& c : yamlFile("usp711.yaml")["immediateRelease"]) {
        SCOPED_TRACE(c["note"].as<std::string>());
        const auto r = immediateRelease(c["units"].as<std::vector<double>>(), c["Q"].as<double>());
        EXPECT_EQ(r.verdict.substr(0, c["verdict"].as<std::string>().size()), c["verdict"].as<std::string>()) << r.verdict;
    }
    for (const auto& c : yamlFile("usp711.yaml")["extendedRelease"]) {
        SCOPED_TRACE(c["note"].as<std::string>());
        const auto limits = parseErLimits(c["limits"].as<std::string>());
        const auto r = extendedRelease(limits, c["units"].as<std::vector<std::vector<double>>>());
        EXPECT_EQ(r.verdict.substr(0, c["verdict"].as<std::string>().size()), c["verdict"].as<std::string>()) << r.verdict;
    }
    EXPECT_THROW(parseErLimits("60:20-x"), InputError);
}
