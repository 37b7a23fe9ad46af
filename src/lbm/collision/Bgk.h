#pragma once
// BGK: one relaxation rate for every moment (Bhatnagar, Gross & Krook 1954; Qian et al. 1992).
#include "lbm/CellUpdate.h"

namespace tabletsim::lbm {

struct Bgk {
    static constexpr const char* name = "bgk";
    static constexpr bool needsStress = false;

    template <class T>
    static inline void collide(Cell<T>& c, T omega, T /*magic*/, const T* F, bool forced) {
        using S = typename Cell<T>::S;
#pragma GCC unroll 19
        for (int i = 0; i < D3Q19::q; ++i) {
            T post = c.f[i] - omega * (c.f[i] - c.feq[i]);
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
