#include "Compaction.h"

#include "core/Case.h"
#include "core/Error.h"
#include "dem/BondNetwork.h"
#include "geometry/Stl.h"
#include "geometry/UspGeometry.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace tabletsim::dem {

namespace fs = std::filesystem;
using std::numbers::pi;

namespace {

constexpr double gravity = 9.81;                // m/s²
constexpr double looseSolidFraction = 0.5;      // a poured bed is denser than this (random loose ~0.55-0.6)
constexpr double insertionSolidFraction = 0.25; // what insert/pack fills reliably

bool isPrime(long long n) {
    if (n < 2) return false;
    for (long long d = 2; d * d <= n; ++d)
        if (n % d == 0) return false;
    return true;
}

long long nextPrime(long long n) {
    while (!isPrime(n)) ++n;
    return n;
}

std::string num(double v) {
    std::ostringstream s;
    s << std::setprecision(10) << v;
    return s.str();
}

double sphereVolume(double r) {
    return 4.0 / 3.0 * pi * r * r * r;
}

// Splits counts so that each class gets its share, the total exact (largest remainder).
std::vector<long long> apportion(const std::vector<double>& shares, long long total) {
    const double sum = [&] {
        double s = 0;
        for (double x : shares) s += x;
        return s;
    }();
    std::vector<long long> n(shares.size());
    std::vector<std::pair<double, std::size_t>> rest;
    long long used = 0;
    for (std::size_t i = 0; i < shares.size(); ++i) {
        const double exact = total * shares[i] / sum;
        n[i] = static_cast<long long>(std::floor(exact));
        used += n[i];
        rest.emplace_back(exact - n[i], i);
    }
    std::sort(rest.begin(), rest.end(), [](auto a, auto b) { return a.first > b.first; });
    for (std::size_t k = 0; used < total; ++k, ++used) ++n[rest[k % rest.size()].second];
    return n;
}

TriangleMesh cylinderWall(double radius, double z0, double z1) {
    UspDimensions d;
    d.dieDiameter = 2.0 * radius;
    d.dieHeight = z1 - z0;
    TriangleMesh m = dieMesh(d);
    for (auto& t : m.triangles)
        for (auto& v : t.v) v.z += z0;
    return m;
}

} // namespace

DemCase readDemCase(const Case& c) {
    const Dict demDict = c.dictionary("dem");
    const Dict compressionDict = c.dictionary("compression");
    DemCase d{readDemSettings(demDict), readCompressionSettings(compressionDict), {}};
    demDict.checkUnknown();
    compressionDict.checkUnknown();
    d.plan = planCompaction(c, d.dem, d.compression, compressionDict);
    return d;
}

int liggghtsSeed(long long packingSeed) {
    return static_cast<int>(nextPrime(10000 + 1000 * packingSeed));
}

