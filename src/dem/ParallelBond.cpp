#include "ParallelBond.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tabletsim::dem {

namespace {

using std::numbers::pi;

Vector operator+(const Vector& a, const Vector& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vector operator-(const Vector& a, const Vector& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vector operator*(double s, const Vector& a) {
    return {s * a[0], s * a[1], s * a[2]};
}
double dot(const Vector& a, const Vector& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vector cross(const Vector& a, const Vector& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vector& a) {
    return std::sqrt(dot(a, a));
}

// The part of `v` perpendicular to the unit axis `n`, at its old length: the history turns
// with the bond instead of shrinking (the usual rotation of shear history in DEM).
Vector turnedInto(const Vector& v, const Vector& n) {
    const double before = norm(v);
    if (before == 0) return v;
    const Vector p = v - dot(v, n) * n;
    const double after = norm(p);
    return after > 0 ? (before / after) * p : Vector{};
}

} // namespace

double bondRadius(const ParallelBond& b, double radiusI, double radiusJ) {
    // A swelling partner does not grow the bond; a shrinking one takes contact area with it.
    return b.radius0 * std::min({1.0, radiusI / b.radiusI0, radiusJ / b.radiusJ0});
}

BondLoad evaluate(ParallelBond& b, const BondBody& i, const BondBody& j, double dt, double strengthFactor,
                  double dampingRatio, double time, double momentContribution) {
    BondLoad load;
    if (!b.intact()) return load;
    const Vector axis = j.x - i.x;
    const double distance = norm(axis);
    if (distance <= 0) return load;
    const Vector n = (1.0 / distance) * axis;

    const double R = bondRadius(b, i.radius, j.radius);
    const double area = pi * R * R, inertia = 0.25 * pi * R * R * R * R, polar = 2.0 * inertia;
    const double kn = b.normalStiffness * area, ks = b.shearStiffness * area;

    // Contact point in the middle of the overlap; relative velocity of J against I there.
    const double overlap = i.radius + j.radius - distance;
    const Vector armI = (i.radius - 0.5 * overlap) * n, armJ = armI - axis;
    const Vector vRel = (j.v + cross(j.omega, armJ)) - (i.v + cross(i.omega, armI));
    const Vector vNormal = dot(vRel, n) * n, vShear = vRel - vNormal;
    const Vector spin = j.omega - i.omega;
    const double twistRate = dot(spin, n);
    const Vector bendRate = spin - twistRate * n;

    b.shearForce = turnedInto(b.shearForce, n);
    b.bendingMoment = turnedInto(b.bendingMoment, n);
    if (dt > 0) {
        // P&C eqs. 6–9: increments resist the relative displacement and rotation.
        b.shearForce = b.shearForce + (ks * dt) * vShear;
        b.bendingMoment = b.bendingMoment + (b.normalStiffness * inertia * dt) * bendRate;
        b.twistingMoment += b.shearStiffness * polar * dt * twistRate;
    }
    const double compression = kn * (b.length0 - distance); // N, > 0 pushes apart

    // P&C eq. 10: the largest stresses on the rim.
    const double pull = -compression / area, bending = momentContribution * norm(b.bendingMoment) * R / inertia;
    const double sliding = norm(b.shearForce) / area, twist = momentContribution * std::abs(b.twistingMoment) * R / polar;
    load.pullStress = pull;
    load.bendingStress = bending;
    load.slidingStress = sliding;
    load.twistStress = twist;
    load.tensileStress = pull + bending;
    load.shearStress = sliding + twist;
    const bool tension = load.tensileStress >= strengthFactor * b.tensileStrength;
    if (tension || load.shearStress >= strengthFactor * b.shearStrength) {
        b.brokenAt = time;
        b.failure = tension ? (pull >= bending ? ParallelBond::tensionByPull : ParallelBond::tensionByBending)
                            : (sliding >= twist ? ParallelBond::shearBySliding : ParallelBond::shearByTwist);
        b.shearForce = b.bendingMoment = Vector{};
        b.twistingMoment = 0;
        load.broke = true;
        return load;
    }

    Vector force = b.shearForce - compression * n;
    Vector moment = b.bendingMoment + b.twistingMoment * n;
    if (dampingRatio > 0) {
        // Dashpots on all four springs, each at `dampingRatio` of its critical value.
        const double meff = i.mass * j.mass / (i.mass + j.mass);
        force = force + (2.0 * dampingRatio * std::sqrt(meff * kn)) * vNormal +
                (2.0 * dampingRatio * std::sqrt(meff * ks)) * vShear;
        const double inertiaI = 0.4 * i.mass * i.radius * i.radius, inertiaJ = 0.4 * j.mass * j.radius * j.radius;
        const double ieff = inertiaI * inertiaJ / (inertiaI + inertiaJ);
        moment = moment + (2.0 * dampingRatio * std::sqrt(ieff * b.normalStiffness * inertia)) * bendRate +
                 (2.0 * dampingRatio * std::sqrt(ieff * b.shearStiffness * polar) * twistRate) * n;
    }
    load.forceOnI = force;
    load.torqueOnI = cross(armI, force) + moment;
    load.torqueOnJ = cross(armJ, -1.0 * force) - moment;
    return load;
}

} // namespace tabletsim::dem
