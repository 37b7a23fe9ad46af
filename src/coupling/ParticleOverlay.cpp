#include "ParticleOverlay.h"

#include "SphereOverlap.h"
#include "lbm/MomentumExchange.h"

#include <algorithm>
#include <cmath>

namespace tabletsim::coupling {

ParticleOverlay::ParticleOverlay(std::array<int, 3> n, std::array<bool, 3> periodic)
    : n_(n), periodic_(periodic) {
    const std::size_t cells = std::size_t(n[0]) * n[1] * n[2];
    slotOf_.assign(cells, -1);
    for (auto& v : velocity_) v.assign(cells, 0.0f);
}

void ParticleOverlay::apply(const std::vector<Particle>& particles, std::vector<float>& fraction,
                            std::vector<std::uint8_t>& flags, const lbm::SolidField::Spin& spin,
                            const std::vector<Body>& bodies) {
    particles_ = particles.size();
    bodies_ = bodies.size();
    const std::size_t nx = std::size_t(n_[0]), nxy = nx * std::size_t(n_[1]);
    const auto wrap = [&](int v, int a, int& out) {
        if (v < 0 || v >= n_[a]) {
            if (!periodic_[a]) return false;
            v = ((v % n_[a]) + n_[a]) % n_[a];
        }
        out = v;
        return true;
    };
    const auto cellOf = [&](int x, int y, int z, std::size_t& c) {
        int X, Y, Z;
        if (!wrap(x, 0, X) || !wrap(y, 1, Y) || !wrap(z, 2, Z)) return false;
        c = X + nx * Y + nxy * Z;
        return true;
    };
    // Per slot: the solids' Σ share and Σ share · velocity (the base added below).
    std::vector<float> covered;
    std::vector<std::array<double, 3>> carried;
    // A solid `owner` covers `share` of cell c, moving at u there; r: the cell centre from its reference point.
    const auto cover = [&](std::size_t c, int owner, double share, const double u[3], const std::array<double, 3>& r) {
        if (slotOf_[c] < 0) {
            slotOf_[c] = std::int32_t(cells_.size());
            cells_.push_back(c);
            covered.push_back(0.0f);
            carried.push_back({0, 0, 0});
        }
        const std::size_t slot = std::size_t(slotOf_[c]);
        covered[slot] += float(share);
        for (int a = 0; a < 3; ++a) carried[slot][a] += share * u[a];
        covers_.push_back({slot, owner, float(share), {float(r[0]), float(r[1]), float(r[2])}});
    };
    // v + ω × r
    const auto rigid = [](const std::array<double, 3>& v, const std::array<double, 3>& w,
                          const std::array<double, 3>& r, double u[3]) {
        u[0] = v[0] + w[1] * r[2] - w[2] * r[1];
        u[1] = v[1] + w[2] * r[0] - w[0] * r[2];
        u[2] = v[2] + w[0] * r[1] - w[1] * r[0];
    };
    // The cells around a sphere, with the cell centre's offset from `from` (unwrapped).
    const auto around = [&](const std::array<double, 3>& centre, double reach, auto&& visit) {
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = int(std::floor(centre[a] - reach - 1));
            hi[a] = int(std::ceil(centre[a] + reach + 1));
        }
        for (int z = lo[2]; z < hi[2]; ++z)
            for (int y = lo[1]; y < hi[1]; ++y)
                for (int x = lo[0]; x < hi[0]; ++x) {
                    std::size_t c;
                    if (!cellOf(x, y, z, c)) continue;
                    visit(c, std::array<double, 3>{x + 0.5 - centre[0], y + 0.5 - centre[1], z + 0.5 - centre[2]});
                }
    };
    for (std::size_t p = 0; p < particles.size(); ++p) {
        const Particle& q = particles[p];
        if (q.body >= 0) continue;
        around(q.centre, q.radius, [&](std::size_t c, const std::array<double, 3>& r) {
            const double share = sphereCellFraction(r, q.radius);
            if (share <= 0) return;
            double u[3];
            rigid(q.velocity, q.spin, r, u);
            cover(c, int(p), share, u, r);
        });
    }
    // Bodies: per cell the union of the member spheres' shares, or all of it where the cell lies
    // inside the envelope near a member; a cover each, in the body's own motion.
    struct Entry {
        std::size_t cell;
        double share = 0;
        std::array<double, 3> r{}; // the cell centre from the body's centre (unwrapped)
        bool near = false;
    };
    std::vector<std::vector<std::size_t>> members(bodies.size());
    for (std::size_t p = 0; p < particles.size(); ++p)
        if (particles[p].body >= 0) members.at(std::size_t(particles[p].body)).push_back(p);
    if (!bodies.empty() && bodyEntry_.empty()) bodyEntry_.assign(slotOf_.size(), -1);
    std::vector<Entry> entries;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        const Body& body = bodies[b];
        entries.clear();
        for (const std::size_t p : members[b]) {
            const Particle& q = particles[p];
            around(q.centre, q.radius + body.gap, [&](std::size_t c, const std::array<double, 3>& r) {
                const double share = sphereCellFraction(r, q.radius);
                const bool near = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) <= q.radius + body.gap;
                if (share <= 0 && !near) return;
                if (bodyEntry_[c] < 0) {
                    bodyEntry_[c] = std::int32_t(entries.size());
                    Entry e{c};
                    for (int a = 0; a < 3; ++a) e.r[a] = q.centre[a] + r[a] - body.centre[a];
                    entries.push_back(e);
                }
                Entry& e = entries[std::size_t(bodyEntry_[c])];
                e.share += share;
                e.near = e.near || near;
            });
        }
        for (Entry& e : entries) {
            bodyEntry_[e.cell] = -1;
            double fromMid[3], along = 0;
            for (int a = 0; a < 3; ++a) {
                fromMid[a] = body.centre[a] + e.r[a] - body.envelopeCentre[a];
                along += fromMid[a] * body.axis[a];
            }
            double across2 = 0;
            for (int a = 0; a < 3; ++a) across2 += std::pow(fromMid[a] - along * body.axis[a], 2);
            const bool inside = std::abs(along) <= body.halfHeight - 0.5 &&
                                std::sqrt(across2) <= body.envelopeRadius - 0.5;
            const double share = e.near && inside ? 1.0 : std::min(1.0, e.share);
            if (share <= 0) continue;
            double u[3];
            rigid(body.velocity, body.spin, e.r, u);
            cover(e.cell, int(particles.size() + b), share, u, e.r);
        }
    }
    baseFraction_.resize(cells_.size());
    baseFlags_.resize(cells_.size());
    baseVelocity_.resize(cells_.size());
    total_.resize(cells_.size());
    for (std::size_t k = 0; k < cells_.size(); ++k) {
        const std::size_t c = cells_[k];
        const float base = fraction[c];
        baseFraction_[k] = base;
        baseFlags_[k] = flags[c];
        double ub[3]; // the base solid's velocity: the spin's where it turns, else the stored one
        for (int a = 0; a < 3; ++a) {
            baseVelocity_[k][a] = velocity_[a][c];
            ub[a] = velocity_[a][c];
        }
        if (flags[c] & lbm::solidTurning) {
            const int x = int(c % nx), y = int((c / nx) % std::size_t(n_[1]));
            ub[0] = -spin.omega * (y + 0.5 - spin.axis[1]);
            ub[1] = spin.omega * (x + 0.5 - spin.axis[0]);
            ub[2] = 0;
        }
        total_[k] = base + covered[k];
        for (int a = 0; a < 3; ++a) velocity_[a][c] = float((carried[k][a] + base * ub[a]) / total_[k]);
        fraction[c] = std::min(1.0f, total_[k]);
        flags[c] = std::uint8_t((flags[c] & ~lbm::solidTurning) | lbm::solidCarried);
    }
    lbm::markSolidInterior(fraction, n_, flags, cells_);
}

