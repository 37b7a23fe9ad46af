// The collective .pvti writer under real MPI: run directly (1 rank) and by ctest under mpiexec
// with 2 ranks (tests/io/CMakeLists.txt).
#include "io/VtkWriters.h"

#include "MpiEnvironment.h"
#include "TestSupport.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLPImageDataReader.h>

#include <unistd.h>

using namespace tabletsim::io;

namespace {

double solidFraction(int i, int j, int k) {
    return 0.001 * i + 0.01 * j + 0.1 * k;
}

// This rank and the rank count, and one folder for all ranks, named after rank 0's pid (+ salt).
struct Ranks {
    int rank = 0, size = 1, pid = 0;
    explicit Ranks(int salt) {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
        pid = static_cast<int>(::getpid()) + salt;
        MPI_Bcast(&pid, 1, MPI_INT, 0, MPI_COMM_WORLD);
    }
};

} // namespace

TEST(ParallelImageData, EveryRankWritesItsSlabAndRankZeroTheSummary) {
    const Ranks ranks(0);
    const int rank = ranks.rank, size = ranks.size;
    const tabletsim::test::TempDir dir(ranks.pid, rank == 0);
    MPI_Barrier(MPI_COMM_WORLD);

    // Slabs along z, 2 cells per rank.
    const ImageGrid whole{{0.0, 0.0, 0.0}, 1e-3, {3, 2, 2 * size}};
    const CellBox local{{0, 0, 2 * rank}, {3, 2, 2 * rank + 2}};
    std::vector<double> phi;
    for (int k = local.lo[2]; k < local.hi[2]; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i) phi.push_back(solidFraction(i, j, k));
    const std::vector<CellField> fields{{"solidFraction [-]", 1, phi.data()}};
    const auto pvti = dir / "solid.pvti";
    writeImageData(MPI_COMM_WORLD, pvti, whole, local, fields);

    if (rank == 0) {
        vtkNew<vtkXMLPImageDataReader> reader;
        reader->SetFileName(pvti.c_str());
        reader->Update();
        vtkImageData* image = reader->GetOutput();
        EXPECT_EQ(image->GetNumberOfCells(), 3 * 2 * 2 * size);
        vtkDataArray* a = image->GetCellData()->GetArray("solidFraction [-]");
        ASSERT_NE(a, nullptr);
        for (int k = 0; k < 2 * size; ++k)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 3; ++i) EXPECT_EQ(a->GetComponent(i + 3 * (j + 2 * k), 0), solidFraction(i, j, k));
    }

    // A rank with a bad box makes every rank throw, none hangs.
    CellBox bad = local;
    if (rank == size - 1) bad.hi[0] = 99;
    EXPECT_THROW(writeImageData(MPI_COMM_WORLD, dir / "bad.pvti", whole, bad, fields), tabletsim::Error);
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.pvti"));

    MPI_Barrier(MPI_COMM_WORLD); // rank 0 removes the folder once every rank is done with it
}

// Each rank's slab in pieces of one layer, filled one at a time (what spinUpFlow does for large
// slabs): ParaView's reader sees the same whole field, and the pieces are numbered rank by rank.
TEST(ParallelImageData, SlabsInPiecesReadBackAsOneField) {
    const Ranks ranks(1);
    const int rank = ranks.rank, size = ranks.size;
    const tabletsim::test::TempDir dir(ranks.pid, rank == 0);
    MPI_Barrier(MPI_COMM_WORLD);

    const int layers = 3; // per rank
    const ImageGrid whole{{0.0, 0.0, 0.0}, 1e-3, {3, 2, layers * size}};
    std::vector<CellBox> pieces;
    for (int k = 0; k < layers; ++k) pieces.push_back({{0, 0, layers * rank + k}, {3, 2, layers * rank + k + 1}});
    std::vector<double> phi;
    const auto pvti = dir / "solid.pvti";
    writeImageData(MPI_COMM_WORLD, pvti, whole, pieces, [&](std::size_t p) {
        phi.clear();
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i) phi.push_back(solidFraction(i, j, pieces[p].lo[2]));
        return std::vector<CellField>{{"solidFraction [-]", 1, phi.data()}};
    });
    if (rank == 0) {
        EXPECT_TRUE(std::filesystem::exists(pieceFileName(pvti, layers * size - 1)));
        vtkNew<vtkXMLPImageDataReader> reader;
        reader->SetFileName(pvti.c_str());
        reader->Update();
        vtkImageData* image = reader->GetOutput();
        EXPECT_EQ(image->GetNumberOfCells(), 3 * 2 * layers * size);
        vtkDataArray* a = image->GetCellData()->GetArray("solidFraction [-]");
        ASSERT_NE(a, nullptr);
        for (int k = 0; k < layers * size; ++k)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 3; ++i) EXPECT_EQ(a->GetComponent(i + 3 * (j + 2 * k), 0), solidFraction(i, j, k));
    }
    MPI_Barrier(MPI_COMM_WORLD);
}
