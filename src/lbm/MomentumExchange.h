#pragma once
// Force and torque of the fluid on a PSM solid by momentum exchange (Noble & Torczynski
// 1998; seed eqs. 1.21–1.25): what the solid term of the coming collision takes out of each
// covered cell, Δp = B Σ_i c_i (f_i^solid − f_i), is what the solid receives, with the sign
// reversed. Read from the populations the next collision reads, with the formula the kernel
// uses (StreamCollide.h), so the sum is the exchange that step makes.
#include "StreamCollide.h"

#include <cstddef>
#include <vector>

namespace tabletsim::lbm {

struct SolidLoad {
    double force[3] = {0, 0, 0}; // on the solid, lattice units (mass · cell / step²)
    double torqueZ = 0;          // about the z axis through (axisX, axisY), lattice units
};

// Cells are indices of the field's box; only layers [zFirst, zEnd) count (a slab's own).
// axisX, axisY: the axis in cell coordinates (cell x spans [x, x + 1)).
template <class T>
SolidLoad psmLoad(const FlowField<T>& f, const std::vector<std::size_t>& cells, const SolidField& solid, double omega0,
                  double axisX, double axisY, int zFirst, int zEnd) {
    using L = D3Q19;
    const auto n = f.size();
    const std::size_t nx = std::size_t(n[0]), nxy = nx * std::size_t(n[1]);
    double fx = 0, fy = 0, fz = 0, tz = 0;
#pragma omp parallel for reduction(+ : fx, fy, fz, tz) schedule(static)
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const std::size_t c = cells[k];
        const int x = int(c % nx), y = int((c / nx) % std::size_t(n[1])), z = int(c / nxy);
        if (z < zFirst || z >= zEnd) continue;
        const auto row = f.arrivingRow(y, z);
        double g[L::q], rho, j[3];
        for (int i = 0; i < L::q; ++i) g[i] = double(row(i, x));
        row.moments(x, rho, j);
        const double u[3] = {j[0] / rho, j[1] / rho, j[2] / rho};
        double us[3];
        solid.velocityAt(c, x, y, us);
        const double B = detail::solidWeight(double(solid.fraction[c]), omega0);
        const double keep = 1.0 - solid.relaxationAt(c, x, y);
        double dp[3] = {0, 0, 0};
        for (int i = 0; i < L::q; ++i) {
            const int o = L::opposite(i);
            const double s = keep * (g[o] - Cell<double>::equilibrium(o, rho, u)) +
                             Cell<double>::equilibrium(i, rho, us) - g[i];
            dp[0] += L::cx[i] * s;
            dp[1] += L::cy[i] * s;
            dp[2] += L::cz[i] * s;
        }
        const double Fx = -B * dp[0], Fy = -B * dp[1], Fz = -B * dp[2];
        fx += Fx;
        fy += Fy;
        fz += Fz;
        tz += (x + 0.5 - axisX) * Fy - (y + 0.5 - axisY) * Fx;
    }
    SolidLoad load;
    load.force[0] = fx;
    load.force[1] = fy;
    load.force[2] = fz;
    load.torqueZ = tz;
    return load;
}

} // namespace tabletsim::lbm
