#pragma once
// Projected regularisation: the non-equilibrium part is replaced by its projection on the
// second-order Hermite polynomial before relaxation, f_i = f_i^eq + (1 − ω) w_i 9/2 Q_i:Π^neq
// (Latt & Chopard 2006). Ghost modes are removed each step, which keeps it stable as τ → ½
// (DESIGN.md §4: survived τ₀ − ½ = 1e-5 where BGK failed at 2e-3).
#include "lbm/CellUpdate.h"

namespace tabletsim::lbm {

struct Regularized {
    static constexpr const char* name = "regularized";
    static constexpr bool needsStress = true;

    template <class T>
    static inline void collide(Cell<T>& c, T omega, T /*magic*/, const T* F, bool forced) {
        using S = typename Cell<T>::S;
        const T* p = c.pi;
        const T trace = (p[0] + p[1] + p[2]) / S(3);
#pragma GCC unroll 19
        for (int i = 0; i < D3Q19::q; ++i) {
            const S cx = S(D3Q19::cx[i]), cy = S(D3Q19::cy[i]), cz = S(D3Q19::cz[i]);
            // Q_i:Π = c_α c_β Π_αβ − c_s² tr Π
            const T qPi = cx * cx * p[0] + cy * cy * p[1] + cz * cz * p[2] +
                          S(2) * (cx * cy * p[3] + cx * cz * p[4] + cy * cz * p[5]) - trace;
            T post = c.feq[i] + (S(1) - omega) * S(D3Q19::w[i]) * S(4.5) * qPi;
            if (forced) {
                T odd, even;
                c.forceTerms(i, F, odd, even);
                post += (S(1) - S(0.5) * omega) * (odd + even);
            }
            c.f[i] = post;
        }
    }
};

} // namespace tabletsim::lbm
