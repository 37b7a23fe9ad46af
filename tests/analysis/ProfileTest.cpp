#include "TestData.h"
#include "analysis/Profile.h"
#include "core/Error.h"

#include <gtest/gtest.h>

using namespace tabletsim;
using namespace tabletsim::analysis;
using namespace tabletsim::analysis::test;

// data/bad/expected.yaml: every bad file refused with its line and reason.
TEST(Profile, BadFilesAreRefusedWithTheLine) {
    const YAML::Node cases = yamlFile("bad/expected.yaml");
    ASSERT_GT(cases.size(), 10u);
    for (const auto& c : cases) {
        const std::string file = c["file"].as<std::string>();
        SCOPED_TRACE(file);
        try {
            readProfile(data("bad/" + file));
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(file + ":" + std::to_string(c["line"].as<int>()) + ": error: "), std::string::npos) << msg;
            EXPECT_NE(msg.find(c["message"].as<std::string>()), std::string::npos) << msg;
        }
    }
}

// The 12-tablet laboratory file of tutorials/profiles: metadata, seconds header, units.
TEST(Profile, ReadsTheLaboratoryTutorialFile) {
    const Profile p = readProfile(std::filesystem::path(TABLETSIM_SOURCE_DIR) / "tutorials/profiles/reference.csv");
    EXPECT_EQ(p.units(), 12u);
    EXPECT_TRUE(p.replicates);
    EXPECT_EQ(p.metadata.at("rpm"), "50");
    EXPECT_GE(p.times(), 6u);
}

// A simulated profile: one column chosen, no replicate units; times in seconds become minutes.
TEST(Profile, SimulatedProfileInSeconds) {
    ReadOptions vessel;
    vessel.column = "vesselMean";
    const Profile p = readProfile(data("simulated.csv"), vessel);
    EXPECT_FALSE(p.replicates);
    ASSERT_EQ(p.units(), 1u);
    EXPECT_EQ(p.columns[0], "vesselMean");
    EXPECT_DOUBLE_EQ(p.time_min[1], 5.0); // 300 s
    EXPECT_DOUBLE_EQ(p.mean(1), 31.0);
    ReadOptions nozzle;
    nozzle.column = "nozzle";
    EXPECT_THROW(readProfile(data("simulated.csv"), nozzle), InputError);
}

// Withdrawal correction against the mass balance done by hand in data/withdrawal.csv.
TEST(Profile, WithdrawalCorrection) {
    const Profile p = readProfile(data("withdrawal.csv"));
    // 10 mL samples from 900 mL, not replaced: P2' = 40 (890/900) + 20 (10/900); P3' = 60 (880/900) + 60 (10/900).
    EXPECT_NEAR(p.mean(1), 20.0, 1e-12);
    EXPECT_NEAR(p.mean(2), 40.0 * 890.0 / 900.0 + 20.0 * 10.0 / 900.0, 1e-12);
    EXPECT_NEAR(p.mean(3), 60.0 * 880.0 / 900.0 + 60.0 * 10.0 / 900.0, 1e-12);
    ReadOptions replaced;
    replaced.mediumReplaced = true;
    const Profile r = readProfile(data("withdrawal.csv"), replaced);
    EXPECT_NEAR(r.mean(3), 60.0 + 60.0 * 10.0 / 900.0, 1e-12);
}