CompactionPlan planCompaction(const Case& c, const DemSettings& dem, const CompressionSettings& s, const Dict& dict) {
    CompactionPlan p;
    const Dict die = dict.sub("die");
    if (s.dieSource == "geometry") {
        std::vector<std::string> warnings;
        const UspDimensions g = readUspDimensions(c.dictionary("geometry"), warnings);
        p.dieRadius = 0.5 * g.dieDiameter;
        p.dieDepth = g.dieHeight;
        p.punchClearance = g.punchClearance;
    } else if (s.dieSource == "cylinder") {
        p.dieRadius = 0.5 * s.dieDiameter;
        p.dieDepth = s.dieDepth;
    } else {
        p.dieStl = c.constant("geometry/die.stl").string();
        p.punchStl = c.constant("geometry/punch.stl").string();
        for (const auto& f : {p.dieStl, p.punchStl})
            if (!fs::exists(f)) die.fail("source", "source stl needs " + f + " (ASCII, die bottom at z = 0)");
        const Bounds b = readStl(p.dieStl).bounds();
        if (std::abs(b.min.z) > 1e-6)
            die.fail("source", p.dieStl + ": the die must start at z = 0 (it starts at " + num(b.min.z) + " m)");
        p.dieRadius = 0.25 * ((b.max.x - b.min.x) + (b.max.y - b.min.y));
        p.dieDepth = b.max.z;
        const Bounds pb = readStl(p.punchStl).bounds();
        p.punchClearance = std::max(0.0, p.dieRadius - 0.5 * (pb.max.x - pb.min.x));
    }

    // Radius classes in the order of dem.yaml's particle types; LIGGGHTS type = index + 1.
    std::vector<double> massShare, countShare;
    for (std::size_t t = 0; t < dem.types.size(); ++t) {
        const ParticleType& type = dem.types[t];
        const Material& m = dem.materials.at(type.material);
        for (const auto& [r, w] : sizeClasses(type.size)) {
            p.classes.push_back({static_cast<int>(t + 1), r, m.density, 0});
            massShare.push_back(type.massFraction * w);
            countShare.push_back(type.massFraction * w / (m.density * sphereVolume(r)));
        }
    }
    const Dict fill = dict.sub("fill");
    if (s.fillMass > 0) {
        for (std::size_t k = 0; k < p.classes.size(); ++k)
            p.classes[k].count =
                std::llround(s.fillMass * massShare[k] / (p.classes[k].density * sphereVolume(p.classes[k].radius)));
    } else {
        const auto n = apportion(countShare, s.particleCount);
        for (std::size_t k = 0; k < p.classes.size(); ++k) p.classes[k].count = n[k];
    }
    std::erase_if(p.classes, [](const InsertClass& k) { return k.count == 0; });
    if (p.classes.empty()) fill.fail(s.fillMass > 0 ? "mass" : "particleCount", "the fill holds no whole particle");
    p.minRadius = 1e300;
    for (const auto& k : p.classes) {
        p.particleCount += k.count;
        p.solidVolume += k.count * sphereVolume(k.radius);
        p.mass += k.count * k.density * sphereVolume(k.radius);
        p.minRadius = std::min(p.minRadius, k.radius);
        p.maxRadius = std::max(p.maxRadius, k.radius);
    }

    // What LIGGGHTS cannot insert or the die cannot hold.
    const double dieArea = pi * p.dieRadius * p.dieRadius;
    if (2.0 * p.maxRadius > p.dieRadius)
        die.fail("source", "a die of radius " + num(p.dieRadius) + " m is too narrow for particles of radius " +
                               num(p.maxRadius) + " m (at least 4 particle radii across)");
    const double bedHeight = p.solidVolume / (looseSolidFraction * dieArea);
    if (bedHeight > p.dieDepth)
        fill.fail(s.fillMass > 0 ? "mass" : "particleCount",
                  "the fill (" + std::to_string(p.particleCount) + " particles, " + num(p.solidVolume * 1e9) +
                      " mm³ of solid) needs about " + num(bedHeight * 1e3) + " mm of die at a solid fraction of " +
                      num(looseSolidFraction) + "; the die is " + num(p.dieDepth * 1e3) +
                      " mm deep: fill less or deepen the die");
    const double insertRadius = p.dieRadius - 1.1 * p.maxRadius;
    p.insertTop = p.maxRadius + p.solidVolume / (insertionSolidFraction * pi * insertRadius * insertRadius);
    p.insertTop = std::max(p.insertTop, p.dieDepth);

    // The DEM step from the stiffest contact (smallest particle pair of each material).
    const ContactLaw& law = contactLaw(dem.contact.type);
    const double fall = s.insertionVelocity + std::sqrt(2.0 * gravity * p.insertTop);
    // Closed by a lid, so that no particle rebounding from the bed leaves the die.
    p.feedTop = p.insertTop + 2.0 * p.maxRadius;
    p.upperPark = p.feedTop + 2.0 * p.maxRadius;
    // Above the upper punch after ejection: it ends at most a die depth above the bed top.
    p.feedShift = p.dieDepth + 4.0 * p.maxRadius;
    p.contact.seconds = 1e300;
    for (const auto& k : p.classes) {
        const Material& m = dem.materials.at(dem.types[k.type - 1].material);
        const double mass = k.density * sphereVolume(k.radius);
        const ContactPair pair{0.5 * k.radius,
                               0.5 * mass,
                               m.youngsModulus,
                               m.poissonRatio,
                               m.density,
                               k.radius,
                               std::max({fall, s.punchVelocity, s.ejectionVelocity})};
        const ContactTime t = law.contactTime(dem.contact, pair);
        if (t.seconds < p.contact.seconds) p.contact = t;
    }
    // A bond is a spring too: its stiffest is the largest disc a pair can hold (radiusMultiplier
    // × the smaller radius) between the lightest spheres of the two types.
    // (A bond that takes its contact's unloading stiffness is as stiff as that contact, which the
    // contact time above counts already.)
    for (const auto& pair : dem.bonds.pairs) {
        if (!dem.bonds.on()) break;
        if (pair.youngsModulus <= 0) continue;
        const InsertClass *a = nullptr, *b = nullptr;
        for (const auto& k : p.classes) {
            if (k.type - 1 == pair.typeA && (!a || k.radius < a->radius)) a = &k;
            if (k.type - 1 == pair.typeB && (!b || k.radius < b->radius)) b = &k;
        }
        if (!a || !b) continue;
        const double ma = a->density * sphereVolume(a->radius), mb = b->density * sphereVolume(b->radius);
        const double disc = dem.bonds.radiusMultiplier * std::min(a->radius, b->radius);
        const double stiffness = pair.youngsModulus / (a->radius + b->radius) * pi * disc * disc;
        const double seconds = pi * std::sqrt(ma * mb / (ma + mb) / stiffness);
        if (seconds < p.contact.seconds)
            p.contact = {seconds, "parallel bond " + dem.types[pair.typeA].name + "-" + dem.types[pair.typeB].name +
                                      " k_n*A up to " + num(stiffness) + " N/m"};
    }
    const double limit = p.contact.seconds / minStepsPerContact;
    if (s.timeStep > 0) {
        if (s.timeStep > limit)
            dict.fail("timeStep", "a DEM step of " + num(s.timeStep) + " s is too long: the stiffest contact (" +
                                      p.contact.branch + ") lasts " + num(p.contact.seconds) +
                                      " s, so the step must be at most " + num(limit) + " s (" +
                                      num(minStepsPerContact) + " steps per contact); or timeStep: auto");
        p.timeStep = s.timeStep;
    } else {
        p.timeStep = p.contact.seconds / s.stepsPerContact;
    }
    p.particleTypes = static_cast<int>(dem.types.size());
    p.dieWallType = p.particleTypes + 1;
    p.punchType = p.particleTypes + 2;
    p.seed = liggghtsSeed(s.packingSeed);
    return p;
}

