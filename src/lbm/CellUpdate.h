#pragma once
// What one cell's collision needs, shared by every operator: moments, the second-order
// equilibrium, the non-equilibrium stress, the Smagorinsky relaxation and the Guo force.
// Populations are stored shifted by their rest weight (f_i − w_i) so that fp32 keeps the
// small deviations that carry the flow (as FluidX3D does); ρ = 1 + Σ f_i.
#include "D3Q19.h"

#include <cmath>

namespace tabletsim::lbm {

// Lattice-unit parameters of the kernel: nothing SI in here.
struct KernelParameters {
    double omega = 1.0;          // 1/τ₀ of the molecular viscosity
    double magic = 3.0 / 16.0;   // TRT Λ
    double smagorinsky = 0.0;    // C_s; 0: no LES
    double force[3] = {0, 0, 0}; // body force density (lattice units)
};

template <class T>
struct Cell {
    using L = D3Q19;
    T f[L::q];    // shifted populations, in; post-collision, out
    T feq[L::q];  // shifted equilibrium at (ρ, u)
    T rho;
    T u[3];
    T pi[6];      // Π^neq: xx, yy, zz, xy, xz, yz

    // Moments with the Guo half-force shift of the velocity (Guo et al. 2002).
    inline void moments(const T* force) {
        T r = 0, jx = 0, jy = 0, jz = 0;
        for (int i = 0; i < L::q; ++i) {
            r += f[i];
            jx += T(L::cx[i]) * f[i];
            jy += T(L::cy[i]) * f[i];
            jz += T(L::cz[i]) * f[i];
        }
        rho = T(1) + r;
        const T inv = T(1) / rho;
        u[0] = (jx + T(0.5) * force[0]) * inv;
        u[1] = (jy + T(0.5) * force[1]) * inv;
        u[2] = (jz + T(0.5) * force[2]) * inv;
    }

    // Shifted second-order equilibrium at (ρ, v): f_i^eq − w_i.
    static inline T equilibrium(int i, T rho, const T* v) {
        const T cu = T(L::cx[i]) * v[0] + T(L::cy[i]) * v[1] + T(L::cz[i]) * v[2];
        const T uu = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        return T(L::w[i]) * ((rho - T(1)) + rho * (T(3) * cu + T(4.5) * cu * cu - T(1.5) * uu));
    }

    inline void equilibria() {
        for (int i = 0; i < L::q; ++i) feq[i] = equilibrium(i, rho, u);
    }

    inline void stress() {
        for (T& p : pi) p = 0;
        for (int i = 0; i < L::q; ++i) {
            const T n = f[i] - feq[i];
            const T cx = T(L::cx[i]), cy = T(L::cy[i]), cz = T(L::cz[i]);
            pi[0] += cx * cx * n;
            pi[1] += cy * cy * n;
            pi[2] += cz * cz * n;
            pi[3] += cx * cy * n;
            pi[4] += cx * cz * n;
            pi[5] += cy * cz * n;
        }
    }

    // Smagorinsky: τ_eff = ½[τ₀ + √(τ₀² + 18√2 C_s² |Π^neq| / ρ)] (Hou et al. 1996).
    inline T smagorinskyOmega(T omega0, T cs) const {
        const T norm = std::sqrt(pi[0] * pi[0] + pi[1] * pi[1] + pi[2] * pi[2] +
                                 T(2) * (pi[3] * pi[3] + pi[4] * pi[4] + pi[5] * pi[5]));
        const T tau0 = T(1) / omega0;
        const T tau = T(0.5) * (tau0 + std::sqrt(tau0 * tau0 + T(18.0 * 1.4142135623730951) * cs * cs * norm / rho));
        return T(1) / tau;
    }

    // Guo forcing term of direction i, split into its parts odd and even in c_i so TRT can
    // relax each with its own rate: S_i = w_i [3 c·F + 9 (c·u)(c·F) − 3 u·F].
    inline void forceTerms(int i, const T* F, T& odd, T& even) const {
        const T cF = T(L::cx[i]) * F[0] + T(L::cy[i]) * F[1] + T(L::cz[i]) * F[2];
        const T cu = T(L::cx[i]) * u[0] + T(L::cy[i]) * u[1] + T(L::cz[i]) * u[2];
        const T uF = u[0] * F[0] + u[1] * F[1] + u[2] * F[2];
        odd = T(L::w[i]) * T(3) * cF;
        even = T(L::w[i]) * (T(9) * cu * cF - T(3) * uF);
    }
};

} // namespace tabletsim::lbm
