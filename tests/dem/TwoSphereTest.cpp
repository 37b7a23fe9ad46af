// Two spheres in LIGGGHTS, in-process: the normal force of EEPA and Hertz against the model's
// formula through loading, unloading and adhesion, and Hertz restitution. The spheres are
// placed at each overlap with zero velocity, so the force is the elastic one.
#include "dem/ContactLaw.h"
#include "dem/Liggghts.h"

#include <atom.h>
#include <lammps.h>

#include <gtest/gtest.h>
#include "MpiEnvironment.h"
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <sstream>

#include <unistd.h>

using namespace tabletsim::dem;
namespace fs = std::filesystem;

namespace {


constexpr double radius = 5e-4, density = 2540, youngs = 6.13e6, poisson = 0.225;

// Full precision: std::to_string would write a 1e-7 s step as 0.000000.
std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

// A folder for LIGGGHTS' log, removed with the test; declare it before the instance.
struct Scratch {
    fs::path dir;
    explicit Scratch(const std::string& name)
        : dir(fs::temp_directory_path() / ("tabletsim-dem-" + name + "-" + std::to_string(::getpid()))) {
        fs::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

// Two spheres on the x axis, one LIGGGHTS type, the given model; no integrator unless `move`.
std::unique_ptr<Liggghts> twoSpheres(const std::string& law, const ContactModel& model, double restitution, double dt,
                                     const Scratch& scratch) {
    auto lig = std::make_unique<Liggghts>(MPI_COMM_WORLD, scratch.dir / "log.liggghts");
    const ContactLaw& l = contactLaw(law);
    lig->commands({"atom_style granular", "atom_modify map array", "boundary f f f", "newton off",
                   "communicate single vel yes", "units si",
                   "region box block -0.004 0.004 -0.002 0.002 -0.002 0.002 units box", "create_box 1 box",
                   "neighbor 0.0005 bin", "neigh_modify delay 0",
                   "fix mE all property/global youngsModulus peratomtype " + num(youngs),
                   "fix mNu all property/global poissonsRatio peratomtype " + num(poisson),
                   pairProperty("mRest", "coefficientRestitution", 1, restitution),
                   pairProperty("mMu", "coefficientFriction", 1, 0.2),
                   pairProperty("mMuR", "coefficientRollingFriction", 1, 0.0)});
    lig->commands(l.properties(model, 1));
    const std::string settings = l.liggghtsSettings(model).empty() ? "" : " " + l.liggghtsSettings(model);
    lig->commands({"pair_style gran model " + l.liggghtsModel() + " tangential history" + settings, "pair_coeff * *",
                   "timestep " + num(dt), "create_atoms 1 single -0.0006 0 0 units box",
                   "create_atoms 1 single 0.0006 0 0 units box",
                   "set atom * diameter " + num(2 * radius) + " density " + num(density)});
    return lig;
}

// Force on sphere 1 along -x (repulsive positive) with the spheres `overlap` apart.
double forceAt(Liggghts& lig, double overlap) {
    auto& a = *lig.lammps().atom;
    const double half = radius - 0.5 * overlap;
    a.x[a.map(1)][0] = -half;
    a.x[a.map(2)][0] = half;
    for (int i = 0; i < 2; ++i)
        for (int d = 0; d < 3; ++d) a.v[i][d] = a.omega[i][d] = 0.0;
    lig.run(0, true);
    return -a.f[a.map(1)][0];
}

ContactModel eepa(double n, double x, double kadh, double f0) {
    ContactModel m;
    m.type = "edinburgh";
    m.parameters = {{"loadingStiffness", 1e5}, {"unloadingStiffness", 4e6}, {"adhesionStiffness", kadh},
                    {"overlapExponent", n},    {"adhesionExponent", x},     {"pullOffForce", f0}};
    return m;
}

// EEPA (Thakur et al. 2014) with a constant adhesion stiffness, for a monotonic
// load-then-unload path: max overlap dmax so far.
double eepaForce(const ContactModel& m, double d, double dmax) {
    const double k1 = m.parameter("loadingStiffness"), k2 = m.parameter("unloadingStiffness");
    const double n = m.parameter("overlapExponent"), x = m.parameter("adhesionExponent");
    const double kadh = m.parameter("adhesionStiffness"), f0 = m.parameter("pullOffForce");
    const double unload = k2 * (std::pow(d, n) - std::pow(dmax, n)) + k1 * std::pow(dmax, n);
    double f = unload >= k1 * std::pow(d, n) ? k1 * std::pow(d, n) : std::max(unload, -kadh * std::pow(d, x));
    return f + f0;
}

void checkEepaPath(const ContactModel& m, const std::string& name, bool expectAdhesion) {
    const Scratch scratch(name);
    auto lig = twoSpheres("edinburgh", m, 0.8, 1e-7, scratch);
    double dmax = 0;
    bool sawAdhesion = false, sawUnloading = false;
    std::vector<double> path;
    for (int i = 1; i <= 20; ++i) path.push_back(5e-5 * i / 20); // load to 10 % of r
    // Unload: finely first, the unloading branch of k2/k1 = 40 spans under 2 % of the overlap.
    for (int i = 1; i <= 20; ++i) path.push_back(5e-5 * (1.0 - 0.001 * i));
    for (int i = 19; i >= 1; --i) path.push_back(5e-5 * i / 20);
    for (double d : path) {
        dmax = std::max(dmax, d);
        const double expected = eepaForce(m, d, dmax);
        const double got = forceAt(*lig, d);
        EXPECT_NEAR(got, expected, 1e-9 + 1e-6 * std::abs(expected))
            << name << " at overlap " << d << " (max " << dmax << ")";
        sawUnloading |= d < dmax && expected - m.parameter("pullOffForce") > 0;
        sawAdhesion |= expected - m.parameter("pullOffForce") < -1e-12;
    }
    EXPECT_TRUE(sawUnloading);
    EXPECT_EQ(sawAdhesion, expectAdhesion);
}

} // namespace

TEST(TwoSphere, EepaSeedValuesLoadAndUnload) {
    // The seed's k1, k2, exponent 1.5; adhesion exponent 10 makes adhesion negligible.
    checkEepaPath(eepa(1.5, 10.0, 5e4, 0.0), "eepa15", false);
}

TEST(TwoSphere, EepaLinearWithAdhesionAndPullOff) {
    // Linear branches, a strong adhesion branch and a constant pull-off force.
    checkEepaPath(eepa(1.0, 1.0, 2e6, 1e-3), "eepa1", true);
}

// LIGGGHTS' edinburgh/stiffness with fixKc off and no surface energy (k_adh = 0), what an
// overlap exponent other than 1 runs with: history is the plastic overlap dp (the largest
// (1 - k1/k2)^(1/n)·d so far) and the previous overlap. A contact opened below dp and pressed
// again re-engages where it is (dp := previous overlap), reloads along k2 and meets the loading
// branch k1·d^n (1 - k1/k2)^(-1/n) beyond, where Thakur et al. would wait until dp first.
struct EepaFixKcOff {
    double k1, k2, n, f0, dp = 0, previous = 0;
    explicit EepaFixKcOff(const ContactModel& m)
        : k1(m.parameter("loadingStiffness")), k2(m.parameter("unloadingStiffness")), n(m.parameter("overlapExponent")),
          f0(m.parameter("pullOffForce")) {}
    double force(double d) {
        dp = std::max(dp, std::pow(1.0 - k1 / k2, 1.0 / n) * d);
        double f = branch(d);
        if (f <= 0 && d > previous) {
            dp = previous;
            f = branch(d);
        }
        previous = d;
        return std::max(f, 0.0) + f0;
    }
    double branch(double d) const {
        const double unload = k2 * (std::pow(d, n) - std::pow(dp, n));
        return unload >= k1 * std::pow(d, n) ? k1 * std::pow(d, n) : unload;
    }
};

// A contact unloaded to zero force and pressed again takes load again. Steps of 0.5 % of the
// overlap, as a compaction's are small (there about 1e-4 % a step): LIGGGHTS 3.8's fixKc on resets
// the maximum overlap to (k2 + k_adh)/(k2 - k1) times the overlap at the adhesion limit, right
// for an overlap exponent of 1 only; with the seed's 1.5 it held such a contact at 0 N at 1.1
// times its earlier maximum overlap (formula: 0.041 N), so a poured bed lost its stiffness. The
// seed's values therefore run with fixKc off (EepaContact.cpp), checked here through the reload.
TEST(TwoSphere, EepaSeedValuesReloadAfterFullUnload) {
    const ContactModel m = eepa(1.5, 10.0, 5e4, 0.0);
    EXPECT_EQ(contactLaw("edinburgh").liggghtsSettings(m), "fixKc off");
    const Scratch scratch("eepaReload");
    auto lig = twoSpheres("edinburgh", m, 0.8, 1e-7, scratch);
    const double dmax = 5e-5;
    std::vector<double> path;
    for (int i = 1; i <= 20; ++i) path.push_back(dmax * i / 20);              // load to 10 % of r
    for (int i = 1; i <= 20; ++i) path.push_back(dmax * (1.0 - 0.005 * i));   // unload to 0.9 dmax: open
    for (int i = 19; i >= -20; --i) path.push_back(dmax * (1.0 - 0.005 * i)); // press again to 1.1 dmax
    EepaFixKcOff model(m);
    double beyond = 0;
    bool sawOpen = false;
    for (double d : path) {
        const double expected = model.force(d);
        const double got = forceAt(*lig, d);
        EXPECT_NEAR(got, expected, 1e-9 + 1e-6 * std::abs(expected)) << "overlap " << d;
        sawOpen |= got == 0.0;
        if (d > dmax) beyond = got;
    }
    EXPECT_TRUE(sawOpen);
    // Beyond the earlier maximum it is back on the loading branch.
    EXPECT_NEAR(beyond, eepaForce(m, 1.1 * dmax, 1.1 * dmax), 1e-6 * beyond);
    std::cout << "EEPA reload: force at 1.1 dmax " << beyond << " N, loading branch "
              << eepaForce(m, 1.1 * dmax, 1.1 * dmax) << " N\n";
}

TEST(TwoSphere, HertzNormalForce) {
    ContactModel m;
    m.type = "hertz";
    const Scratch scratch("hertz");
    auto lig = twoSpheres("hertz", m, 0.8, 1e-7, scratch);
    const double ystar = effectiveModulus(youngs, poisson), reff = 0.5 * radius;
    for (double d : {1e-6, 5e-6, 2e-5, 5e-5, 2e-5, 1e-6}) {
        const double expected = 4.0 / 3.0 * ystar * std::sqrt(reff) * std::pow(d, 1.5);
        EXPECT_NEAR(forceAt(*lig, d), expected, 1e-9 * expected) << "overlap " << d;
    }
}

TEST(TwoSphere, HertzRestitution) {
    for (double e : {0.5, 0.8, 0.95}) {
        ContactModel m;
        m.type = "hertz";
        const double v = 0.5;
        const double mass = density * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
        const ContactPair pair{0.5 * radius, 0.5 * mass, youngs, poisson, density, radius, 2 * v};
        const double dt = contactLaw("hertz").contactTime(m, pair).seconds / 200.0;
        const Scratch scratch("restitution");
        auto lig = twoSpheres("hertz", m, e, dt, scratch);
        lig->command("fix integrate all nve/sphere");
        lig->command("velocity all set NULL 0 0 units box");
        lig->command("set atom 1 vx " + num(v));
        lig->command("set atom 2 vx " + num(-v));
        auto& a = *lig->lammps().atom;
        lig->run(1, true);
        // Until they separate: 0.1 mm gap each side closes in 0.1 ms; the contact lasts far less.
        lig->run(static_cast<long long>(1e-3 / dt));
        const double after = a.v[a.map(2)][0] - a.v[a.map(1)][0];
        EXPECT_NEAR(after / (2 * v), e, 0.02 * e) << "restitution " << e;
        std::cout << "Hertz restitution: given " << e << ", measured " << after / (2 * v) << '\n';
    }
}