void writeMeshes(const CompactionPlan& p, const fs::path& dir) {
    fs::create_directories(dir);
    TriangleMesh die, punch;
    if (p.dieStl.empty()) {
        die = cylinderWall(p.dieRadius, 0.0, p.dieDepth);
        UspDimensions d;
        d.dieDiameter = 2.0 * p.dieRadius;
        d.punchClearance = p.punchClearance;
        punch = punchMesh(d);
    } else {
        die = readStl(p.dieStl);
        punch = readStl(p.punchStl);
    }
    // Two halves: the x-force on each is the radial pressure times its projected area.
    TriangleMesh a, b;
    for (const auto& t : die.triangles) ((t.v[0].x + t.v[1].x + t.v[2].x >= 0) ? a : b).triangles.push_back(t);
    a.name = "dieA";
    b.name = "dieB";
    writeStl(dir / "dieA.stl", a, StlFormat::ascii);
    writeStl(dir / "dieB.stl", b, StlFormat::ascii);
    TriangleMesh feed = cylinderWall(p.dieRadius, p.dieDepth, p.feedTop);
    {
        UspDimensions d;
        d.dieDiameter = 2.0 * p.dieRadius;
        d.punchClearance = 0.0;
        TriangleMesh lid = punchMesh(d);
        for (auto& t : lid.triangles)
            for (auto& v : t.v) v.z = p.feedTop;
        feed.append(lid);
    }
    feed.name = "feed";
    writeStl(dir / "feed.stl", feed, StlFormat::ascii);
    punch.name = "punch";
    writeStl(dir / "punch.stl", punch, StlFormat::ascii);
}

