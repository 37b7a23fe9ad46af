#include "io/VtkWriters.h"

#include "TestSupport.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

using namespace tabletsim::io;
namespace test = tabletsim::test;
using test::expectErrorContaining;

namespace {

constexpr ImageGrid grid{{-0.01, 0.02, 0.5}, 0.25e-3, {6, 4, 3}};

std::size_t cellIndex(const std::array<int, 3>& n, int i, int j, int k) {
    return static_cast<std::size_t>(i + n[0] * (j + n[1] * k));
}

// Analytic fields, so any piece can be filled from global indices and checked against them.
double pressure(int i, int j, int k) {
    return 100.0 * i + 10.0 * j + k + 0.125;
}
float velocity(int i, int j, int k, int c) {
    return static_cast<float>(i - 2 * j + 3 * k) + 0.5f * c;
}

struct Fields {
    std::vector<double> p;
    std::vector<float> u;
    std::vector<CellField> list() const { return {{"p [Pa]", 1, p.data()}, {"U [m/s]", 3, u.data()}}; }
};

Fields fill(const CellBox& box) {
    Fields f;
    for (int k = box.lo[2]; k < box.hi[2]; ++k)
        for (int j = box.lo[1]; j < box.hi[1]; ++j)
            for (int i = box.lo[0]; i < box.hi[0]; ++i) {
                f.p.push_back(pressure(i, j, k));
                for (int c = 0; c < 3; ++c) f.u.push_back(velocity(i, j, k, c));
            }
    return f;
}

void expectWholeField(vtkImageData* image) {
    int extent[6];
    image->GetExtent(extent);
    EXPECT_EQ(extent[0], 0);
    EXPECT_EQ(extent[1], grid.cells[0]); // n cells, n+1 points
    EXPECT_EQ(extent[3], grid.cells[1]);
    EXPECT_EQ(extent[5], grid.cells[2]);
    double origin[3];
    double spacing[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    for (int a = 0; a < 3; ++a) {
        EXPECT_DOUBLE_EQ(origin[a], grid.origin[static_cast<std::size_t>(a)]);
        EXPECT_DOUBLE_EQ(spacing[a], grid.spacing);
    }
    vtkDataArray* p = image->GetCellData()->GetArray("p [Pa]");
    vtkDataArray* u = image->GetCellData()->GetArray("U [m/s]");
    ASSERT_NE(p, nullptr);
    ASSERT_NE(u, nullptr);
    EXPECT_EQ(p->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(u->GetDataType(), VTK_FLOAT);
    EXPECT_EQ(u->GetNumberOfComponents(), 3);
    ASSERT_EQ(p->GetNumberOfTuples(), 6 * 4 * 3);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 6; ++i) {
                const auto id = static_cast<vtkIdType>(cellIndex(grid.cells, i, j, k));
                EXPECT_EQ(p->GetComponent(id, 0), pressure(i, j, k));
                for (int c = 0; c < 3; ++c) EXPECT_EQ(u->GetComponent(id, c), velocity(i, j, k, c));
            }
}

} // namespace

TEST(ImageData, SerialRoundTrip) {
    test::TempDir dir;
    const Fields f = fill({{0, 0, 0}, grid.cells});
    const auto fields = f.list();
    writeImageData(dir / "fields.vti", grid, fields);
    EXPECT_FALSE(std::filesystem::exists(dir / "fields.vti.tmp"));

    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName((dir / "fields.vti").c_str());
    reader->Update();
    expectWholeField(reader->GetOutput());
}

TEST(ImageData, TwoPiecesReadBackAsWholeField) {
    test::TempDir dir;
    // Split along y and z unevenly, as a 2-rank decomposition would.
    const std::vector<CellBox> pieces{{{0, 0, 0}, {6, 1, 3}}, {{0, 1, 0}, {6, 4, 3}}};
    const auto pvti = dir / "fields.pvti";
    for (int r = 0; r < 2; ++r) {
        const Fields f = fill(pieces[static_cast<std::size_t>(r)]);
        writeImageDataPiece(pieceFileName(pvti, r), grid, pieces[static_cast<std::size_t>(r)], f.list());
    }
    writeImageDataSummary(pvti, grid, pieces, fill(pieces[0]).list());
    EXPECT_TRUE(std::filesystem::exists(dir / "fields_0.vti"));
    EXPECT_TRUE(std::filesystem::exists(dir / "fields_1.vti"));

    vtkNew<vtkXMLPImageDataReader> reader;
    reader->SetFileName(pvti.c_str());
    reader->Update();
    expectWholeField(reader->GetOutput());
}

TEST(ImageData, RefusesBadInput) {
    test::TempDir dir;
    const Fields f = fill({{0, 0, 0}, grid.cells});
    std::vector<CellField> twice{{"p [Pa]", 1, f.p.data()}, {"p [Pa]", 1, f.p.data()}};
    expectErrorContaining([&] { writeImageData(dir / "a.vti", grid, twice); }, {"a.vti", "used twice"});
    std::vector<CellField> tensor{{"tau [Pa]", 9, f.p.data()}};
    expectErrorContaining([&] { writeImageData(dir / "b.vti", grid, tensor); }, {"b.vti", "9 components"});
    expectErrorContaining(
        [&] {
            writeImageDataPiece(dir / "c.vti", grid, {{0, 0, 0}, {7, 4, 3}}, f.list());
        },
        {"c.vti", "axis 0"});
    expectErrorContaining([&] { writeImageData(dir / "missing" / "d.vti", grid, f.list()); },
                          {"d.vti", "does not exist"});
}

TEST(Particles, RoundTrip) {
    test::TempDir dir;
    const std::vector<double> xyz{0.0, 0.1, 0.2, 1.0, 1.1, 1.2, 2.0, 2.1, 2.2, -3.0, 3.1, 3.2};
    const std::vector<double> radius{1e-4, 2e-4, 3e-4, 4e-4};
    const std::vector<std::int32_t> type{0, 1, 1, 2};
    std::vector<double> velocity(12);
    for (std::size_t i = 0; i < velocity.size(); ++i) velocity[i] = 0.01 * static_cast<double>(i);
    const std::vector<PointArray> arrays{{"radius [m]", 1, std::span<const double>(radius)},
                                         {"type [-]", 1, std::span<const std::int32_t>(type)},
                                         {"velocity [m/s]", 3, std::span<const double>(velocity)}};
    writeParticles(dir / "particles.vtp", xyz, arrays);

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "particles.vtp").c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), 4);
    EXPECT_EQ(poly->GetNumberOfVerts(), 4);
    EXPECT_EQ(poly->GetNumberOfPolys(), 0);
    for (vtkIdType i = 0; i < 4; ++i) {
        double p[3];
        poly->GetPoint(i, p);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], xyz[static_cast<std::size_t>(3 * i + c)]);
        EXPECT_EQ(poly->GetPointData()->GetArray("radius [m]")->GetComponent(i, 0),
                  radius[static_cast<std::size_t>(i)]);
        EXPECT_EQ(poly->GetPointData()->GetArray("type [-]")->GetComponent(i, 0), type[static_cast<std::size_t>(i)]);
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(poly->GetPointData()->GetArray("velocity [m/s]")->GetComponent(i, c),
                      velocity[static_cast<std::size_t>(3 * i + c)]);
    }
    EXPECT_EQ(poly->GetPointData()->GetArray("velocity [m/s]")->GetNumberOfComponents(), 3);

    const std::vector<double> shortRadius{1e-4};
    const std::vector<PointArray> bad{{"radius [m]", 1, std::span<const double>(shortRadius)}};
    expectErrorContaining([&] { writeParticles(dir / "bad.vtp", xyz, bad); },
                          {"bad.vtp", "radius [m]", "has 1 values, expected 4"});
}

