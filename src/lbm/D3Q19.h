#pragma once
// The D3Q19 velocity set: rest, 6 faces, 12 edges. Direction i and opposite(i) = i ± 9 pair
// up (1..9 with 10..18), which the AA pattern and bounce-back use.
#include <array>

namespace tabletsim::lbm {

struct D3Q19 {
    static constexpr int q = 19;
    static constexpr std::array<int, q> cx{0, 1, 0, 0, 1, 1, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0, -1, -1, 0};
    static constexpr std::array<int, q> cy{0, 0, 1, 0, 1, -1, 1, 0, 0, 1, 0, -1, 0, -1, 1, -1, 0, 0, -1};
    static constexpr std::array<int, q> cz{0, 0, 0, 1, 0, 0, 1, 1, -1, -1, 0, 0, -1, 0, 0, -1, -1, 1, 1};
    static constexpr double w0 = 1.0 / 3.0, w1 = 1.0 / 18.0, w2 = 1.0 / 36.0;
    static constexpr std::array<double, q> w{w0, w1, w1, w1, w2, w2, w2, w2, w2, w2,
                                             w1, w1, w1, w2, w2, w2, w2, w2, w2};
    static constexpr int opposite(int i) { return i == 0 ? 0 : (i <= 9 ? i + 9 : i - 9); }
    static constexpr double cs2 = 1.0 / 3.0;
};

// Compile-time checks of the set: weights sum to 1, opposite directions are opposite, and
// the second moment is isotropic (Σ w c_α c_β = c_s² δ_αβ).
namespace detail {
constexpr bool checkD3Q19() {
    double sum = 0, xx = 0, xy = 0;
    for (int i = 0; i < D3Q19::q; ++i) {
        sum += D3Q19::w[i];
        xx += D3Q19::w[i] * D3Q19::cx[i] * D3Q19::cx[i];
        xy += D3Q19::w[i] * D3Q19::cx[i] * D3Q19::cy[i];
        const int o = D3Q19::opposite(i);
        if (D3Q19::cx[o] != -D3Q19::cx[i] || D3Q19::cy[o] != -D3Q19::cy[i] || D3Q19::cz[o] != -D3Q19::cz[i])
            return false;
    }
    return sum > 1 - 1e-15 && sum < 1 + 1e-15 && xx > D3Q19::cs2 - 1e-15 && xx < D3Q19::cs2 + 1e-15 && xy == 0;
}
static_assert(checkD3Q19(), "D3Q19 velocity set is inconsistent");
} // namespace detail

} // namespace tabletsim::lbm
