#pragma once
// The paddle as a rotating PSM solid (DESIGN.md §4): solid fraction ε of the cells it covers in
// one rank's box and their turning flag (the kernel gives them u_s = ω × r), recomputed each
// step only where turning changes them.
//
// The shaft is a cylinder on the axis: turning does not change its ε, so it is voxelised
// once, up to the liquid surface (above it no liquid touches it). The blade's ε is recomputed each step in its swept annulus (a cylinder of the blade's
// reach over its height, plus a cell): each cell's ε is the solid fraction of a cell-sized cube
// at the cell centre turned back into the paddle's frame, looked up by trilinear interpolation
// in a table made once from the STL on a grid four times finer than the lattice. (The cube
// turns with the paddle; the lattice cell does not. The difference is in the cube's corners,
// and the blade volume Σε dx³ stays within tests/flow's bound at every angle.)
#include "geometry/Stl.h"
#include "geometry/UspGeometry.h"
#include "geometry/Voxelise.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace tabletsim::flow {

class RotatingPaddle {
public:
    // `paddle`: the closed blade and shaft shells at angle 0 (SI, axis x = y = 0); `box` the
    // rank's cells, ghost layers included.
    RotatingPaddle(const TriangleMesh& paddle, const UspDimensions& dims, const LatticeBox& box);

    // Places the paddle at `angle` (rad): sets ε = min(1, static solid + paddle), flags the cells
    // it covers lbm::solidTurning (the kernel's spin gives them ω × r) and sets the
    // solidInterior bit in its annulus. On the first call `fraction` holds the static solid (the
    // vessel's walls) of the box; the paddle adds itself in place.
    void place(double angle, std::vector<float>& fraction, std::vector<std::uint8_t>& flags);

    // The cells the paddle covers now (ε_paddle > 0), x fastest index of the box.
    const std::vector<std::size_t>& cells() const { return cells_; }
    // Cells of the annulus (swept by the blade): what place() recomputes each step.
    std::size_t annulusCells() const { return annulus_.size(); }
    // Of the cells covered, those deep in the paddle at this angle (and at the last).
    std::size_t deepCells() const { return std::size_t(std::count(covered_.begin(), covered_.end(), char(2))); }

private:
    // A cell centre (SI) in the paddle's frame at the angle of cosine c, sine s.
    static std::array<double, 3> frame(double x, double y, double z, double c, double s);
    // ε of the blade table and whether deep (deep_), at a point of the paddle's frame.
    float blade(const std::array<double, 3>& p) const;

    // The annulus cells of one x row of the box: annulus_[first …] at x = x0 …, centre y and z (SI);
    // face: the row lies in the box's first or last layer, where markSolidInterior's neighbours
    // wrap around to the other face (so its cells are never skipped as deep).
    struct AnnulusRow {
        std::size_t first;
        int count, x0;
        float y, z;
        bool face;
    };
    // Of a row, the annulus cells [begin, end) (offsets from its first) that the strip across the
    // blade covers at an angle with cosine c and sine s.
    std::array<int, 2> stripOf(const AnnulusRow& row, double c, double s) const;

    LatticeBox box_;
    std::vector<float> shaft_;         // static ε of the paddle outside the annulus (until placed)
    std::vector<std::size_t> shaftCells_;
    std::vector<std::size_t> annulus_; // box cells whose ε changes as the blade turns
    std::vector<AnnulusRow> rows_;     // annulus_ by x row
    std::vector<std::array<int, 2>> candidates_; // per row, the cells looked at this step
    std::vector<float> annulusWall_;   // the static ε there
    // Cells next to the annulus (until placed), then those of them and of the annulus that hold a
    // static solid: with the cells the blade covers now or did, where an interior can change.
    std::vector<std::size_t> rim_, staticSolid_;
    std::array<int, 3> annulusLo_{}, annulusHi_{};
    // The blade table: ε of a lattice-cell cube centred at each node, paddle frame.
    Vec3 tableOrigin_;
    double h_ = 0, inverseH_ = 0, stripWidth_ = 0;
    std::array<int, 3> tableNodes_{};
    std::vector<float> table_;
    // Per table node: whether a cell whose centre lies in the node's fine cell is deep in the
    // paddle — it and its 18 neighbours have ε = 1 by the table, so its interior bit is set.
    std::vector<bool> deep_;
    bool deepAt(const std::array<double, 3>& p) const;
    std::vector<std::size_t> cells_;
    // Per annulus cell, this step: covered_ (1; 2: and deep), changed_; and the cells whose
    // interior to re-mark (kept: no allocation per step).
    std::vector<char> covered_, changed_;
    std::vector<std::size_t> remark_;
    double lastCos_ = 1, lastSin_ = 0; // the angle of the last call
    bool placed_ = false;
};

} // namespace tabletsim::flow
