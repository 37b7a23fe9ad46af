#include "BondedBody.h"

#include "core/Error.h"
#include "dem/TabletGeometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tabletsim::coupling {

namespace {

using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>; // rows

V3 cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 times(const M3& m, const V3& v) {
    return {dot(m[0], v), dot(m[1], v), dot(m[2], v)};
}

double determinant(const M3& m) {
    return dot(m[0], cross(m[1], m[2]));
}
// The inverse by cofactors (rows of the inverse's transpose are the cross products).
M3 inverse(const M3& m) {
    const double det = determinant(m);
    const V3 c0 = cross(m[1], m[2]), c1 = cross(m[2], m[0]), c2 = cross(m[0], m[1]);
    M3 inv;
    for (int i = 0; i < 3; ++i)
        inv[std::size_t(i)] = {c0[std::size_t(i)] / det, c1[std::size_t(i)] / det, c2[std::size_t(i)] / det};
    return inv;
}
M3 transpose(const M3& m) {
    M3 t;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) t[i][j] = m[j][i];
    return t;
}
// The rotation of A's polar decomposition A = R S: Newton's iteration R ← ½(R + R⁻ᵀ), which
// converges quadratically for a non-singular A.
M3 rotationOf(M3 r) {
    for (int k = 0; k < 50; ++k) {
        const M3 it = transpose(inverse(r));
        double change = 0;
        for (std::size_t i = 0; i < 3; ++i)
            for (std::size_t j = 0; j < 3; ++j) {
                const double next = 0.5 * (r[i][j] + it[i][j]);
                change = std::max(change, std::abs(next - r[i][j]));
                r[i][j] = next;
            }
        if (change < 1e-14) break;
    }
    return r;
}
// Σ m (|r|² 1 − r rᵀ) + own·1: the inertia tensor of point masses (plus spheres' own inertia).
void addInertia(M3& inertia, double m, const V3& r) {
    const double r2 = dot(r, r);
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) inertia[i][j] += m * ((i == j ? r2 : 0.0) - r[i] * r[j]);
}

} // namespace