void ParticleOverlay::remove(std::vector<float>& fraction, std::vector<std::uint8_t>& flags) {
    for (std::size_t k = 0; k < cells_.size(); ++k) {
        const std::size_t c = cells_[k];
        fraction[c] = baseFraction_[k];
        flags[c] = baseFlags_[k];
        slotOf_[c] = -1;
        for (int a = 0; a < 3; ++a) velocity_[a][c] = baseVelocity_[k][a];
    }
    cells_.clear();
    covers_.clear();
    particles_ = bodies_ = 0;
}

lbm::SolidField ParticleOverlay::solid(lbm::SolidField base) const {
    for (int a = 0; a < 3; ++a) base.velocity[a] = velocity_[a].data();
    return base;
}

double ParticleOverlay::coveredVolume() const {
    double v = 0;
    for (const Cover& c : covers_) v += c.share;
    return v;
}

template <class T>
std::vector<ParticleLoad> ParticleOverlay::loads(const lbm::FlowField<T>& f, const lbm::SolidField& solid,
                                                 const lbm::KernelParameters& p) const {
    const std::size_t nx = std::size_t(n_[0]), nxy = nx * std::size_t(n_[1]);
    const int zEnd = p.zEnd < 0 ? n_[2] : p.zEnd;
    const lbm::detail::ExchangeConstants<T> k(p, solid);
    std::vector<std::array<double, 3>> force(cells_.size());
#pragma omp parallel for schedule(static) if (cells_.size() >= lbm::minCellsPerThread)
    for (std::size_t s = 0; s < cells_.size(); ++s) {
        const std::size_t c = cells_[s];
        const int x = int(c % nx), y = int((c / nx) % std::size_t(n_[1])), z = int(c / nxy);
        if (z < p.zFirst || z >= zEnd) {
            force[s] = {0, 0, 0};
            continue;
        }
        double u[3], us[3];
        lbm::detail::cellExchange(f, c, x, y, z, solid, k, force[s].data(), u, us);
    }
    std::vector<ParticleLoad> loads(particles_ + bodies_);
    for (const Cover& c : covers_) {
        const double w = c.share / total_[c.slot];
        const auto& F = force[c.slot];
        ParticleLoad& l = loads[std::size_t(c.particle)];
        const double Fp[3] = {w * F[0], w * F[1], w * F[2]};
        for (int a = 0; a < 3; ++a) l.force[a] += Fp[a];
        l.torque[0] += c.offset[1] * Fp[2] - c.offset[2] * Fp[1];
        l.torque[1] += c.offset[2] * Fp[0] - c.offset[0] * Fp[2];
        l.torque[2] += c.offset[0] * Fp[1] - c.offset[1] * Fp[0];
    }
    return loads;
}

template std::vector<ParticleLoad> ParticleOverlay::loads<float>(const lbm::FlowField<float>&, const lbm::SolidField&,
                                                                 const lbm::KernelParameters&) const;
template std::vector<ParticleLoad> ParticleOverlay::loads<double>(const lbm::FlowField<double>&,
                                                                  const lbm::SolidField&,
                                                                  const lbm::KernelParameters&) const;

} // namespace tabletsim::coupling
