// The parallel bond: its loads against Potyondy & Cundall's formulas (the function alone), then
// in LIGGGHTS through fix external — stiffness and breaking force of a two-particle bond, a
// chain of three that breaks at its weakest bond, forces acting in the step whose positions
// made them, and a restart that continues bit for bit.
#include "dem/BondNetwork.h"
#include "dem/ContactLaw.h"
#include "dem/Liggghts.h"
#include "dem/ParallelBond.h"

#include <atom.h>
#include <lammps.h>

#include <gtest/gtest.h>
#include "MpiEnvironment.h"
#include "TestSupport.h"
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <unistd.h>

using namespace tabletsim::dem;
namespace fs = std::filesystem;
using std::numbers::pi;

namespace {


constexpr double radius = 5e-4, density = 2540, youngs = 6.13e6;
// The contacts are made soft (Hertz with this modulus) so that what moves the spheres is the bond.
constexpr double contactModulus = 1e3;

std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

// ---- the bond alone ----

ParallelBond unitBond(double R) {
    ParallelBond b;
    b.tagI = 1;
    b.tagJ = 2;
    b.radius0 = R;
    b.radiusI0 = b.radiusJ0 = radius;
    b.length0 = 2 * radius;
    b.normalStiffness = youngs / (2 * radius);
    b.shearStiffness = 0.4 * b.normalStiffness;
    b.tensileStrength = b.shearStrength = 1e300;
    return b;
}

BondBody sphere(double x) {
    const double m = density * 4.0 / 3.0 * pi * radius * radius * radius;
    return {{x, 0, 0}, {0, 0, 0}, {0, 0, 0}, radius, m};
}

TEST(ParallelBond, NormalShearBendingAndTwistAgainstTheirStiffness) {
    const double R = 1.5e-4, area = pi * R * R, inertia = pi * std::pow(R, 4) / 4, dt = 1e-7;
    const int steps = 50;
    {   // stretched by 1 µm: k_n·A·Δ towards J
        ParallelBond b = unitBond(R);
        const BondLoad l = evaluate(b, sphere(0), sphere(2 * radius + 1e-6), 0.0, 1.0, 0.0, 0.0);
        EXPECT_NEAR(l.forceOnI[0], b.normalStiffness * area * 1e-6, 1e-12 * b.normalStiffness * area * 1e-6);
        EXPECT_NEAR(l.tensileStress, b.normalStiffness * 1e-6, 1e-9 * b.normalStiffness * 1e-6);
    }
    {   // J slides along y at v: shear force k_s·A·v·t on I along +y, torque arm r − δ/2
        ParallelBond b = unitBond(R);
        BondBody j = sphere(2 * radius);
        j.v = {0, 1e-3, 0};
        BondLoad l;
        for (int s = 0; s < steps; ++s) l = evaluate(b, sphere(0), j, dt, 1.0, 0.0, 0.0);
        const double fs = b.shearStiffness * area * 1e-3 * steps * dt;
        EXPECT_NEAR(l.forceOnI[1], fs, 1e-9 * fs);
        EXPECT_NEAR(l.torqueOnI[2], radius * fs, 1e-9 * radius * fs);
        EXPECT_NEAR(l.shearStress, fs / area, 1e-9 * fs / area);
        // Angular momentum: the torques balance the couple of the two forces.
        EXPECT_NEAR(l.torqueOnI[2] + l.torqueOnJ[2] - 2 * radius * l.forceOnI[1], 0.0, 1e-12 * radius * fs);
    }
    {   // J turns about z (bending) and about x (twist) at w
        ParallelBond b = unitBond(R);
        BondBody j = sphere(2 * radius);
        j.omega = {2.0, 0, 3.0};
        BondLoad l;
        for (int s = 0; s < steps; ++s) l = evaluate(b, sphere(0), j, dt, 1.0, 0.0, 0.0);
        const double mb = b.normalStiffness * inertia * 3.0 * steps * dt;
        const double mt = b.shearStiffness * 2 * inertia * 2.0 * steps * dt;
        EXPECT_NEAR(b.bendingMoment[2], mb, 1e-9 * mb);
        EXPECT_NEAR(b.twistingMoment, mt, 1e-9 * mt);
        // P&C eq. 10: bending adds M·R/I to the rim's tension, twist M·R/J to its shear.
        EXPECT_NEAR(l.tensileStress, mb * R / inertia, 1e-6 * mb * R / inertia);
    }
}

TEST(ParallelBond, BreaksAtItsStrengthAndStaysBroken) {
    const double R = 1.5e-4;
    ParallelBond b = unitBond(R);
    b.tensileStrength = 2e4;
    const double breakAt = b.tensileStrength / b.normalStiffness; // stretch at which σ = σ_c
    double last = 0;
    bool broke = false;
    for (int s = 1; s <= 200 && !broke; ++s) {
        // Stretched in steps of 1 % of sigma_c/k_n, half a step off the breaking point.
        const double stretch = breakAt * (s - 0.5) / 100.0;
        const BondLoad l = evaluate(b, sphere(0), sphere(2 * radius + stretch), 0.0, 1.0, 0.0, 1e-3 * s);
        broke = l.broke;
        if (!broke) last = l.forceOnI[0];
        else EXPECT_EQ(s, 101) << "broke at a stretch of " << s - 0.5 << " % of sigma_c/k_n";
    }
    ASSERT_TRUE(broke);
    EXPECT_NEAR(last, 0.995 * b.tensileStrength * pi * R * R, 1e-9 * b.tensileStrength * pi * R * R);
    EXPECT_NEAR(b.brokenAt, 0.101, 1e-12);
    // Pushed back to where it held: no force, still broken.
    const BondLoad l = evaluate(b, sphere(0), sphere(2 * radius + 0.5 * breakAt), 0.0, 1.0, 0.0, 1.0);
    EXPECT_FALSE(b.intact());
    EXPECT_EQ(l.forceOnI[0], 0.0);
    // Wet: the same bond at half its strength breaks at half the stretch.
    ParallelBond wet = unitBond(R);
    wet.tensileStrength = 2e4;
    EXPECT_FALSE(evaluate(wet, sphere(0), sphere(2 * radius + 0.49 * breakAt), 0.0, 0.5, 0.0, 0.0).broke);
    EXPECT_TRUE(evaluate(wet, sphere(0), sphere(2 * radius + 0.51 * breakAt), 0.0, 0.5, 0.0, 0.0).broke);
    // A dissolving partner at 80 % of its radius leaves 64 % of the area: the force drops with it.
    ParallelBond shrink = unitBond(R);
    BondBody small = sphere(2 * radius + 1e-6);
    small.radius = 0.8 * radius;
    EXPECT_NEAR(bondRadius(shrink, radius, small.radius), 0.8 * R, 1e-15);
}

TEST(ParallelBond, WetBondsKeepTheDesignedShareOfTheirStrength) {
    BondSettings s;
    s.wetStrengthFraction = 0.14;
    s.fullyWetAt = 0.5;
    EXPECT_DOUBLE_EQ(wetStrengthFactor(s, 0.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(wetStrengthFactor(s, 0.5, 0.5), 0.14);
    EXPECT_DOUBLE_EQ(wetStrengthFactor(s, 1.0, 0.0), 0.14);          // the mean of the two
    EXPECT_DOUBLE_EQ(wetStrengthFactor(s, 0.25, 0.25), 1.0 - 0.86 * 0.5); // linear up to fullyWetAt
    EXPECT_DOUBLE_EQ(wetStrengthFactor(s, 2.0, 2.0), 0.14);          // clamped
    EXPECT_DOUBLE_EQ(wetStrengthFactor(s, -1.0, 0.0), 1.0);
}

// ---- in LIGGGHTS ----

// Spheres of radius r on the x axis at `xs`, of the given types (1-based), soft Hertz contacts,
// the bond commands declared and attached.
struct Bonded {
    std::unique_ptr<Liggghts> lig;
    std::unique_ptr<BondNetwork> bonds;
};

// modulus 0: the bond takes its contact's unloading stiffness.
BondSettings settings(int types, const std::vector<std::array<double, 3>>& pairs /* a, b, strength */,
                      double modulus = youngs) {
    BondSettings s;
    s.type = "parallel";
    s.radiusMultiplier = 1.0;
    s.dampingRatio = 0.0;
    for (const auto& p : pairs)
        s.pairs.push_back({int(p[0]), int(p[1]), modulus, 0.4, p[2], p[2]});
    (void)types;
    return s;
}

Bonded bonded(const tabletsim::test::TempDir& scratch, const std::vector<double>& xs, const std::vector<int>& types,
              const BondSettings& s, double dt, bool integrate, const std::string& restart = {},
              double restitution = 0.8) {
    Bonded b;
    const int ntypes = *std::max_element(types.begin(), types.end());
    b.lig = std::make_unique<Liggghts>(MPI_COMM_WORLD, scratch.path() / (restart.empty() ? "log.liggghts" : "log.liggghts.restart"));
    auto& lig = *b.lig;
    ContactModel hertz;
    hertz.type = "hertz";
    const ContactLaw& law = contactLaw("hertz");
    std::vector<std::string> c{"atom_style granular", "atom_modify map array", "boundary f f f", "newton off",
                               "communicate single vel yes", "units si"};
    if (restart.empty()) {
        c.push_back("region box block -0.004 0.004 -0.002 0.002 -0.002 0.002 units box");
        c.push_back("create_box " + std::to_string(ntypes) + " box");
    } else {
        c.push_back("read_restart " + restart);
    }
    c.insert(c.end(), {"neighbor 0.0005 bin", "neigh_modify delay 0", "soft_particles yes",
                       "fix mE all property/global youngsModulus peratomtype" + [&] {
                           std::string v;
                           for (int t = 0; t < ntypes; ++t) v += " " + num(contactModulus);
                           return v;
                       }(),
                       "fix mNu all property/global poissonsRatio peratomtype" + [&] {
                           std::string v;
                           for (int t = 0; t < ntypes; ++t) v += " 0.225";
                           return v;
                       }(),
                       pairProperty("mRest", "coefficientRestitution", ntypes, restitution),
                       pairProperty("mMu", "coefficientFriction", ntypes, 0.2),
                       pairProperty("mMuR", "coefficientRollingFriction", ntypes, 0.0)});
    for (const auto& p : law.properties(hertz, ntypes)) c.push_back(p);
    c.push_back("pair_style gran model " + law.liggghtsModel() + " tangential history");
    c.push_back("pair_coeff * *");
    c.push_back("timestep " + num(dt));
    if (restart.empty())
        for (std::size_t k = 0; k < xs.size(); ++k)
            c.push_back("create_atoms " + std::to_string(types[k]) + " single " + num(xs[k]) + " 0 0 units box");
    if (restart.empty()) c.push_back("set atom * diameter " + num(2 * radius) + " density " + num(density));
    for (const auto& cmd : BondNetwork::commands()) c.push_back(cmd);
    if (integrate) c.push_back("fix integrate all nve/sphere");
    lig.commands(c);
    b.bonds = std::make_unique<BondNetwork>(s, MPI_COMM_WORLD);
    b.bonds->attach(lig);
    lig.run(0, true);
    return b;
}

void place(Liggghts& lig, int tag, double x) {
    auto& a = *lig.lammps().atom;
    const int i = a.map(tag);
    a.x[i][0] = x;
    for (int d = 0; d < 3; ++d) a.v[i][d] = a.omega[i][d] = 0.0;
}

double forceX(Liggghts& lig, int tag) {
    auto& a = *lig.lammps().atom;
    return a.f[a.map(tag)][0];
}

TEST(BondInLiggghts, TwoParticleStiffnessAndBreakingForce) {
    const tabletsim::test::TempDir scratch;
    // A small overlap: the bond breaks at a stretch of sigma_c/k_n = 3.3 µm.
    const double overlap = 1e-6, d0 = 2 * radius - overlap;
    const BondSettings s = settings(1, {{0, 0, 2e4}});
    Bonded b = bonded(scratch, {-0.5 * d0, 0.5 * d0}, {1, 1}, s, 1e-7, false);
    b.bonds->form(b.lig->gather(), {});
    ASSERT_EQ(b.bonds->bonds().size(), 1u);
    // The circle where the spheres overlap: a² = r² − (d0/2)².
    const double R = std::sqrt(radius * radius - 0.25 * d0 * d0), area = pi * R * R;
    EXPECT_NEAR(b.bonds->bonds()[0].radius0, R, 1e-15);
    const double k = youngs / (2 * radius) * area; // N/m
    // Apart (no contact force): the bond alone pulls sphere 1 towards +x by k·(d − d0).
    double lastForce = 0, lastStretch = 0;
    for (int s = 1; s <= 400; ++s) {
        const double stretch = overlap + 1e-8 * s;
        place(*b.lig, 1, -0.5 * (d0 + stretch));
        place(*b.lig, 2, 0.5 * (d0 + stretch));
        b.lig->run(0, true);
        const double f = forceX(*b.lig, 1);
        if (!b.bonds->bonds()[0].intact()) break;
        // From the bond's rest length: it carries the (soft) contact's force it took over.
        const double fromRest = d0 + stretch - b.bonds->bonds()[0].length0;
        EXPECT_NEAR(f, k * fromRest, 1e-9 * k * fromRest) << "stretch " << stretch;
        lastForce = f;
        lastStretch = stretch;
    }
    ASSERT_FALSE(b.bonds->bonds()[0].intact()) << "not broken at a stretch of 24 µm";
    // It broke within one increment of σ_c·A.
    const double breaking = 2e4 * area;
    EXPECT_LE(lastForce, breaking);
    EXPECT_GT(lastForce + k * 1e-8, breaking) << "last intact at " << lastStretch;
    EXPECT_EQ(forceX(*b.lig, 1), 0.0);
    std::cout << "two-particle bond: k = " << k << " N/m, broke at " << lastForce << " N of sigma_c*A = " << breaking
              << " N\n";
}

TEST(BondInLiggghts, ChainOfThreeBreaksAtItsWeakestBond) {
    const tabletsim::test::TempDir scratch;
    const double overlap = 1e-6, d0 = 2 * radius - overlap;
    // Types 1-2 strong, 2-3 weak; the ends are pulled apart at 0.1 mm/s each (slow against the
    // chain's period of about 2 ms, so that neither bond sees a dynamic overshoot).
    const BondSettings s = settings(3, {{0, 1, 4e4}, {1, 2, 2e4}});
    Bonded b = bonded(scratch, {-d0, 0.0, d0}, {1, 2, 3}, s, 1e-7, true);
    b.lig->commands({"group ends id 1 3", "fix holdEnds ends setforce 0.0 0.0 0.0"});
    b.bonds->form(b.lig->gather(), {});
    ASSERT_EQ(b.bonds->bonds().size(), 2u);
    // The set the bonds join (what dissolveTablet maps as one body); tag 4 has no bond.
    EXPECT_EQ(b.bonds->largestCluster({3, 1, 4, 2}), (std::vector<std::int32_t>{1, 2, 3}));
    auto& a = *b.lig->lammps().atom;
    b.lig->run(0, true);
    a.v[a.map(1)][0] = -1e-4;
    a.v[a.map(3)][0] = 1e-4;
    long long steps = 0;
    while (b.bonds->counts().broken == 0 && steps < 2000000) {
        b.lig->run(1000);
        steps += 1000;
    }
    ASSERT_EQ(b.bonds->counts().broken, 1) << "no bond broke in " << steps << " steps";
    const auto& bonds = b.bonds->bonds();
    const int weak = bonds[0].pair == 1 ? 0 : 1;
    EXPECT_FALSE(bonds[weak].intact()) << "the weak (2-3) bond should break";
    EXPECT_TRUE(bonds[1 - weak].intact()) << "the strong (1-2) bond should hold";
    EXPECT_EQ(b.bonds->largestCluster({1, 2, 3}), (std::vector<std::int32_t>{1, 2}));
    std::cout << "chain: the 2-3 bond broke after " << steps << " steps\n";
}

TEST(BondInLiggghts, ForcesActInTheStepWhosePositionsMadeThem) {
    const tabletsim::test::TempDir scratch;
    const double overlap = 2e-5, d0 = 2 * radius - overlap;
    const BondSettings s = settings(1, {{0, 0, 1e30}});
    Bonded b = bonded(scratch, {-0.5 * d0, 0.5 * d0}, {1, 1}, s, 1e-7, true);
    b.bonds->form(b.lig->gather(), {});
    // Pull apart quickly so that the positions change noticeably over one step.
    auto& a = *b.lig->lammps().atom;
    place(*b.lig, 1, -0.5 * d0 - 2e-5);
    place(*b.lig, 2, 0.5 * d0 + 2e-5);
    a.v[a.map(1)][0] = -2.0;
    a.v[a.map(2)][0] = 2.0;
    b.lig->run(0, true);
    const double R = b.bonds->bonds()[0].radius0, k = youngs / (2 * radius) * pi * R * R;
    for (int step = 0; step < 3; ++step) {
        b.lig->run(1);
        const double d = a.x[a.map(2)][0] - a.x[a.map(1)][0];
        // The force at the end of the step is the bond at the step's new positions (a force
        // applied a step late would be the one of d − 4e-7 m, 1 % smaller).
        const double L0 = b.bonds->bonds()[0].length0;
        EXPECT_NEAR(forceX(*b.lig, 1), k * (d - L0), 1e-9 * k * (d - L0));
    }
}

TEST(BondInLiggghts, RestartContinuesBitForBit) {
    const tabletsim::test::TempDir scratch;
    const double overlap = 2e-5, d0 = 2 * radius - overlap;
    const BondSettings s = settings(1, {{0, 0, 1e30}});
    // Three spheres in a bent chain, shaken: shear, bending and twist all build up.
    const auto start = [&](Bonded& b) {
        auto& a = *b.lig->lammps().atom;
        a.x[a.map(3)][1] = 0.3 * radius;
        b.lig->run(0, true);
        b.bonds->form(b.lig->gather(), {});
        const double v[3][3] = {{0.1, 0.2, -0.1}, {-0.1, 0.0, 0.3}, {0.05, -0.2, 0.1}};
        for (int t = 1; t <= 3; ++t)
            for (int d = 0; d < 3; ++d) {
                a.v[a.map(t)][d] = v[t - 1][d];
                a.omega[a.map(t)][d] = 100.0 * v[(t + 1) % 3][d];
            }
    };
    std::vector<double> once, twice;
    const auto rows = [](const BondNetwork& n) {
        std::vector<double> r;
        for (const auto& b : n.bonds())
            for (double v : {b.shearForce[0], b.shearForce[1], b.shearForce[2], b.bendingMoment[0],
                             b.bendingMoment[1], b.bendingMoment[2], b.twistingMoment})
                r.push_back(v);
        return r;
    };
    {
        Bonded b = bonded(scratch, {-d0, 0.0, d0}, {1, 1, 1}, s, 1e-7, true);
        start(b);
        b.lig->run(0, true);
        b.lig->run(2000);
        b.lig->execute("write_restart " + (scratch.path() / "half.restart").string());
        b.bonds->write(scratch.path() / "bonds.state");
        // LIGGGHTS' set-up, as the continued run does: it evaluates the forces again from
        // full-step velocities (the contact damping sees them), so both runs must do it.
        b.lig->run(0, true);
        b.lig->run(2000);
        once = rows(*b.bonds);
    }
    {
        Bonded b = bonded(scratch, {}, {1}, s, 1e-7, true, (scratch.path() / "half.restart").string());
        b.bonds->read(scratch.path() / "bonds.state");
        b.lig->run(0, true);
        b.lig->run(2000);
        twice = rows(*b.bonds);
    }
    {   // Read and written again, the bond file is the same bytes.
        BondNetwork n(s, MPI_COMM_WORLD);
        n.read(scratch.path() / "bonds.state");
        n.write(scratch.path() / "again.state");
        EXPECT_EQ(tabletsim::test::readFile(scratch.path() / "bonds.state"),
                  tabletsim::test::readFile(scratch.path() / "again.state"));
    }
    ASSERT_EQ(once.size(), twice.size());
    double largest = 0;
    for (std::size_t k = 0; k < once.size(); ++k) {
        EXPECT_EQ(once[k], twice[k]) << "history value " << k;
        largest = std::max(largest, std::abs(once[k]));
    }
    EXPECT_GT(largest, 0.0) << "no history built up: the test would not see a difference";
}

} // namespace

namespace {

// Kinetic (translation and rotation) plus the bonds' elastic energy (J).
double energy(Liggghts& lig, const BondNetwork& bonds, double* elasticOut = nullptr) {
    auto& a = *lig.lammps().atom;
    double kinetic = 0, elastic = 0;
    for (int i = 0; i < a.nlocal; ++i) {
        const double m = a.rmass[i], I = 0.4 * m * a.radius[i] * a.radius[i];
        for (int d = 0; d < 3; ++d) kinetic += 0.5 * m * a.v[i][d] * a.v[i][d] + 0.5 * I * a.omega[i][d] * a.omega[i][d];
    }
    for (const auto& b : bonds.bonds()) {
        const int i = a.map(b.tagI), j = a.map(b.tagJ);
        if (i < 0 || j < 0) return std::nan(""); // flew out of the box
        double d2 = 0;
        for (int d = 0; d < 3; ++d) d2 += std::pow(a.x[j][d] - a.x[i][d], 2);
        const double R = b.radius0, A = pi * R * R, I = pi * std::pow(R, 4) / 4;
        const double stretch = std::sqrt(d2) - b.length0;
        const double fs2 = b.shearForce[0] * b.shearForce[0] + b.shearForce[1] * b.shearForce[1] +
                           b.shearForce[2] * b.shearForce[2];
        const double mb2 = b.bendingMoment[0] * b.bendingMoment[0] + b.bendingMoment[1] * b.bendingMoment[1] +
                           b.bendingMoment[2] * b.bendingMoment[2];
        elastic += 0.5 * b.normalStiffness * A * stretch * stretch + 0.5 * fs2 / (b.shearStiffness * A) +
                   0.5 * mb2 / (b.normalStiffness * I) + 0.5 * b.twistingMoment * b.twistingMoment / (b.shearStiffness * 2 * I);
    }
    if (elasticOut) *elasticOut = elastic;
    return kinetic + elastic;
}

} // namespace

TEST(BondInLiggghts, AnUndampedClusterKeepsItsEnergy) {
    // Four spheres in a tetrahedron, all six pairs bonded, shaken and spun: the bonds' springs
    // exchange energy with the motion but add none (a wrong sign in a moment or in the shear
    // history makes a mode grow).
    const tabletsim::test::TempDir scratch;
    // An overlap of 10 µm: bond discs of 71 µm, so that bending and twist are stiff enough to
    // swing several times in the 10 ms run.
    const double d0 = 2 * radius - 1e-5;
    const BondSettings s = settings(1, {{0, 0, 1e30}});
    Bonded b = bonded(scratch, {0, d0, 0.5 * d0, 0.5 * d0}, {1, 1, 1, 1}, s, 1e-7, true, {}, 1.0);
    auto& a = *b.lig->lammps().atom;
    const double h = std::sqrt(3.0) / 2 * d0;
    a.x[a.map(3)][1] = h;
    a.x[a.map(4)][1] = h / 3;
    a.x[a.map(4)][2] = std::sqrt(2.0 / 3.0) * d0;
    b.lig->run(0, true); // the contacts at these positions: a bond inherits its contact's force
    b.bonds->form(b.lig->gather(), {});
    ASSERT_EQ(b.bonds->bonds().size(), 6u);
    // Spread 12 µm apart: no contact (whose friction would take energy), every bond stretched.
    for (int t = 1; t <= 4; ++t)
        for (int d = 0; d < 3; ++d) a.x[a.map(t)][d] *= 1.0 + 1.2e-5 / d0;
    const double v[4][3] = {{1e-3, -2e-3, 0.5e-3}, {-1e-3, 1e-3, 2e-3}, {0.5e-3, 1e-3, -1e-3}, {-0.5e-3, 0, -1.5e-3}};
    for (int t = 1; t <= 4; ++t)
        for (int d = 0; d < 3; ++d) {
            a.v[a.map(t)][d] = v[t - 1][d];
            a.omega[a.map(t)][d] = 5.0 * v[(t + d) % 4][(d + 1) % 3] / radius;
        }
    b.lig->run(0, true);
    const double start = energy(*b.lig, *b.bonds);
    double largestElastic = 0, worst = 0;
    for (int k = 0; k < 100; ++k) {
        b.lig->run(1000);
        double elastic = 0;
        const double e = energy(*b.lig, *b.bonds, &elastic);
        largestElastic = std::max(largestElastic, elastic);
        ASSERT_TRUE(std::isfinite(e)) << "a sphere left the box after " << (k + 1) * 1000 << " steps";
        worst = std::max(worst, std::abs(e - start) / start);
        if (k % 10 == 9) std::cout << "  step " << (k + 1) * 1000 << ": E/E0 - 1 = " << e / start - 1 << "\n";
    }
    std::cout << "tetrahedron: energy " << start << " J, largest drift " << worst << ", largest elastic share "
              << largestElastic / start << "\n";
    EXPECT_GT(largestElastic, 0.1 * start) << "the springs took up little energy: the test would see nothing";
    // Measured 7.3e-7 (velocity Verlet's own swing about the exact energy, dt = 1e-7 s against a
    // period of 0.7 ms; the bonded pairs' soft contacts are taken off); a shear history of the wrong
    // sign throws the spheres out of the box, one that leaks energy drifts past the bound.
    EXPECT_LT(worst, 1e-5);
}

TEST(BondInLiggghts, TheBondTakesOverItsContact) {
    // Two spheres pressed to 50 µm with the seed's EEPA: a bond formed there carries the
    // contact's force (nothing jumps), then alone: pulled 2 µm apart it holds them in tension
    // (the EEPA contact would have opened within 0.85 µm), and pressed back it gives the same
    // force (the EEPA contact, opened, would have reset its plastic overlap: the ratchet).
    const tabletsim::test::TempDir scratch;
    auto lig = std::make_unique<Liggghts>(MPI_COMM_WORLD, scratch.path() / "log.liggghts");
    ContactModel m;
    m.type = "edinburgh";
    m.parameters = {{"loadingStiffness", 1e5}, {"unloadingStiffness", 4e6}, {"adhesionStiffness", 0.0},
                    {"overlapExponent", 1.5},  {"adhesionExponent", 10.0},   {"pullOffForce", 0.0}};
    const ContactLaw& law = contactLaw("edinburgh");
    lig->commands({"atom_style granular", "atom_modify map array", "boundary f f f", "newton off",
                   "communicate single vel yes", "units si",
                   "region box block -0.004 0.004 -0.002 0.002 -0.002 0.002 units box", "create_box 1 box",
                   "neighbor 0.0005 bin", "neigh_modify delay 0",
                   "fix mE all property/global youngsModulus peratomtype " + num(youngs),
                   "fix mNu all property/global poissonsRatio peratomtype 0.225",
                   pairProperty("mRest", "coefficientRestitution", 1, 0.8),
                   pairProperty("mMu", "coefficientFriction", 1, 0.2),
                   pairProperty("mMuR", "coefficientRollingFriction", 1, 0.0)});
    lig->commands(law.properties(m, 1));
    lig->commands({"pair_style gran model " + law.liggghtsModel() + " tangential history " + law.liggghtsSettings(m),
                   "pair_coeff * *", "timestep 1e-7", "create_atoms 1 single -0.0006 0 0 units box",
                   "create_atoms 1 single 0.0006 0 0 units box",
                   "set atom * diameter " + num(2 * radius) + " density " + num(density)});
    lig->commands(BondNetwork::commands());
    BondNetwork bonds(settings(1, {{0, 0, 1e30}}, 0.0), MPI_COMM_WORLD);
    bonds.attach(*lig);
    const auto at = [&](double overlap) {
        place(*lig, 1, -(radius - 0.5 * overlap));
        place(*lig, 2, radius - 0.5 * overlap);
        lig->run(0, true);
        return -forceX(*lig, 1); // > 0 pushes apart
    };
    double loaded = 0;
    for (int s = 1; s <= 50; ++s) loaded = at(1e-6 * s); // the EEPA loading branch to 50 µm
    EXPECT_NEAR(loaded, 1e5 * std::pow(5e-5, 1.5), 1e-6 * loaded);
    const auto stiffness = [&](int, int, double ri, double rj, double overlap) {
        return law.unloadingStiffness(m, {ri * rj / (ri + rj), 0, youngs, 0.225, density, radius, 0}, overlap);
    };
    bonds.form(lig->gather(), stiffness);
    ASSERT_EQ(bonds.bonds().size(), 1u);
    const double k = stiffness(0, 0, radius, radius, 5e-5); // n k2 δ^(n-1), N/m
    EXPECT_NEAR(at(5e-5), loaded, 1e-9 * loaded) << "the bond does not carry what the contact carried";
    EXPECT_NEAR(at(4.8e-5), loaded - k * 2e-6, 1e-6 * loaded) << "2 µm apart: the bond alone, in tension";
    EXPECT_LT(at(4.8e-5), 0.0);
    EXPECT_NEAR(at(5e-5), loaded, 1e-9 * loaded) << "pressed back: the same force (no ratchet)";
    std::cout << "take-over: contact " << loaded << " N at 50 um, bond stiffness " << k << " N/m\n";
}