ContactCommands contactCommands(const CompactionPlan& p, const DemSettings& dem, const CompressionSettings& s) {
    const int types = p.punchType;
    ContactCommands out;
    auto& c = out.properties;
    // Per-type material values: particle types from dem.yaml, then die wall and punches
    // (as stiff as the stiffest particle material, so the walls do not shorten the step).
    std::vector<const Material*> mat;
    for (const auto& t : dem.types) mat.push_back(&dem.materials.at(t.material));
    const Material* stiffest =
        *std::max_element(mat.begin(), mat.end(), [](auto a, auto b) { return a->youngsModulus < b->youngsModulus; });
    std::string E = "fix mE all property/global youngsModulus peratomtype",
                nu = "fix mNu all property/global poissonsRatio peratomtype";
    for (int i = 0; i < types; ++i) {
        const Material* m = i < p.particleTypes ? mat[i] : stiffest;
        E += " " + num(m->youngsModulus);
        nu += " " + num(m->poissonRatio);
    }
    c.push_back(E);
    c.push_back(nu);
    const auto table = [&](auto value) {
        PairTable t(types, std::vector<double>(types, 0.0));
        for (int i = 0; i < types; ++i)
            for (int j = 0; j < types; ++j) {
                const bool wi = i >= p.particleTypes, wj = j >= p.particleTypes;
                if (wi && wj)
                    t[i][j] = value(*stiffest, *stiffest, -1);
                else if (wi || wj)
                    t[i][j] = value(*mat[wi ? j : i], *mat[wi ? j : i], wi ? i : j);
                else
                    t[i][j] = value(*mat[i], *mat[j], 0);
            }
        return t;
    };
    // wall < 0: wall–wall; wall = index of the wall type for particle–wall pairs; 0 otherwise.
    c.push_back(pairProperty("mRest", "coefficientRestitution", table([](const Material& a, const Material& b, int) {
                                 return 0.5 * (a.restitution + b.restitution);
                             })));
    c.push_back(pairProperty("mMu", "coefficientFriction", table([&](const Material& a, const Material& b, int wall) {
                                 if (wall == p.dieWallType - 1) return s.wallFriction;
                                 return 0.5 * (a.friction + b.friction);
                             })));
    c.push_back(pairProperty("mMuR", "coefficientRollingFriction", table([](const Material& a, const Material& b, int) {
                                 return 0.5 * (a.rollingFriction + b.rollingFriction);
                             })));
    const ContactLaw& law = contactLaw(dem.contact.type);
    for (const auto& cmd : law.properties(dem.contact, types)) c.push_back(cmd);
    std::string cohesion;
    if (dem.contact.cohesion != "none") {
        cohesion = " cohesion " + dem.contact.cohesion;
        c.push_back(pairProperty("mCoh", "cohesionEnergyDensity", types, dem.contact.cohesionEnergyDensity));
    }
    out.model = "model " + law.liggghtsModel() + " tangential history" + cohesion + " rolling_friction cdt";
    out.settings = law.liggghtsSettings(dem.contact).empty() ? "" : " " + law.liggghtsSettings(dem.contact);
    c.push_back("pair_style gran " + out.model + out.settings);
    c.push_back("pair_coeff * *");
    return out;
}

