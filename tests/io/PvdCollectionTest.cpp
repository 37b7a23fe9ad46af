#include "io/PvdCollection.h"

#include "TestSupport.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <fstream>

using namespace tabletsim::io;
namespace test = tabletsim::test;
using test::expectErrorContaining;

TEST(PvdCollection, EveryStepStaysLoadable) {
    test::TempDir dir;
    const auto pvd = dir / "dissolveTablet.pvd";
    PvdCollection collection(pvd);
    // Times that do not print exactly in few digits must still round-trip.
    const std::vector<double> times{0.0, 0.1, 1.0 / 3.0, 0.7};
    for (std::size_t s = 0; s < times.size(); ++s) {
        collection.add(times[s], std::filesystem::path(std::to_string(s)) / "fields.pvti", 0);
        collection.add(times[s], dir / std::to_string(s) / "paddle.vtp", 1, "paddle & shaft");
        EXPECT_FALSE(std::filesystem::exists(dir / "dissolveTablet.pvd.tmp"));

        const PvdCollection back = PvdCollection::load(pvd);
        ASSERT_EQ(back.entries().size(), 2 * (s + 1));
        const PvdEntry& last = back.entries().back();
        EXPECT_EQ(last.time, times[s]);
        EXPECT_EQ(last.file, std::to_string(s) + "/paddle.vtp"); // absolute made relative
        EXPECT_EQ(last.part, 1);
        EXPECT_EQ(last.group, "paddle & shaft");
        EXPECT_EQ(back.entries()[2 * s].file, std::to_string(s) + "/fields.pvti");
    }

    // Independently of our loader: VTK's parser sees a Collection of 8 DataSets.
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(pvd.c_str());
    ASSERT_EQ(parser->Parse(), 1);
    vtkXMLDataElement* root = parser->GetRootElement();
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* c = root->FindNestedElementWithName("Collection");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->GetNumberOfNestedElements(), 8);
    EXPECT_STREQ(c->GetNestedElement(7)->GetAttribute("file"), "3/paddle.vtp");
}

TEST(PvdCollection, RestartDropsLaterEntriesAndAppends) {
    test::TempDir dir;
    const auto pvd = dir / "run.pvd";
    PvdCollection first(pvd);
    for (double t : {0.5, 1.0, 1.5, 2.0}) first.add(t, "t/fields.vti");

    PvdCollection restarted = PvdCollection::loadOrCreate(pvd);
    restarted.dropAfter(1.0);
    ASSERT_EQ(PvdCollection::load(pvd).entries().size(), 2u);
    restarted.add(1.25, "1.25/fields.vti");
    const auto entries = PvdCollection::load(pvd).entries();
    ASSERT_EQ(entries.size(), 3u);
    EXPECT_EQ(entries[1].time, 1.0);
    EXPECT_EQ(entries[2].time, 1.25);

    EXPECT_TRUE(PvdCollection::loadOrCreate(dir / "new.pvd").entries().empty());
}

TEST(PvdCollection, RefusesWhatIsNotACollection) {
    test::TempDir dir;
    expectErrorContaining([&] { PvdCollection::load(dir / "absent.pvd"); }, {"absent.pvd", "does not exist"});
    std::ofstream(dir / "broken.pvd") << "<VTKFile type=\"Collection\"><Collection>";
    expectErrorContaining([&] { PvdCollection::load(dir / "broken.pvd"); }, {"broken.pvd", "not valid XML"});
    std::ofstream(dir / "image.pvd") << "<VTKFile type=\"ImageData\"></VTKFile>";
    expectErrorContaining([&] { PvdCollection::load(dir / "image.pvd"); },
                          {"image.pvd", "not a VTKFile of type Collection"});
    std::ofstream(dir / "time.pvd")
        << "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"soon\" file=\"a.vti\"/>"
           "</Collection></VTKFile>";
    expectErrorContaining([&] { PvdCollection::load(dir / "time.pvd"); }, {"time.pvd", "timestep=\"soon\""});
}
