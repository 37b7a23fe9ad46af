#include "RotatingPaddle.h"

#include "core/Error.h"
#include "lbm/StreamCollide.h"

#include <algorithm>
#include <cmath>

namespace tabletsim::flow {

namespace {

// Box sum of w consecutive values along one axis of a 3-D array: out[i] = Σ in[i-w/2 .. i+w/2).
// Output nodes sit on the corners between input cells, hence n + 1 of them.
std::vector<float> boxSum(const std::vector<float>& in, std::array<int, 3> n, int axis, int w,
                          std::array<int, 3>& out) {
    out = n;
    out[axis] = n[axis] + 1;
    const std::size_t count = std::size_t(out[0]) * std::size_t(out[1]) * std::size_t(out[2]);
    std::vector<float> r(count, 0.0f);
    const int half = w / 2;
    for (int k = 0; k < out[2]; ++k)
        for (int j = 0; j < out[1]; ++j)
            for (int i = 0; i < out[0]; ++i) {
                const int at[3] = {i, j, k};
                double sum = 0;
                for (int d = -half; d < half; ++d) {
                    int src[3] = {i, j, k};
                    src[axis] = at[axis] + d;
                    if (src[axis] < 0 || src[axis] >= n[axis]) continue;
                    sum += in[std::size_t(src[0]) + std::size_t(n[0]) * (src[1] + std::size_t(n[1]) * src[2])];
                }
                r[std::size_t(i) + std::size_t(out[0]) * (j + std::size_t(out[1]) * k)] = float(sum / w);
            }
    return r;
}

// Along one axis: v[i] stays 1 only where v is 1 over [i − w, i + w] (outside the array: 0).
void erode(std::vector<char>& v, std::array<int, 3> n, int axis, int w) {
    const std::size_t stride = axis == 0 ? 1 : (axis == 1 ? std::size_t(n[0]) : std::size_t(n[0]) * n[1]);
    const int len = n[axis];
    std::vector<int> run(std::size_t(len) + 1);
    for (std::size_t start = 0; start < v.size(); ++start) {
        // Lines along `axis` start where that coordinate is 0.
        if ((start / stride) % std::size_t(len) != 0) continue;
        run[0] = 0; // run[i]: ones among the line's first i values
        for (int i = 0; i < len; ++i) run[std::size_t(i) + 1] = run[std::size_t(i)] + v[start + std::size_t(i) * stride];
        for (int i = 0; i < len; ++i) {
            const int lo = i - w, hi = i + w + 1;
            v[start + std::size_t(i) * stride] = lo >= 0 && hi <= len && run[std::size_t(hi)] - run[std::size_t(lo)] == hi - lo;
        }
    }
}

} // namespace

RotatingPaddle::RotatingPaddle(const TriangleMesh& paddle, const UspDimensions& dims, const LatticeBox& box)
    : box_(box) {
    const double dx = box.dx;
    const double reach = 0.5 * dims.topChord + dx;
    const double zLow = dims.bladeClearance - dx, zHigh = dims.bladeClearance + dims.bladeHeight + dx;
    // The annulus in cells of the box (clipped to it: a rank may hold part or none of it).
    const auto cellOf = [&](double v, int a) {
        return std::clamp(int(std::floor((v - box.origin[a]) / dx)), 0, box.n[a]);
    };
    annulusLo_ = {cellOf(-reach, 0), cellOf(-reach, 1), cellOf(zLow, 2)};
    annulusHi_ = {std::min(cellOf(reach, 0) + 1, box.n[0]), std::min(cellOf(reach, 1) + 1, box.n[1]),
                  std::min(cellOf(zHigh, 2) + 1, box.n[2])};
    std::vector<char> inAnnulus(box.cells(), 0);
    for (int z = annulusLo_[2]; z < annulusHi_[2]; ++z)
        for (int y = annulusLo_[1]; y < annulusHi_[1]; ++y) {
            const double cy = box.origin[1] + (y + 0.5) * dx;
            AnnulusRow row{annulus_.size(), 0, 0, float(cy), float(box.origin[2] + (z + 0.5) * dx),
                           z == 0 || z == box.n[2] - 1};
            for (int x = annulusLo_[0]; x < annulusHi_[0]; ++x) {
                const double cx = box.origin[0] + (x + 0.5) * dx;
                if (std::hypot(cx, cy) > reach + 0.5 * dx) continue;
                if (row.count == 0) row.x0 = x;
                ++row.count; // a disc meets a row in one run of cells
                annulus_.push_back(box.index(x, y, z));
                inAnnulus[annulus_.back()] = 1;
            }
            if (row.count > 0) rows_.push_back(row);
        }
    candidates_.resize(rows_.size());
    // The annulus's neighbours outside it (periodic as the kernel's box).
    std::vector<char> rim(box.cells(), 0);
    for (const std::size_t c : annulus_) {
        const int x = int(c % std::size_t(box.n[0])), y = int((c / std::size_t(box.n[0])) % std::size_t(box.n[1]));
        const int z = int(c / (std::size_t(box.n[0]) * std::size_t(box.n[1])));
        for (int i = 1; i < lbm::D3Q19::q; ++i) {
            const auto wrap = [&](int v, int a) { return v < 0 ? v + box.n[a] : (v >= box.n[a] ? v - box.n[a] : v); };
            rim[box.index(wrap(x + lbm::D3Q19::cx[i], 0), wrap(y + lbm::D3Q19::cy[i], 1),
                          wrap(z + lbm::D3Q19::cz[i], 2))] = 1;
        }
    }
    for (std::size_t c = 0; c < rim.size(); ++c)
        if (rim[c] && !inAnnulus[c]) rim_.push_back(c);
    // The shaft (and whatever of the paddle lies outside the annulus) once, at angle 0, up to the
    // liquid surface. Above it the shaft would turn inside the resting solid that closes the
    // lattice, which no liquid touches (the free-slip pass replaces all that comes down): its
    // exchange with that solid was 12.6 % of the torque at 2 mm (docs/validation.md).
    shaft_ = insideFraction(paddle, box);
    const double surface = fillHeight(dims);
    const std::size_t layer = std::size_t(box.n[0]) * std::size_t(box.n[1]);
    for (std::size_t c = 0; c < shaft_.size(); ++c) {
        if (inAnnulus[c] || box.origin[2] + (double(c / layer) + 0.5) * dx > surface) shaft_[c] = 0.0f;
        if (shaft_[c] > 0.0f) shaftCells_.push_back(c);
    }

    // The blade table: fine cells of h = dx/4 over the paddle's frame box of the annulus, then a
    // box filter of one lattice cell (4 fine cells per axis) gives the cube fraction at nodes.
    const int refine = 4;
    h_ = dx / refine;
    inverseH_ = 1.0 / h_;
    const double halfWidth = std::max(0.5 * dims.bladeThickness, 0.5 * dims.shaftDiameter) + 1.5 * dx;
    LatticeBox fine;
    fine.dx = h_;
    fine.origin = {-reach - dx, -halfWidth, zLow - dx};
    fine.n = {int(std::ceil(2 * (reach + dx) / h_)), int(std::ceil(2 * halfWidth / h_)),
              int(std::ceil((zHigh - zLow + 2 * dx) / h_))};
    const std::vector<float> f = insideFraction(paddle, fine, 2);
    std::array<int, 3> n1, n2, n3;
    const auto sx = boxSum(f, fine.n, 0, refine, n1);
    const auto sy = boxSum(sx, n1, 1, refine, n2);
    table_ = boxSum(sy, n2, 2, refine, n3);
    tableNodes_ = n3;
    // Deep nodes: wholly covered (ε = 1 exactly) over a window holding every node that the
    // trilinear lookups of a cell centred in the node's fine cell and of its 18 neighbours use.
    // In the paddle's frame a neighbour lies up to √2 dx away in the horizontal plane and dx
    // vertically; the lookups need [i − 6, i + 7] and [i − 4, i + 5] nodes, the windows take
    // ±8 and ±6 (a node of slack each way).
    const int horizontal = int(std::ceil(std::sqrt(2.0) * refine)) + 2, vertical = refine + 2;
    std::vector<char> ones(table_.size());
    for (std::size_t k = 0; k < table_.size(); ++k) ones[k] = table_[k] == 1.0f;
    for (int a = 0; a < 3; ++a) erode(ones, tableNodes_, a, a == 2 ? vertical : horizontal);
    deep_.assign(ones.begin(), ones.end());
    tableOrigin_ = fine.origin; // node (i, j, k) at origin + (i, j, k) h: the fine cells' corners
    stripWidth_ = (tableNodes_[1] - 1) * h_;   // the table's extent across the blade
}

std::array<double, 3> RotatingPaddle::frame(double x, double y, double z, double c, double s) {
    return {c * x + s * y, -s * x + c * y, z}; // turned back by the angle
}

float RotatingPaddle::blade(const std::array<double, 3>& p) const {
    int i[3];
    double t[3];
    // Across the blade (y) first: most of the annulus lies outside its thin strip.
    for (const int a : {1, 0, 2}) {
        const double u = (p[a] - tableOrigin_[a]) * inverseH_;
        i[a] = int(std::floor(u));
        if (i[a] < 0 || i[a] + 1 >= tableNodes_[a]) return 0.0f;
        t[a] = u - i[a];
    }
    const auto at = [&](int a, int b, int d) {
        return double(table_[std::size_t(i[0] + a) +
                             std::size_t(tableNodes_[0]) * (std::size_t(i[1] + b) + std::size_t(tableNodes_[1]) * (i[2] + d))]);
    };
    double v = 0;
    for (int d = 0; d < 2; ++d)
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a)
                v += (a ? t[0] : 1 - t[0]) * (b ? t[1] : 1 - t[1]) * (d ? t[2] : 1 - t[2]) * at(a, b, d);
    // The filtered table reaches 1 only in float rounding; snap so a wholly covered cell counts as interior.
    return v > 1.0 - 1e-6 ? 1.0f : float(v);
}

