#include "TestData.h"
#include "analysis/Msd.h"
#include "analysis/Similarity.h"
#include "core/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tabletsim;
using namespace tabletsim::analysis;
using namespace tabletsim::analysis::test;

// data/rules/cases.yaml: each rule of each rule set violated and reported by name.
TEST(Similarity, EveryRuleOfEveryRuleSet) {
    const YAML::Node cases = yamlFile("rules/cases.yaml")["cases"];
    ASSERT_GE(cases.size(), 27u);
    for (const auto& c : cases) {
        const std::string rule = c["rule"].as<std::string>(), status = c["status"].as<std::string>();
        const RuleSet& rules = ruleSet(c["rules"].as<std::string>());
        SCOPED_TRACE(rules.name + " " + rule + " " + c["test"].as<std::string>());
        const Profile ref = readProfile(data("rules/" + c["reference"].as<std::string>()));
        const Profile test = readProfile(data("rules/" + c["test"].as<std::string>()));
        const bool common = c["commonPoints"] && c["commonPoints"].as<bool>();
        if (status == "refused") {
            EXPECT_THROW(compare(ref, test, rules, common), InputError);
            continue;
        }
        const Comparison cmp = compare(ref, test, rules, common);
        if (status == "none") {
            EXPECT_TRUE(cmp.f2Valid());
            EXPECT_NEAR(cmp.f2, c["f2"].as<double>(), 5e-5);
        } else {
            bool found = false;
            for (const auto& f : cmp.findings)
                if (f.rule == rule) {
                    found = true;
                    EXPECT_EQ(f.violation, status == "violated") << f.message;
                }
            EXPECT_TRUE(found) << "rule not reported";
            if (status == "violated") {
                EXPECT_FALSE(cmp.f2Valid());
            }
            if (rule == "rapidDissolution") {
                EXPECT_TRUE(cmp.similar());
            }
        }
        if (c["timesUsed"]) {
            EXPECT_EQ(cmp.time_min, c["timesUsed"].as<std::vector<double>>());
        }
    }
}

// data/shah1998/expected.yaml: published f2 of Shah et al. 1998's five test batches.
TEST(Similarity, PublishedF2OfShah1998) {
    const YAML::Node e = yamlFile("shah1998/expected.yaml")["f2"];
    const Profile ref = readProfile(data("shah1998/ref.csv"));
    for (const auto& c : e) {
        SCOPED_TRACE(c["test"].as<std::string>());
        const Comparison cmp = compare(ref, readProfile(data("shah1998/" + c["test"].as<std::string>())),
                                       ruleSet(c["rules"].as<std::string>()), false);
        EXPECT_NEAR(cmp.f2, c["f2"].as<double>(), 0.005); // published to 2 decimals
    }
}

// Unknown rule sets list the valid ones.
TEST(Similarity, UnknownRuleSet) {
    try {
        ruleSet("ich");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("fda, ema, who"), std::string::npos);
    }
}

// MSD: identical profiles are at distance 0; the bound is the distance plus sqrt(F/K) (Tsong 1996).
TEST(Msd, DistanceAndRegion) {
    const Profile ref = readProfile(data("shah1998/ref.csv"));
    const Profile test = readProfile(data("shah1998/test4.csv"));
    const Comparison same = compare(ref, ref, ruleSet("fda"), false);
    const MsdResult zero = msd(ref, ref, same);
    EXPECT_NEAR(zero.distance, 0.0, 1e-12);
    const Comparison c = compare(ref, test, ruleSet("fda"), false);
    const MsdResult m = msd(ref, test, c);
    EXPECT_GT(m.distance, 0.0);
    EXPECT_NEAR(m.upperBound, m.distance + std::sqrt(m.fCritical / m.k), 1e-12);
    // K for 12 + 12 units and 4 points: 12*12/24 * (24-4-1)/(22*4).
    EXPECT_NEAR(m.k, 6.0 * 19.0 / 88.0, 1e-12);
    // Batch 4 is 20 points low at 30 min: far outside a 10 % limit.
    EXPECT_FALSE(m.similar());
}
