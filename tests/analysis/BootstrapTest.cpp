#include "TestData.h"
#include "analysis/Bootstrap.h"
#include "analysis/Distributions.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tabletsim;
using namespace tabletsim::analysis;
using namespace tabletsim::analysis::test;

// data/shah1998/expected.yaml "bootstrap": published intervals within the stated Monte-Carlo tolerance.
TEST(Bootstrap, PublishedIntervals) {
    const Profile ref = readProfile(data("shah1998/ref.csv"));
    for (const auto& c : yamlFile("shah1998/expected.yaml")["bootstrap"]) {
        SCOPED_TRACE(c["test"].as<std::string>());
        const Profile test = readProfile(data("shah1998/" + c["test"].as<std::string>()));
        const Comparison cmp = compare(ref, test, ruleSet(c["rules"].as<std::string>()), false);
        BootstrapOptions o;
        o.resamples = c["resamples"].as<int>();
        o.estimator = c["estimator"].as<std::string>() == "expected" ? F2Estimator::expected : F2Estimator::estimated;
        o.reselectPoints = c["reselectPoints"] && c["reselectPoints"].as<bool>();
        const BootstrapF2 b = bootstrapF2(ref, test, cmp, o);
        const double tol = c["tolerance"].as<double>();
        EXPECT_NEAR(b.f2, c["f2"].as<double>(), c["f2Tolerance"].as<double>());
        if (c["mean"]) {
            EXPECT_NEAR(b.mean, c["mean"].as<double>(), c["meanTolerance"].as<double>());
        }
        EXPECT_NEAR(b.percentileLower, c["percentile"][0].as<double>(), tol);
        EXPECT_NEAR(b.percentileUpper, c["percentile"][1].as<double>(), tol);
        if (c["bca"]) {
            EXPECT_NEAR(b.bcaLower, c["bca"][0].as<double>(), tol);
            EXPECT_NEAR(b.bcaUpper, c["bca"][1].as<double>(), tol);
        }
        std::cout << "  " << c["test"] << ": f2 " << b.f2 << " mean " << b.mean << " percentile " << b.percentileLower
                  << " " << b.percentileUpper << " BCa " << b.bcaLower << " " << b.bcaUpper << '\n';
    }
}

// The same seed gives the same samples bit for bit; another seed does not.
TEST(Bootstrap, ReproducibleFromSeed) {
    const Profile ref = readProfile(data("shah1998/ref.csv"));
    const Profile test = readProfile(data("shah1998/test1.csv"));
    const Comparison cmp = compare(ref, test, ruleSet("fda"), false);
    BootstrapOptions o;
    o.resamples = 500;
    o.seed = 42;
    const BootstrapF2 a = bootstrapF2(ref, test, cmp, o), b = bootstrapF2(ref, test, cmp, o);
    EXPECT_EQ(a.samples, b.samples);
    EXPECT_EQ(a.bcaLower, b.bcaLower);
    o.seed = 43;
    EXPECT_NE(bootstrapF2(ref, test, cmp, o).samples, a.samples);
}

// Quantiles checked by hand: z_0.95 = 1.6448536269514722; t_0.95(10)^2 = F_0.90(1, 10) = 1.8124611^2.
TEST(Distributions, Quantiles) {
    EXPECT_NEAR(normalQuantile(0.95), 1.6448536269514722, 1e-12);
    EXPECT_NEAR(normalCdf(normalQuantile(0.025)), 0.025, 1e-15);
    EXPECT_NEAR(fQuantile(0.90, 1.0, 10.0), 1.8124611228107341 * 1.8124611228107341, 1e-9);
    EXPECT_NEAR(regularizedBeta(0.3, 2.0, 3.0), 0.3483, 1e-12); // 6x^2 - 8x^3 + 3x^4 at 0.3
}