TEST(Particles, NoParticles) {
    test::TempDir dir;
    writeParticles(dir / "none.vtp", {});
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "none.vtp").c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(Surface, IndexedAndSoup) {
    test::TempDir dir;
    // A unit square in z=0 as two triangles sharing an edge.
    const TriangleSurface square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
    writeSurface(dir / "paddle.vtp", square);
    const std::vector<std::array<double, 9>> soup{
        {0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 0, 1, 1, 0, 1, 1, 1, 1}};
    writeSurface(dir / "soup.vtp", soup);

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "paddle.vtp").c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    EXPECT_EQ(poly->GetNumberOfPoints(), 4);
    ASSERT_EQ(poly->GetNumberOfPolys(), 2);
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    poly->GetPolys()->InitTraversal();
    ASSERT_TRUE(poly->GetPolys()->GetNextCell(n, ids));
    ASSERT_TRUE(poly->GetPolys()->GetNextCell(n, ids));
    ASSERT_EQ(n, 3);
    EXPECT_EQ(ids[0], 0);
    EXPECT_EQ(ids[1], 2);
    EXPECT_EQ(ids[2], 3);
    double p[3];
    poly->GetPoint(2, p);
    EXPECT_EQ(p[0], 1.0);
    EXPECT_EQ(p[1], 1.0);

    vtkNew<vtkXMLPolyDataReader> soupReader;
    soupReader->SetFileName((dir / "soup.vtp").c_str());
    soupReader->Update();
    EXPECT_EQ(soupReader->GetOutput()->GetNumberOfPoints(), 9);
    EXPECT_EQ(soupReader->GetOutput()->GetNumberOfPolys(), 3);
    soupReader->GetOutput()->GetPoint(8, p);
    EXPECT_EQ(p[2], 1.0);

    const TriangleSurface broken{{{0, 0, 0}}, {{0, 1, 2}}};
    expectErrorContaining([&] { writeSurface(dir / "broken.vtp", broken); }, {"broken.vtp", "point 1 of 1"});
}