BondedBody::BondedBody(const dem::Particles& all, const std::vector<char>& member, V3 axis) {
    const double a = std::sqrt(dot(axis, axis));
    if (!(a > 0)) throw Error("BondedBody: the envelope's axis has no direction");
    for (double& c : axis) c /= a;
    axis0_ = axis;
    std::vector<std::pair<std::int32_t, std::size_t>> byTag;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (member.at(i)) byTag.push_back({all.tag[i], i});
    if (byTag.empty()) throw Error("BondedBody: no members");
    std::sort(byTag.begin(), byTag.end());
    V3 centre{0, 0, 0};
    for (const auto& [tag, i] : byTag) {
        tags_.push_back(tag);
        massOf_.push_back(all.mass[i]);
        mass_ += all.mass[i];
        for (std::size_t c = 0; c < 3; ++c) centre[c] += all.mass[i] * all.x[3 * i + c];
        gap_ = std::max(gap_, all.radius[i]);
    }
    for (double& c : centre) c /= mass_;
    // The envelope in a frame whose z is the axis, centred on the centre of mass.
    const V3 helper = std::abs(axis[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
    V3 e1 = cross(helper, axis);
    const double n1 = std::sqrt(dot(e1, e1));
    for (double& c : e1) c /= n1;
    const V3 e2 = cross(axis, e1);
    std::vector<double> local, radius;
    for (const auto& [tag, i] : byTag) {
        const V3 r{all.x[3 * i] - centre[0], all.x[3 * i + 1] - centre[1], all.x[3 * i + 2] - centre[2]};
        released_.push_back(r);
        local.insert(local.end(), {dot(r, e1), dot(r, e2), dot(r, axis)});
        radius.push_back(all.radius[i]);
    }
    now_ = released_;
    const dem::TabletEnvelope env = dem::envelopeFromSurfaces(local, radius, std::vector<char>(radius.size(), 1));
    envelopeRadius_ = env.radius;
    halfHeight_ = 0.5 * env.height;
    for (std::size_t c = 0; c < 3; ++c) midOffset0_[c] = 0.5 * (env.bottom + env.top) * axis[c];
}

bool BondedBody::isMember(std::int32_t tag) const {
    return std::binary_search(tags_.begin(), tags_.end(), tag);
}

Body BondedBody::motion(const dem::Particles& all) {
    std::vector<std::size_t> at(tags_.size(), all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        const auto it = std::lower_bound(tags_.begin(), tags_.end(), all.tag[i]);
        if (it != tags_.end() && *it == all.tag[i]) at[std::size_t(it - tags_.begin())] = i;
    }
    mass_ = 0;
    V3 centre{0, 0, 0}, velocity{0, 0, 0};
    for (std::size_t k = 0; k < tags_.size(); ++k) {
        const std::size_t i = at[k];
        if (i == all.size())
            throw Error("BondedBody: member " + std::to_string(tags_[k]) + " is not among the particles");
        massOf_[k] = all.mass[i];
        mass_ += massOf_[k];
        for (std::size_t c = 0; c < 3; ++c) {
            centre[c] += massOf_[k] * all.x[3 * i + c];
            velocity[c] += massOf_[k] * all.v[3 * i + c];
        }
    }
    for (std::size_t c = 0; c < 3; ++c) {
        centre[c] /= mass_;
        velocity[c] /= mass_;
    }
    V3 momentum{0, 0, 0};
    M3 inertia{}, fit{}; // fit: Σ m r r₀ᵀ
    for (std::size_t k = 0; k < tags_.size(); ++k) {
        const std::size_t i = at[k];
        const double m = massOf_[k], own = 0.4 * m * all.radius[i] * all.radius[i];
        V3 r, dv, w;
        for (std::size_t c = 0; c < 3; ++c) {
            r[c] = all.x[3 * i + c] - centre[c];
            dv[c] = all.v[3 * i + c] - velocity[c];
            w[c] = all.omega[3 * i + c];
        }
        now_[k] = r;
        const V3 l = cross(r, dv);
        for (std::size_t c = 0; c < 3; ++c) momentum[c] += m * l[c] + own * w[c];
        addInertia(inertia, m, r);
        for (std::size_t c = 0; c < 3; ++c) {
            inertia[c][c] += own;
            for (std::size_t d = 0; d < 3; ++d) fit[c][d] += m * r[c] * released_[k][d];
        }
    }
    const M3 rotation = rotationOf(fit);
    Body b;
    b.centre = centre;
    b.velocity = velocity;
    b.spin = times(inverse(inertia), momentum);
    b.axis = times(rotation, axis0_);
    const V3 mid = times(rotation, midOffset0_);
    for (std::size_t c = 0; c < 3; ++c) b.envelopeCentre[c] = centre[c] + mid[c];
    b.envelopeRadius = envelopeRadius_;
    b.halfHeight = halfHeight_;
    b.gap = gap_;
    last_ = b;
    hasLast_ = true;
    return b;
}

void BondedBody::shareOut(const V3& force, const V3& torque, const dem::Particles& all, std::vector<V3>& forces) const {
    M3 inertia{};
    for (std::size_t k = 0; k < tags_.size(); ++k) addInertia(inertia, massOf_[k], now_[k]);
    const V3 alpha = times(inverse(inertia), torque);
    for (std::size_t i = 0; i < all.size(); ++i) {
        const auto it = std::lower_bound(tags_.begin(), tags_.end(), all.tag[i]);
        if (it == tags_.end() || *it != all.tag[i]) continue;
        const std::size_t k = std::size_t(it - tags_.begin());
        const V3 spun = cross(alpha, now_[k]);
        for (std::size_t c = 0; c < 3; ++c) forces.at(i)[c] += massOf_[k] * (force[c] / mass_ + spun[c]);
    }
}

void BondedBody::innerInertia(double fluidDensity, double dt, V3& force, V3& torque) {
    if (!hasLast_) return;
    const std::array<double, 6> now{last_.velocity[0], last_.velocity[1], last_.velocity[2],
                                    last_.spin[0],     last_.spin[1],     last_.spin[2]};
    if (hasPrevious_) {
        const double R = envelopeRadius_, H = 2 * halfHeight_;
        const double volume = std::numbers::pi * R * R * H;
        const double along = volume * R * R / 2, across = volume * (3 * R * R + H * H) / 12;
        V3 dw;
        for (std::size_t c = 0; c < 3; ++c) {
            force[c] += fluidDensity * volume * (now[c] - previous_[c]) / dt;
            dw[c] = (now[3 + c] - previous_[3 + c]) / dt;
        }
        const double dwAlong = dot(dw, last_.axis);
        for (std::size_t c = 0; c < 3; ++c)
            torque[c] += fluidDensity * (across * dw[c] + (along - across) * dwAlong * last_.axis[c]);
    }
    previous_ = now;
    hasPrevious_ = true;
}

} // namespace tabletsim::coupling
