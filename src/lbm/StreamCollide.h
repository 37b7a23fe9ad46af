#pragma once
// The fused stream–collide step: one pass over the box, per cell load → moments →
// equilibrium → (stress, LES) → operator → (PSM solid blend) → store, with the operator,
// precision, LES, PSM and forcing fixed at compile time, so the hot loop has no virtual call
// and no branch on the model.
#include "CellUpdate.h"
#include "FlowField.h"

#include <cstdint>

namespace tabletsim::lbm {

// Solid volume fraction ε ∈ [0, 1] per cell and the solid's velocity (lattice units), for the
// partially saturated cells method (Noble & Torczynski 1998).
struct SolidField {
    const float* fraction = nullptr;  // ε per cell
    const float* velocity = nullptr;  // 3 per cell (x, y, z), or null for resting solids
};

namespace detail {

// Noble & Torczynski's weighting B = ε(τ − ½)/((1 − ε) + (τ − ½)). Measured here (PSM
// Poiseuille, off-grid walls, H = 16): B = ε puts a partly covered cell's wall a fraction of a
// cell too far into the fluid, 12–16 % L2 error at τ = 0.6, 0.51 and 0.5015; this weighting
// gives 0.3–1.0 % at all three, so it holds as τ → ½ (tests/lbm, PoiseuillePsm).
template <class T>
inline T solidWeight(T epsilon, T omega) {
    const T tm = T(1) / omega - T(0.5);
    return epsilon * tm / ((T(1) - epsilon) + tm);
}

template <class T, class Op, bool Les, bool Psm, bool Forced>
inline void updateCell(Cell<T>& c, const KernelParameters& p, const T* F, T omega0, T magic, T cs, float epsilon,
                       const float* us) {
    // The force acts on the fluid share (1 − B) of a cell only, its half-step velocity
    // shift included; otherwise a resting solid would carry F/2 of momentum into its wall.
    // (With LES the weight uses the molecular τ₀: the eddy viscosity is not the wall's.)
    const T B = Psm && epsilon > 0.0f ? (epsilon >= 1.0f ? T(1) : solidWeight(T(epsilon), omega0)) : T(0);
    T Fc[3] = {F[0], F[1], F[2]};
    if constexpr (Psm && Forced)
        for (T& v : Fc) v *= T(1) - B;
    c.moments(Fc);
    c.equilibria();
    if constexpr (Les || Op::needsStress) c.stress();
    T omega = omega0;
    if constexpr (Les) omega = c.smagorinskyOmega(omega0, cs);
    (void)p;
    if constexpr (Psm) {
        if (B > T(0)) {
            // Ω^S_i = [f_{-i} − f^eq_{-i}(ρ, u)] − [f_i − f^eq_i(ρ, u_s)]: the non-equilibrium
            // bounce-back that moves the fluid in the cell with the solid.
            T vs[3] = {0, 0, 0};
            if (us) vs[0] = T(us[0]), vs[1] = T(us[1]), vs[2] = T(us[2]);
            T solid[D3Q19::q];
            for (int i = 0; i < D3Q19::q; ++i) {
                const int o = D3Q19::opposite(i);
                solid[i] = c.f[i] + (c.f[o] - c.feq[o]) - (c.f[i] - Cell<T>::equilibrium(i, c.rho, vs));
            }
            Op::collide(c, omega, magic, Fc, Forced);
            for (int i = 0; i < D3Q19::q; ++i) c.f[i] = (T(1) - B) * c.f[i] + B * solid[i];
            return;
        }
    }
    Op::collide(c, omega, magic, Fc, Forced);
}

} // namespace detail

// One time step of the whole (periodic) box. OpenMP threads share the z–y rows.
template <class T, class Op, bool Les, bool Psm, bool Forced>
void streamCollide(FlowField<T>& field, const KernelParameters& p, const SolidField& solid) {
    using L = D3Q19;
    const auto n = field.size();
    const bool odd = field.oddNext();
    const T omega0 = T(p.omega), magic = T(p.magic), cs = T(p.smagorinsky);
    const T F[3] = {T(p.force[0]), T(p.force[1]), T(p.force[2])};
    T* slots[L::q];
    for (int i = 0; i < L::q; ++i) slots[i] = field.slot(i);

#pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < n[2]; ++z)
        for (int y = 0; y < n[1]; ++y) {
            // Row starts of the upstream (read) and downstream (write) neighbours, wrapped.
            std::size_t rowIn[L::q], rowOut[L::q];
            for (int i = 0; i < L::q; ++i) {
                rowIn[i] = field.index(0, field.wrap(y - L::cy[i], 1), field.wrap(z - L::cz[i], 2));
                rowOut[i] = field.index(0, field.wrap(y + L::cy[i], 1), field.wrap(z + L::cz[i], 2));
            }
            const std::size_t row = field.index(0, y, z);
            Cell<T> c;
            for (int x = 0; x < n[0]; ++x) {
                const std::size_t at = row + x;
                const int xs[3] = {field.wrap(x - 1, 0), x, field.wrap(x + 1, 0)};
                if (!odd) {
                    for (int i = 0; i < L::q; ++i) c.f[i] = slots[i][at];
                } else {
                    for (int i = 0; i < L::q; ++i) c.f[i] = slots[L::opposite(i)][rowIn[i] + xs[1 - L::cx[i]]];
                }
                const float epsilon = Psm ? solid.fraction[at] : 0.0f;
                const float* us = Psm && solid.velocity ? solid.velocity + 3 * at : nullptr;
                detail::updateCell<T, Op, Les, Psm, Forced>(c, p, F, omega0, magic, cs, epsilon, us);
                if (!odd) {
                    for (int i = 0; i < L::q; ++i) slots[L::opposite(i)][at] = c.f[i];
                } else {
                    for (int i = 0; i < L::q; ++i) slots[i][rowOut[i] + xs[1 + L::cx[i]]] = c.f[i];
                }
            }
        }
    field.countStep();
}

} // namespace tabletsim::lbm