std::array<int, 2> RotatingPaddle::stripOf(const AnnulusRow& row, double c, double s) const {
    // Across the blade in its frame, a = −s x + c y − o (o: the table's edge), is linear along the
    // row; the strip is 0 ≤ a ≤ w. A cell of margin either side for rounding: the cell's own
    // test in place() decides.
    const double across = c * row.y - tableOrigin_[1];
    if (std::abs(s) < 1e-12) // along the row: the whole row or none (a cell's width of margin)
        return across >= -box_.dx && across <= stripWidth_ + box_.dx ? std::array<int, 2>{0, row.count}
                                                                     : std::array<int, 2>{0, 0};
    double xa = across / s, xb = (across - stripWidth_) / s; // the strip's edges as x (SI)
    if (xa > xb) std::swap(xa, xb);
    // As cells of the row, clamped before the int: at small s the edges lie far outside.
    const auto cellOf = [&](double x) {
        return std::clamp((x - box_.origin[0]) / box_.dx - 0.5 - row.x0, -2.0, double(row.count) + 2.0);
    };
    const int begin = std::max(0, int(std::floor(cellOf(xa))) - 1);
    const int end = std::min(row.count, int(std::ceil(cellOf(xb))) + 2);
    return {begin, std::max(begin, end)};
}

