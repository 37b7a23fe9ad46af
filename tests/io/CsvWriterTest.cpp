#include "io/CsvWriter.h"

#include "TestSupport.h"

#include <fstream>

using namespace tabletsim::io;
namespace test = tabletsim::test;
using test::expectErrorContaining;
using test::readFile;

TEST(CsvWriter, HeaderAndRowsAreOnDiskAfterEachRow) {
    test::TempDir dir;
    const auto file = dir / "torque.csv";
    CsvWriter csv(file, {"time [s]", "torque [N m]", "label, quoted \"x\""});
    EXPECT_EQ(readFile(file), "time [s],torque [N m],\"label, quoted \"\"x\"\"\"\n");
    csv.row({0.1, 1.0 / 3.0, -2e-12});
    // Flushed: readable while the writer is still open.
    EXPECT_EQ(readFile(file), "time [s],torque [N m],\"label, quoted \"\"x\"\"\"\n"
                              "0.1,0.3333333333333333,-2e-12\n");
    expectErrorContaining([&] { csv.row({1.0}); }, {"torque.csv", "1 values for 3 columns"});
}

TEST(CsvWriter, ModesForExistingFiles) {
    test::TempDir dir;
    const auto file = dir / "release.csv";
    {
        CsvWriter csv(file, {"time [s]", "released [-]"});
        csv.row({0.0, 0.0});
    }
    expectErrorContaining([&] { CsvWriter(file, {"time [s]", "released [-]"}); }, {"release.csv", "exists"});

    // A killed run's partial last row is cut before the continued run appends.
    std::ofstream(file, std::ios::app) << "1.0,0.0";
    {
        CsvWriter csv(file, {"time [s]", "released [-]"}, CsvWriter::Mode::append);
        csv.row({1.0, 0.25});
    }
    EXPECT_EQ(readFile(file), "time [s],released [-]\n0,0\n1,0.25\n");

    expectErrorContaining(
        [&] {
            CsvWriter(file, {"time [s]", "mass [kg]"}, CsvWriter::Mode::append);
        },
        {"release.csv", "has columns \"time [s],released [-]\""});

    CsvWriter fresh(file, {"time [s]"}, CsvWriter::Mode::overwrite);
    EXPECT_EQ(readFile(file), "time [s]\n");
    CsvWriter created(dir / "new.csv", {"time [s]"}, CsvWriter::Mode::append);
    EXPECT_EQ(readFile(dir / "new.csv"), "time [s]\n");
}
