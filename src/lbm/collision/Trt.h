#pragma once
// TRT: the even part of the populations relaxes with ω⁺ (viscosity), the odd part with ω⁻
// fixed by the magic parameter Λ = (1/ω⁺ − ½)(1/ω⁻ − ½) (Ginzburg, Verhaeghe & d'Humières 2008).
#include "lbm/CellUpdate.h"

namespace tabletsim::lbm {

struct Trt {
    static constexpr const char* name = "trt";
    static constexpr bool needsStress = false;

    template <class T>
    static inline void collide(Cell<T>& c, T omega, T magic, const T* F, bool forced) {
        using S = typename Cell<T>::S;
        const T omegaMinus = S(1) / (magic / (S(1) / omega - S(0.5)) + S(0.5));
        T post[D3Q19::q];
#pragma GCC unroll 19
        for (int i = 0; i < D3Q19::q; ++i) {
            const int o = D3Q19::opposite(i);
            const T plus = S(0.5) * (c.f[i] + c.f[o]), minus = S(0.5) * (c.f[i] - c.f[o]);
            const T eqPlus = S(0.5) * (c.feq[i] + c.feq[o]), eqMinus = S(0.5) * (c.feq[i] - c.feq[o]);
            post[i] = c.f[i] - omega * (plus - eqPlus) - omegaMinus * (minus - eqMinus);
            if (forced) {
                T odd, even;
                c.forceTerms(i, F, odd, even);
                post[i] += (S(1) - S(0.5) * omega) * even + (S(1) - S(0.5) * omegaMinus) * odd;
            }
        }
#pragma GCC unroll 19
        for (int i = 0; i < D3Q19::q; ++i) c.f[i] = post[i];
    }
};

} // namespace tabletsim::lbm