bool RotatingPaddle::deepAt(const std::array<double, 3>& p) const {
    std::size_t node = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
        const int i = int(std::floor((p[a] - tableOrigin_[a]) * inverseH_));
        if (i < 0 || i >= tableNodes_[a]) return false;
        node += std::size_t(i) * stride;
        stride *= std::size_t(tableNodes_[a]);
    }
    return deep_[node];
}

void RotatingPaddle::place(double angle, std::vector<float>& fraction, std::vector<std::uint8_t>& flags) {
    const bool first = !placed_;
    if (first) {
        if (fraction.size() != box_.cells()) throw Error("RotatingPaddle: the solid fraction is not of its box");
        // What later steps need of the static solid: its share in the annulus (the shaft adds
        // nothing there), and the shaft's cells; then the shaft's field goes before more is allocated.
        annulusWall_.resize(annulus_.size());
        for (std::size_t k = 0; k < annulus_.size(); ++k) annulusWall_[k] = fraction[annulus_[k]];
        for (const std::size_t c : shaftCells_) fraction[c] = std::min(1.0f, fraction[c] + shaft_[c]);
        shaft_ = {};
        flags.assign(fraction.size(), 0);
        for (const std::size_t c : shaftCells_) flags[c] |= lbm::solidTurning;
        // A cell's interior bit changes only if its ε or a neighbour's does: the blade's cells of
        // this step and the last, and static solid beside them (the shaft above and below).
        for (const std::size_t c : rim_)
            if (fraction[c] >= 1.0f) staticSolid_.push_back(c);
        for (std::size_t k = 0; k < annulus_.size(); ++k)
            if (annulusWall_[k] > 0.0f) staticSolid_.push_back(annulus_[k]);
        rim_ = {};
        covered_.assign(annulus_.size(), 0);
        changed_.assign(annulus_.size(), 0);
    }
    const double c = std::cos(angle), s = std::sin(angle);
    // Only cells the blade covers now or did last step are written: per row, the strip across
    // the blade at this angle and the last (whatever the blade covered lay in the last one);
    // outside it the annulus keeps its static ε. Each cell's strip test rejects the rest cheaply.
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        const AnnulusRow& row = rows_[r];
        std::array<int, 2> range = stripOf(row, c, s);
        if (!first) {
            const auto last = stripOf(row, lastCos_, lastSin_);
            if (last[1] > last[0])
                range = range[1] > range[0] ? std::array<int, 2>{std::min(range[0], last[0]), std::max(range[1], last[1])}
                                            : last;
        }
        candidates_[r] = range;
        for (int i = range[0]; i < range[1]; ++i) {
            const std::size_t k = row.first + std::size_t(i);
            const float px = float(box_.origin[0] + (row.x0 + i + 0.5) * box_.dx);
            const std::array<double, 3> p = frame(px, row.y, row.z, c, s);
            const double across = p[1] - tableOrigin_[1];
            if (!covered_[k] && (across < 0 || across > stripWidth_)) {
                changed_[k] = 0;
                continue;
            }
            // Deep in the blade now and last step: ε = 1, turning, interior, all as they are
            // (most of the blade's cells at fine resolution).
            const bool deep = !row.face && deepAt(p);
            if (deep && covered_[k] == 2) {
                changed_[k] = 0;
                continue;
            }
            const float e = blade(p);
            const bool now = e > 0.0f;
            changed_[k] = now || covered_[k];
            if (changed_[k]) {
                const std::size_t cell = annulus_[k];
                fraction[cell] = std::min(1.0f, annulusWall_[k] + e);
                flags[cell] = std::uint8_t(now ? flags[cell] | lbm::solidTurning : flags[cell] & ~lbm::solidTurning);
            }
            covered_[k] = char(now ? (deep ? 2 : 1) : 0);
        }
    }
    cells_.assign(shaftCells_.begin(), shaftCells_.end()); // (capacity kept: no allocation)
    remark_ = staticSolid_;
    for (std::size_t r = 0; r < rows_.size(); ++r)
        for (int i = candidates_[r][0]; i < candidates_[r][1]; ++i) {
            const std::size_t k = rows_[r].first + std::size_t(i);
            if (covered_[k]) cells_.push_back(annulus_[k]);
            if (changed_[k] && annulusWall_[k] == 0.0f) remark_.push_back(annulus_[k]); // else in staticSolid_
        }
    if (first)
        lbm::markSolidInterior(fraction, box_.n, flags, {0, 0, 0}, box_.n);
    else
        lbm::markSolidInterior(fraction, box_.n, flags, remark_);
    lastCos_ = c;
    lastSin_ = s;
    placed_ = true;
}

} // namespace tabletsim::flow
