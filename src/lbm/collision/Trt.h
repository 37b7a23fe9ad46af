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
        const T omegaMinus = T(1) / (magic / (T(1) / omega - T(0.5)) + T(0.5));
        T post[D3Q19::q];
        for (int i = 0; i < D3Q19::q; ++i) {
            const int o = D3Q19::opposite(i);
            const T plus = T(0.5) * (c.f[i] + c.f[o]), minus = T(0.5) * (c.f[i] - c.f[o]);
            const T eqPlus = T(0.5) * (c.feq[i] + c.feq[o]), eqMinus = T(0.5) * (c.feq[i] - c.feq[o]);
            post[i] = c.f[i] - omega * (plus - eqPlus) - omegaMinus * (minus - eqMinus);
            if (forced) {
                T odd, even;
                c.forceTerms(i, F, odd, even);
                post[i] += (T(1) - T(0.5) * omega) * even + (T(1) - T(0.5) * omegaMinus) * odd;
            }
        }
        for (int i = 0; i < D3Q19::q; ++i) c.f[i] = post[i];
    }
};

} // namespace tabletsim::lbm