std::vector<std::string> setupCommands(const CompactionPlan& p, const DemSettings& dem, const CompressionSettings& s,
                                       const fs::path& meshDir, const fs::path& restart) {
    const int types = p.punchType;
    // Wide enough that a particle rolling off the ejected tablet lands on the floor beside the die.
    const double L = 3.0 * p.dieRadius;
    // Room for the ejected tablet and the punch lifted above it.
    const double zTop =
        std::max({p.feedTop + p.feedShift, p.upperPark, 2.0 * p.dieDepth}) + 0.2 * p.dieDepth + 4.0 * p.maxRadius;
    std::vector<std::string> c{"atom_style granular", "atom_modify map array",      "boundary f f f",
                               "newton off",          "communicate single vel yes", "units si"};
    if (restart.empty()) {
        c.push_back("region domain block " + num(-L) + " " + num(L) + " " + num(-L) + " " + num(L) + " " +
                    num(-4.0 * p.maxRadius) + " " + num(zTop) + " units box");
        c.push_back("create_box " + std::to_string(types) + " domain");
    } else {
        c.push_back("read_restart " + restart.string());
    }
    c.push_back("neighbor " + num(p.minRadius) + " bin");
    c.push_back("neigh_modify delay 0");
    const ContactCommands contact = contactCommands(p, dem, s);
    c.insert(c.end(), contact.properties.begin(), contact.properties.end());
    const std::string& model = contact.model;
    const std::string& settings = contact.settings;
    c.push_back("timestep " + num(p.timeStep));
    c.push_back("fix gravity all gravity " + num(gravity) + " vector 0.0 0.0 -1.0");
    const auto mesh = [&](const std::string& id, const std::string& file, int type, bool stress,
                          const std::string& extra = {}) {
        return "fix " + id + " all mesh/surface" + (stress ? "/stress" : "") + " file " + (meshDir / file).string() +
               " type " + std::to_string(type) + extra;
    };
    c.push_back(mesh("dieA", "dieA.stl", p.dieWallType, true));
    c.push_back(mesh("dieB", "dieB.stl", p.dieWallType, true));
    // One wall fix for every mesh, made once (see CompactionPlan::upperPark): remaking it would
    // drop the wall contact history (EEPA's maximum overlap with the wall), which a restart
    // restores, so a continued run would start from another state than the uninterrupted one.
    // The punches and the feed move by velocity variables that compactTablet sets.
    c.push_back(mesh("feed", "feed.stl", p.dieWallType, false));
    c.push_back(mesh("lower", "punch.stl", p.punchType, true));
    c.push_back(mesh("upper", "punch.stl", p.punchType, true, " move 0 0 " + num(p.upperPark)));
    c.push_back("variable zero equal 0");
    for (const char* v : {"vUpper", "vLower", "vFeed"}) c.push_back(std::string("variable ") + v + " equal 0");
    c.push_back("fix moveFeed all move/mesh mesh feed linear/variable v_zero v_zero v_vFeed");
    c.push_back("fix moveLower all move/mesh mesh lower linear/variable v_zero v_zero v_vLower");
    c.push_back("fix moveUpper all move/mesh mesh upper linear/variable v_zero v_zero v_vUpper");
    c.push_back("fix walls all wall/gran " + model + " mesh n_meshes 5 meshes dieA dieB feed lower upper" + settings);
    c.push_back("fix floor all wall/gran " + model + " primitive type " + std::to_string(p.punchType) + " zplane " +
                num(-3.0 * p.maxRadius) + settings);
    if (restart.empty()) {
        // One template and one insertion per radius class, so each class gets exactly its count;
        // particles_in_region counts what is already there, hence the running total.
        long long seed = p.seed, total = 0;
        const auto next = [&] {
            seed = nextPrime(seed + 1);
            return std::to_string(seed);
        };
        const double insertRadius = p.dieRadius - 1.1 * p.maxRadius;
        c.push_back("region fill cylinder z 0 0 " + num(insertRadius) + " " + num(p.maxRadius) + " " +
                    num(p.insertTop) + " units box");
        for (std::size_t k = 0; k < p.classes.size(); ++k) {
            const InsertClass& ic = p.classes[k];
            const std::string id = std::to_string(k + 1);
            total += ic.count;
            c.push_back("fix template" + id + " all particletemplate/sphere " + std::to_string(p.seed) + " atom_type " +
                        std::to_string(ic.type) + " density constant " + num(ic.density) + " radius constant " +
                        num(ic.radius));
            c.push_back("fix distribution" + id + " all particledistribution/discrete " + next() + " 1 template" + id +
                        " 1.0");
            c.push_back("fix insert" + id + " all insert/pack seed " + next() + " distributiontemplate distribution" +
                        id + " vel constant 0 0 " + num(-s.insertionVelocity) +
                        " insert_every once overlapcheck yes all_in yes" + " particles_in_region " +
                        std::to_string(total) + " region fill ntry_mc 10000");
        }
    }
    if (dem.bonds.on())
        for (const auto& cmd : BondNetwork::commands()) c.push_back(cmd);
    c.push_back("fix integrate all nve/sphere");
    c.push_back("thermo_style custom step atoms ke");
    c.push_back("thermo_modify lost ignore norm no");
    c.push_back("thermo " + std::to_string(std::max<long long>(1, std::llround(s.sampleInterval / p.timeStep))));
    return c;
}

} // namespace tabletsim::dem
