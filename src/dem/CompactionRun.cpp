// The compaction run: pour, press, hold, unload, eject, each a loop of short LIGGGHTS runs
// ("sample chunks") between which the punch force is read and the punch velocities changed.
#include "Compaction.h"

#include "core/Case.h"
#include "core/Control.h"
#include "core/Error.h"
#include "core/Log.h"
#include "core/TimeName.h"
#include "dem/BondNetwork.h"
#include "dem/Heckel.h"
#include "dem/Liggghts.h"
#include "dem/ParticleContacts.h"
#include "dem/TabletGeometry.h"
#include "io/Checksum.h"
#include "io/CsvWriter.h"
#include "io/PvdCollection.h"
#include "io/TimeFolder.h"
#include "io/VtkWriters.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <sstream>

namespace tabletsim::dem {

namespace fs = std::filesystem;
using std::numbers::pi;

namespace {

constexpr double gravity = 9.81; // m/s², as in the set-up (Compaction.cpp)

enum class Phase { pour = 0, load = 1, hold = 2, unload = 3, eject = 4, relax = 5 };
const char* phaseName(Phase p) {
    static const char* names[] = {"pour", "load", "hold", "unload", "eject", "relax"};
    return names[static_cast<int>(p)];
}

std::string num(double v) {
    std::ostringstream s;
    s << std::setprecision(10) << v;
    return s.str();
}

struct Sample {
    double time = 0, displacement = 0, upperForce = 0, lowerForce = 0, wallPressure = 0, upperPressure_MPa = 0;
    double solidFraction = 0;
    Phase phase = Phase::pour;
};

class CompactionRunner {
public:
    CompactionRunner(const Case& c, MPI_Comm comm, const DemSettings& dem, const CompressionSettings& s,
                     const CompactionPlan& p)
        : case_(c), comm_(comm), dem_(dem), s_(s), p_(p) {
        MPI_Comm_rank(comm, &rank_);
        work_ = c.root() / "compaction" / "liggghts";
        post_ = c.postProcessing("compaction") / "0";
        if (rank_ == 0) {
            fs::create_directories(work_);
            writeMeshes(p, work_);
            fs::create_directories(post_);
        }
        MPI_Barrier(comm);
        chunk_ = std::max<long long>(1, std::llround(s.sampleInterval / p.timeStep));
    }

    CompactionSummary run() {
        const auto start = std::chrono::steady_clock::now();
        lastProgress_ = start;
        auto& o = Log::out();
        // A poured bed to continue from (control.yaml startFrom), or none: start from rest.
        std::optional<io::TimeEntry> from =
            io::startTime(case_.root() / "compaction", readControl(case_.dictionary("control")));
        io::TimeInfo fromInfo;
        if (from) {
            fromInfo = io::readTimeInfo(from->folder);
            const std::string stage = fromInfo.extra["stage"] ? fromInfo.extra["stage"].as<std::string>() : "";
            if (stage == "ejected") {
                o << "\ncompaction/" << from->folder.filename().string()
                  << " holds the ejected tablet: the compaction is complete (Allclean, or remove compaction/, to run "
                     "it again)\n";
                return summary_;
            }
            if (stage != "poured") {
                // Only a poured bed continues; a later stage starts again from its pour.
                from.reset();
                for (const auto& e : io::listTimes(case_.root() / "compaction")) {
                    const io::TimeInfo i = io::readTimeInfo(e.folder);
                    if (i.extra["stage"] && i.extra["stage"].as<std::string>() == "poured") {
                        from = e;
                        fromInfo = i;
                    }
                }
            }
        }
        Liggghts lig(comm_, work_ / (from ? "log.liggghts.restart" : "log.liggghts"));
        lig_ = &lig;
        if (from) {
            t_ = fromInfo.time;
            input_ = "compaction/" + from->folder.filename().string();
            o << "\nContinuing from the poured bed in compaction/" << from->folder.filename().string() << " (t = " << t_
              << " s)\n";
            lig.commands(setupCommands(p_, dem_, s_, work_, from->folder / "liggghts.restart"));
            attachBonds();
            if (!dem_.liggghtsCommands.empty()) lig.commands(dem_.liggghtsCommands);
            restartCsv(t_);
            const Particles all = lig.gather();
            int same = 1;
            if (rank_ == 0) same = particleHash(all) == fromInfo.extra["particleHash"].as<std::string>("");
            MPI_Bcast(&same, 1, MPI_INT, 0, comm_);
            if (!same)
                throw Error("the LIGGGHTS restart of compaction/" + from->folder.filename().string() +
                            " does not give the particle state that was written there");
            o << "Particle state identical to the one written (" << lig.particleCount() << " particles, hash "
              << fromInfo.extra["particleHash"].as<std::string>("") << ")\n";
            checkCount("restart");
        } else {
            lig.commands(setupCommands(p_, dem_, s_, work_));
            attachBonds();
            if (!dem_.liggghtsCommands.empty()) {
                o << "Pass-through LIGGGHTS commands from system/dem.yaml liggghts:\n";
                lig.commands(dem_.liggghtsCommands);
            }
            if (rank_ == 0)
                csv_ = std::make_unique<io::CsvWriter>(post_ / "punch.csv", columns(), io::CsvWriter::Mode::overwrite);

            // Pour: insert, let the bed settle under gravity.
            o << "\nPour: " << p_.particleCount
              << " particles into the die, insertion region up to z = " << p_.insertTop * 1e3 << " mm\n"
              << std::flush;
            lig.screenOn(true);
            lig.run(1, true);
            lig.screenOn(false);
            if (lig.particleCount() != p_.particleCount)
                throw Error("LIGGGHTS inserted " + std::to_string(lig.particleCount()) + " of " +
                            std::to_string(p_.particleCount) +
                            " particles: the insertion region (up to z = " + num(p_.insertTop) + " m) is too crowded");
            settle();
            checkCount("pour");
            if (const long long out = lig.countOutside(p_.dieRadius); out > 0)
                throw Error(std::to_string(out) +
                            " particles landed outside the die during the pour: lower fill.insertionVelocity");
            writeFolder("poured");
        }

        const long long firstStep = from ? lig.step() : 0;
        // The upper punch down from its place above the feed lid to just above the bed, the feed
        // lifted out of the way of the ejected tablet: meshes pass through each other.
        bedTop_ = lig.maxTop();
        zUpper0_ = bedTop_ + 0.1 * p_.minRadius;
        travel();
        if (rank_ == 0) {
            std::ofstream in(work_ / (from ? "in.compaction.restart" : "in.compaction"));
            in << lig.script();
        }
        o << "Bed settled at t = " << t_ << " s: top at " << bedTop_ * 1e3 << " mm, solid fraction "
          << solidFraction(bedTop_) << "\n\nPress: punch at " << s_.punchVelocity << " m/s until " << s_.stopType << " "
          << s_.stopValue << "\n"
          << std::flush;
        press();
        measureAtStop();
        writeFolder("pressed");
        hold();
        formBonds();
        unload();
        logBondLoads("after unloading");
        checkCount("press");
        eject();
        logBondLoads("after ejection");
        rest();
        // Out of the die a bonded tablet can shed a particle (a broken bond gives back its energy):
        // one that flew out of LIGGGHTS' box is counted off the tablet, not an error.
        lostFromBox_ = p_.particleCount - lig.particleCount();
        if (lostFromBox_ > 0)
            Log::warning(std::to_string(lostFromBox_) +
                         " particles left LIGGGHTS' box after the ejection (knocked off the tablet); tablet.yaml "
                         "counts them off the tablet");
        const std::string last = writeFolder("ejected", true);
        summary_.steps = lig.step() - firstStep;
        summary_.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        lig_ = nullptr;
        if (rank_ == 0) postProcess();
        o << "\nTablet in compaction/" << last << ": " << summary_.particleCount << " particles, "
          << summary_.mass * 1e6 << " mg, height " << summary_.height * 1e3 << " mm, solid fraction "
          << summary_.solidFraction << "\n  maximum punch force " << summary_.maxForce << " N ("
          << summary_.maxPressure_MPa << " MPa), at the stop " << summary_.stopForce << " N, held "
          << summary_.heldForce << " N\n  residual displacement " << summary_.residualDisplacement * 1e3 << " of "
          << summary_.maxDisplacement * 1e3 << " mm (" << 100 * residualFraction() << " %), elastic recovery "
          << 100 * summary_.elasticRecovery << " %, ejection force " << summary_.ejectionForce << " N\n"
          << "  " << summary_.steps << " DEM steps in " << summary_.wallTime
          << " s: " << 1e6 * summary_.wallTime / summary_.steps << " us per step, "
          << summary_.particleCount * summary_.steps / summary_.wallTime << " particle-steps/s\n";
        return summary_;
    }

private:
    static std::vector<std::string> columns() {
        return {"time [s]",
                "upper punch displacement [m]",
                "upper punch force [N]",
                "lower punch force [N]",
                "die wall radial pressure [Pa]",
                "upper punch pressure [MPa]",
                "solid fraction [-]",
                "phase [-]",
                "broken bonds [-]"};
    }

    void attachBonds() {
        if (!dem_.bonds.on()) return;
        bonds_ = std::make_unique<BondNetwork>(dem_.bonds, comm_);
        bonds_->attach(*lig_);
    }

    // Bonds at the contacts of the compact as it stands at the end of the hold, each sized from
    // its overlap there (the plastic contact the pressure made).
    void formBonds() {
        if (!bonds_) return;
        const ContactLaw& law = contactLaw(dem_.contact.type);
        bonds_->form(lig_->gatherAll(), [&](int typeI, int typeJ, double ri, double rj, double overlap) {
            const Material& m = dem_.materials.at(dem_.types[typeI].material);
            (void)typeJ;
            const ContactPair pair{ri * rj / (ri + rj), 0.0, m.youngsModulus, m.poissonRatio, m.density,
                                   std::min(ri, rj), 0.0};
            return law.unloadingStiffness(dem_.contact, pair, overlap);
        });
        auto& o = Log::out();
        const BondCounts all = bonds_->counts();
        o << "Bonds (" << dem_.bonds.type << "): " << all.intact << " formed at the contacts of the compact, mean radius "
          << all.meanRadius * 1e6 << " um, mean breaking force " << all.meanBreakingForce << " N\n";
        for (std::size_t k = 0; k < dem_.bonds.pairs.size(); ++k) {
            const auto& pair = dem_.bonds.pairs[k];
            const BondCounts c = bonds_->counts(static_cast<int>(k));
            o << "  " << dem_.types[pair.typeA].name << "-" << dem_.types[pair.typeB].name << ": " << c.intact
              << " bonds, mean radius " << c.meanRadius * 1e6 << " um, mean breaking force " << c.meanBreakingForce
              << " N\n";
        }
        o << std::flush;
    }

    // The intact bonds' loads now, as quantiles of stress / strength per part.
    void logBondLoads(const std::string& when) {
        if (!bonds_) return;
        BondNetwork::LoadNow l = bonds_->loadsNow();
        if (rank_ != 0) return;
        const auto q = [](std::vector<double>& v, double f) {
            if (v.empty()) return 0.0;
            std::sort(v.begin(), v.end());
            return v[std::size_t(f * (v.size() - 1))];
        };
        auto& o = Log::out();
        o << "Bond loads " << when << " (" << l.pull.size() << " intact; stress / strength, median / 90 % / max): pull "
          << q(l.pull, 0.5) << " / " << q(l.pull, 0.9) << " / " << q(l.pull, 1) << ", bending " << q(l.bending, 0.5)
          << " / " << q(l.bending, 0.9) << " / " << q(l.bending, 1) << ", sliding " << q(l.sliding, 0.5) << " / "
          << q(l.sliding, 0.9) << " / " << q(l.sliding, 1) << ", twist " << q(l.twist, 0.5) << " / "
          << q(l.twist, 0.9) << " / " << q(l.twist, 1) << '\n'
          << std::flush;
    }

    long long brokenBonds() {
        if (!bonds_) return 0;
        bonds_->gatherState();
        return bonds_->counts().broken;
    }

    // The compact at the stop, read off its particle surfaces as the ejected tablet will be: the
    // punch gap is smaller by the particles' overlap with the punch faces.
    void measureAtStop() {
        const Particles all = lig_->gather();
        if (rank_ == 0) atStopEnvelope_ = envelopeFromSurfaces(all.x, all.radius, {});
    }

    // The compact in the die once the upper punch came free: the envelope and solid fraction
    // the ejected tablet is compared with.
    void measureInDie() {
        const Particles all = lig_->gather();
        if (rank_ != 0) return;
        inDieEnvelope_ = envelopeFromSurfaces(all.x, all.radius, {});
        inDie_ = dem::solidFraction(all.x, all.radius, {}, inDieEnvelope_);
    }

    double residualFraction() const {
        return summary_.maxDisplacement > 0 ? summary_.residualDisplacement / summary_.maxDisplacement : 0.0;
    }
    double dieArea() const { return pi * p_.dieRadius * p_.dieRadius; }
    double solidFraction(double height) const { return height > 0 ? p_.solidVolume / (dieArea() * height) : 0.0; }

    void setVelocities(double upper, double lower, double feed = 0.0) {
        vUpper_ = upper;
        vLower_ = lower;
        lig_->execute("variable vUpper equal " + num(upper));
        lig_->execute("variable vLower equal " + num(lower));
        lig_->execute("variable vFeed equal " + num(feed));
    }

    // Upper punch from CompactionPlan::upperPark to zUpper0_, feed up by feedShift, in a whole
    // number of steps at no more than travelSpeed; nothing touches a particle.
    void travel() {
        constexpr double travelSpeed = 10.0; // m/s
        const double down = p_.upperPark - zUpper0_;
        const long long steps =
            std::max<long long>(1, std::llround(std::ceil(std::max(down, p_.feedShift) / (travelSpeed * p_.timeStep))));
        const double duration = steps * p_.timeStep;
        setVelocities(-down / duration, 0.0, p_.feedShift / duration);
        // With LIGGGHTS' set-up ("pre yes") in both an uninterrupted and a continued run, so that
        // both go on from forces computed the same way.
        lig_->run(steps, true);
        t_ += duration;
        zUpper_ = zUpper0_;
        setVelocities(0.0, 0.0);
    }

    // One chunk of steps, then the forces; a row of punch.csv.
    // `steps`: 0 for one sample interval.
    Sample advance(Phase phase, bool upperPresent = true, long long steps = 0) {
        if (steps <= 0) steps = chunk_;
        const bool progress = std::chrono::steady_clock::now() - lastProgress_ > std::chrono::seconds(10);
        if (progress) lig_->screenOn(true);
        lig_->run(steps);
        if (progress) lig_->screenOn(false);
        const double dt = steps * p_.timeStep;
        t_ += dt;
        zUpper_ += vUpper_ * dt;
        zLower_ += vLower_ * dt;
        Sample smp;
        smp.time = t_;
        smp.phase = phase;
        smp.displacement = upperPresent ? zUpper0_ - zUpper_ : 0.0;
        // Particles push the upper punch up (+z) and the lower punch down.
        smp.upperForce = upperPresent ? lig_->fixVector("upper", 2) : 0.0;
        smp.lowerForce = -lig_->fixVector("lower", 2);
        // Each half of the die wall takes the radial pressure times its projected area D·h.
        const double top = upperPresent ? std::min(zUpper_, p_.dieDepth) : std::min(bedTop_, p_.dieDepth);
        const double h = std::max(top - std::max(zLower_, 0.0), 1e-12);
        const double fx = lig_->fixVector("dieA", 0) - lig_->fixVector("dieB", 0);
        smp.wallPressure = fx / (2.0 * 2.0 * p_.dieRadius * h);
        smp.upperPressure_MPa = smp.upperForce / dieArea() * 1e-6;
        smp.solidFraction = upperPresent ? solidFraction(zUpper_ - zLower_) : 0.0;
        const long long broken = brokenBonds(); // collective
        if (csv_)
            csv_->row({smp.time, smp.displacement, smp.upperForce, smp.lowerForce, smp.wallPressure,
                       smp.upperPressure_MPa, smp.solidFraction, static_cast<double>(static_cast<int>(phase)),
                       static_cast<double>(broken)});
        if (progress) {
            lastProgress_ = std::chrono::steady_clock::now();
            Log::out() << "  " << phaseName(phase) << ": t = " << t_ << " s, step " << lig_->step() << ", displacement "
                       << smp.displacement * 1e3 << " mm, upper punch force " << smp.upperForce << " N\n"
                       << std::flush;
        }
        return smp;
    }

    // A continued run keeps the rows of punch.csv up to its start and goes on from there.
    void restartCsv(double t) {
        if (rank_ != 0) return;
        std::vector<std::vector<double>> keep;
        std::ifstream in(post_ / "punch.csv");
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line)) {
            std::vector<double> row;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
            if (!row.empty() && row[0] <= t * (1 + 1e-12)) keep.push_back(row);
        }
        in.close();
        csv_ = std::make_unique<io::CsvWriter>(post_ / "punch.csv", columns(), io::CsvWriter::Mode::overwrite);
        for (const auto& r : keep) csv_->row(r);
    }

    void settle() {
        while (true) {
            advance(Phase::pour, false);
            const double vrms = lig_->rmsSpeed();
            if (vrms < s_.settledVelocity) break;
            if (t_ >= s_.pourMaxTime) {
                Log::warning("the bed did not settle within fill.maxTime = " + num(s_.pourMaxTime) +
                             " s (rms particle speed " + num(vrms) +
                             " m/s > fill.settledVelocity): pressing it as it is; raise fill.maxTime");
                break;
            }
        }
    }

    void checkCount(const std::string& stage) {
        if (lig_->particleCount() != p_.particleCount)
            throw Error("after the " + stage + " LIGGGHTS holds " + std::to_string(lig_->particleCount()) + " of " +
                        std::to_string(p_.particleCount) +
                        " particles: some left the die (check the punch clearance and the time step)");
    }

    bool stopReached(const Sample& smp) {
        if (s_.stopType == "force") return smp.upperForce >= s_.stopValue;
        if (s_.stopType == "solidFraction") return smp.solidFraction >= s_.stopValue;
        if (contactDisplacement_ < 0 && smp.upperForce > 0) contactDisplacement_ = smp.displacement;
        return contactDisplacement_ >= 0 && smp.displacement - contactDisplacement_ >= s_.stopValue;
    }

    // Steps of the punch left to a solid fraction or displacement stop (-1: not predictable, a
    // force stop or no contact yet), so that the last sample lands on it to within one step.
    long long stepsToStop() const {
        double travel = -1;
        if (s_.stopType == "solidFraction")
            travel = (zUpper_ - zLower_) - p_.solidVolume / (dieArea() * s_.stopValue);
        else if (s_.stopType == "displacement" && contactDisplacement_ >= 0)
            travel = contactDisplacement_ + s_.stopValue - (zUpper0_ - zUpper_);
        if (travel < 0) return -1;
        return std::max<long long>(1, std::llround(travel / (s_.punchVelocity * p_.timeStep)));
    }

    void press() {
        setVelocities(-s_.punchVelocity, 0.0);
        while (true) {
            const long long left = stepsToStop();
            const bool last = left > 0 && left <= chunk_;
            const Sample smp = advance(Phase::load, true, last ? left : 0);
            loadPressure_.push_back(smp.upperPressure_MPa);
            loadSolidFraction_.push_back(smp.solidFraction);
            record(smp);
            summary_.stopForce = smp.upperForce;
            if (last || stopReached(smp)) break;
            if (zUpper_ - zLower_ < 2.0 * p_.minRadius || smp.solidFraction > 0.99) {
                Log::warning("the punch reached solid fraction " + num(smp.solidFraction) + " before punch.stop (" +
                             s_.stopType + " " + num(s_.stopValue) + "): stopped there; lower punch.stop.value");
                break;
            }
        }
        summary_.minHeight = zUpper_ - zLower_;
        summary_.maxSolidFraction = solidFraction(summary_.minHeight);
    }

    void record(const Sample& smp) {
        summary_.maxForce = std::max(summary_.maxForce, smp.upperForce);
        summary_.maxPressure_MPa = std::max(summary_.maxPressure_MPa, smp.upperPressure_MPa);
        summary_.maxDisplacement = std::max(summary_.maxDisplacement, smp.displacement);
    }

    // The punch still: the rate-dependent part of the force (contact damping, inertia) dies away
    // within a few contact times, then the compact relaxes further as particles rearrange.
    // heldForce is the mean over the second half of the hold.
    void hold() {
        setVelocities(0.0, 0.0);
        const double start = t_, end = t_ + s_.holdTime;
        double sum = 0;
        int n = 0;
        while (t_ < end - 0.5 * chunk_ * p_.timeStep) {
            const Sample smp = advance(Phase::hold);
            record(smp);
            if (smp.time >= 0.5 * (start + end)) {
                sum += smp.upperForce;
                ++n;
            }
        }
        summary_.heldForce = n > 0 ? sum / n : summary_.stopForce;
    }

    void unload() {
        // Until the punch is free of the tablet and one particle diameter above where it freed;
        // sampled finely until free, as the unloading branch of the seed's stiff EEPA (k2/k1 = 40)
        // is short (the compact springs back by a few per cent of the punch travel at most).
        constexpr long long unloadSamplesPerInterval = 20;
        setVelocities(s_.unloadingVelocity, 0.0);
        double freedAt = 0;
        bool free = false;
        while (!free || zUpper_ < freedAt + 2.0 * p_.maxRadius) {
            const Sample smp =
                advance(Phase::unload, true, free ? 0 : std::max<long long>(1, chunk_ / unloadSamplesPerInterval));
            if (!free && smp.upperForce <= 0) {
                free = true;
                freedAt = zUpper_;
                summary_.residualDisplacement = smp.displacement;
                measureInDie();
                logBondLoads("as the upper punch came free");
            }
        }
    }

    void eject() {
        Log::out() << "Eject: lower punch up to " << s_.ejectionVelocity << " m/s at " << s_.ejectionAcceleration
                   << " m/s^2, to the die top\n"
                   << std::flush;
        // Smoothly: speeds up at ejectionAcceleration, slows down at 0.9 g so that the tablet rides on
        // the punch to the die top instead of flying off it.
        constexpr double slowing = 0.9 * gravity;
        double v = 0;
        while (zLower_ < p_.dieDepth) {
            const double left = p_.dieDepth - zLower_, dt = chunk_ * p_.timeStep;
            const double braking = std::sqrt(2.0 * slowing * left);
            v = std::min({s_.ejectionVelocity, v + s_.ejectionAcceleration * dt, braking});
            // At least a micrometre a sample, so that the last stretch ends.
            v = std::max(v, std::min(left / dt, 1e-6 / dt));
            setVelocities(v, v);
            const Sample smp = advance(Phase::eject);
            summary_.ejectionForce = std::max(summary_.ejectionForce, smp.lowerForce);
        }
        // Let the free tablet relax before it is measured.
        setVelocities(0.0, 0.0);
        for (int i = 0; i < 5; ++i) advance(Phase::relax);
    }

    // The ejected tablet at rest for bonds.restTime: each sample every intact bond takes the state
    // it is in as its rest state, so the contacts that still push (unbonded neighbours, broken
    // bonds) unload instead of loading the bonds for good.
    void rest() {
        if (!bonds_ || dem_.bonds.restTime <= 0) return;
        Log::out() << "Rest: " << dem_.bonds.restTime << " s, the bonds creeping to their present state\n" << std::flush;
        const double end = t_ + dem_.bonds.restTime;
        do {
            bonds_->relax(lig_->gatherAll());
            advance(Phase::relax);
        } while (t_ < end - 0.5 * chunk_ * p_.timeStep);
        bonds_->relax(lig_->gatherAll());
        logBondLoads("after the rest");
    }

    // Collective: a complete compaction/<t>/ folder; returns its name.
    std::string writeFolder(const std::string& stage, bool tablet = false) {
        std::unique_ptr<io::TimeFolderWriter> writer;
        std::string path;
        if (rank_ == 0) {
            writer = std::make_unique<io::TimeFolderWriter>(case_.root() / "compaction", t_);
            path = writer->path().string();
        }
        int length = static_cast<int>(path.size());
        MPI_Bcast(&length, 1, MPI_INT, 0, comm_);
        path.resize(length);
        MPI_Bcast(path.data(), length, MPI_CHAR, 0, comm_);
        lig_->execute("write_restart " + (fs::path(path) / "liggghts.restart").string());
        if (bonds_ && !bonds_->bonds().empty()) {
            bonds_->write(fs::path(path) / "bonds.state");
            peakLoads_ = bonds_->peakLoads();
            std::sort(peakLoads_.begin(), peakLoads_.end());
        }
        const Particles all = lig_->gather();
        if (tablet) measureTablet(all);
        if (rank_ != 0) return {};
        const auto z = coordination(all);
        std::vector<double> radius = all.radius, mass = all.mass;
        // Intact bonds per particle (ParaView: colour by it to see where the tablet holds).
        std::vector<std::int32_t> bonded(all.size(), 0);
        if (bonds_) {
            std::map<std::int32_t, std::size_t> byTag;
            for (std::size_t i = 0; i < all.size(); ++i) byTag[all.tag[i]] = i;
            for (const auto& b : bonds_->bonds())
                if (b.intact()) {
                    ++bonded[byTag.at(b.tagI)];
                    ++bonded[byTag.at(b.tagJ)];
                }
        }
        const std::vector<io::PointArray> arrays{{"radius [m]", 1, std::span<const double>(radius)},
                                                 {"mass [kg]", 1, std::span<const double>(mass)},
                                                 {"type [-]", 1, std::span<const std::int32_t>(all.type)},
                                                 {"id [-]", 1, std::span<const std::int32_t>(all.tag)},
                                                 {"velocity [m/s]", 3, std::span<const double>(all.v)},
                                                 {"force [N]", 3, std::span<const double>(all.f)},
                                                 {"coordination [-]", 1, std::span<const std::int32_t>(z)},
                                                 {"bonds [-]", 1, std::span<const std::int32_t>(bonded)}};
        io::writeParticles(writer->path() / "particles.vtp", all.x, arrays);
        writer->addStateFile("liggghts.restart");
        if (bonds_ && !bonds_->bonds().empty()) writer->addStateFile("bonds.state");
        if (tablet) writeTablet(writer->path() / "tablet.yaml", all, z);
        io::TimeInfo info;
        info.time = t_;
        info.step = lig_->step();
        info.dt = p_.timeStep;
        info.application = "compactTablet";
        info.input = input_;
        info.extra["stage"] = stage;
        info.extra["upperPunch"] = zUpper_;
        info.extra["lowerPunch"] = zLower_;
        info.extra["particleHash"] = particleHash(all);
        const std::string name = writer->name();
        const fs::path folder = writer->commit(info);
        // One ParaView collection over the stages; a continued run drops what came after its start.
        auto pvd = io::PvdCollection::loadOrCreate(fs::absolute(case_.root() / "compaction" / "particles.pvd"));
        pvd.dropAfter(t_ - 0.5 * p_.timeStep);
        pvd.add(t_, fs::absolute(folder / "particles.vtp"));
        double totalMass = 0;
        for (double m : all.mass) totalMass += m;
        Log::out() << "Wrote compaction/" << name << " (" << stage << "): " << all.size() << " particles, "
                   << std::setprecision(10) << totalMass << " kg\n"
                   << std::setprecision(6) << std::flush;
        return name;
    }

    // The tablet is what stands on the lower punch; a particle that rolled off lies on the floor.
    void measureTablet(const Particles& all) {
        if (rank_ != 0) return;
        summary_.particleCount = 0;
        summary_.mass = 0;
        onTablet_.assign(all.size(), 0);
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (all.x[3 * i + 2] < zLower_) continue;
            onTablet_[i] = 1;
            ++summary_.particleCount;
            summary_.mass += all.mass[i];
        }
        offTablet_ = static_cast<long long>(all.size()) - summary_.particleCount + lostFromBox_;
        if (offTablet_ > 0)
            Log::warning(std::to_string(offTablet_) + " particles rolled off the ejected tablet: tablet.yaml counts the " +
                         std::to_string(summary_.particleCount) + " on the lower punch");
        // The envelope from the particle surfaces, the solid fraction from the union of the spheres.
        envelope_ = envelopeFromSurfaces(all.x, all.radius, onTablet_);
        solid_ = dem::solidFraction(all.x, all.radius, onTablet_, envelope_);
        summary_.height = envelope_.height;
        diameter_ = 2.0 * envelope_.radius;
        summary_.solidFraction = solid_.honest;
        summary_.elasticRecovery = (summary_.height - atStopEnvelope_.height) / atStopEnvelope_.height;
        // A compact that lost its shape out of the die is a powder heap, whatever held it inside.
        const double widening = diameter_ / (2.0 * p_.dieRadius) - 1.0;
        const double loosening = inDie_.honest > 0 ? 1.0 - solid_.honest / inDie_.honest : 0.0;
        heap_ = widening > maxTabletWidening || loosening > maxTabletLoosening;
        if (heap_) {
            std::ostringstream m;
            m << "the ejected compact is a powder heap, not a tablet: " << 100 * widening
              << " % wider than the die (a tablet: under " << 100 * maxTabletWidening << " %), solid fraction "
              << solid_.honest << " against " << inDie_.honest << " in the die (a tablet keeps it within "
              << 100 * maxTabletLoosening << " %)"
              << (bonds_ ? ": its bonds do not hold it (raise bonds.pairs tensileStrength, or press harder)"
                         : ": nothing holds it (dem.yaml bonds: {type: parallel})");
            Log::warning(m.str());
        }
    }

    void writeBonds(YAML::Emitter& e) const {
        e << YAML::Key << "bonds" << YAML::Value << YAML::BeginMap << YAML::Key << "model" << YAML::Value
          << dem_.bonds.type;
        if (bonds_) {
            const BondCounts all = bonds_->counts();
            e << YAML::Key << "file" << YAML::Value << "bonds.state" << YAML::Key << "intact" << YAML::Value
              << all.intact << YAML::Key << "broken" << YAML::Value << all.broken
              << YAML::Comment("since they formed at the end of the hold") << YAML::Key << "restTime"
              << YAML::Value << dem_.bonds.restTime << YAML::Comment("s after ejection") << YAML::Key << "brokenBy"
              << YAML::Value
              << YAML::Flow << YAML::BeginMap << YAML::Key << "pull" << YAML::Value << all.brokenBy[1] << YAML::Key
              << "bending" << YAML::Value << all.brokenBy[2] << YAML::Key << "sliding" << YAML::Value
              << all.brokenBy[3] << YAML::Key << "twist" << YAML::Value << all.brokenBy[4] << YAML::EndMap;
            const auto quantile = [&](double q) {
                return peakLoads_.empty() ? 0.0 : peakLoads_[std::size_t(q * (peakLoads_.size() - 1))];
            };
            e << YAML::Key << "peakLoad" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "median"
              << YAML::Value << quantile(0.5) << YAML::Key << "p90" << YAML::Value << quantile(0.9) << YAML::Key
              << "p99" << YAML::Value << quantile(0.99) << YAML::Key << "max" << YAML::Value << quantile(1.0)
              << YAML::EndMap << YAML::Comment("largest stress / strength each bond carried (1: broke)") << YAML::Key << "meanRadius"
              << YAML::Value << all.meanRadius << YAML::Comment("m, intact bonds") << YAML::Key
              << "meanBreakingForce" << YAML::Value << all.meanBreakingForce
              << YAML::Comment("N, dry tensile strength x area, intact bonds") << YAML::Key << "pairs" << YAML::Value
              << YAML::BeginSeq;
            for (std::size_t k = 0; k < dem_.bonds.pairs.size(); ++k) {
                const auto& pair = dem_.bonds.pairs[k];
                const BondCounts c = bonds_->counts(static_cast<int>(k));
                e << YAML::BeginMap << YAML::Key << "types" << YAML::Value << YAML::Flow << YAML::BeginSeq
                  << dem_.types[pair.typeA].name << dem_.types[pair.typeB].name << YAML::EndSeq << YAML::Key
                  << "intact" << YAML::Value << c.intact << YAML::Key << "broken" << YAML::Value << c.broken
                  << YAML::Key << "meanRadius" << YAML::Value << c.meanRadius << YAML::Key << "meanBreakingForce"
                  << YAML::Value << c.meanBreakingForce << YAML::EndMap;
            }
            e << YAML::EndSeq;
        }
        e << YAML::EndMap;
    }

    void writeTablet(const fs::path& file, const Particles& all, const std::vector<std::int32_t>& z) {
        double zsum = 0;
        for (std::size_t i = 0; i < z.size(); ++i)
            if (onTablet_[i]) zsum += z[i];
        summary_.meanCoordination = summary_.particleCount ? zsum / summary_.particleCount : 0.0;
        YAML::Emitter e;
        e << YAML::BeginMap;
        e << YAML::Key << "format" << YAML::Value << 1;
        e << YAML::Key << "particleCount" << YAML::Value << summary_.particleCount;
        e << YAML::Key << "totalMass" << YAML::Value << summary_.mass << YAML::Comment("kg");
        e << YAML::Key << "particlesOffTablet" << YAML::Value << offTablet_
          << YAML::Comment("rolled off at ejection (or flew out of the box)");
        e << YAML::Key << "particlesLostFromBox" << YAML::Value << lostFromBox_;
        e << YAML::Key << "types" << YAML::Value << YAML::BeginSeq;
        double apiMass = 0;
        for (std::size_t t = 0; t < dem_.types.size(); ++t) {
            long long n = 0;
            double m = 0;
            for (std::size_t i = 0; i < all.size(); ++i)
                if (onTablet_[i] && all.type[i] == static_cast<int>(t + 1)) {
                    ++n;
                    m += all.mass[i];
                }
            if (dem_.types[t].role == "api") apiMass += m;
            e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << dem_.types[t].name << YAML::Key
              << "liggghtsType" << YAML::Value << t + 1 << YAML::Key << "role" << YAML::Value << dem_.types[t].role
              << YAML::Key << "material" << YAML::Value << dem_.types[t].material << YAML::Key << "count" << YAML::Value
              << n << YAML::Key << "mass" << YAML::Value << m << YAML::EndMap;
        }
        e << YAML::EndSeq;
        e << YAML::Key << "apiMass" << YAML::Value << apiMass << YAML::Comment("kg, the label claim");
        e << YAML::Key << "height" << YAML::Value << summary_.height << YAML::Comment("m, after ejection");
        e << YAML::Key << "form" << YAML::Value << (heap_ ? "powderHeap" : "tablet")
          << YAML::Comment("powderHeap: out of the die it widened by more than 10 % or loosened by more than 15 %");
        e << YAML::Key << "diameter" << YAML::Value << diameter_
          << YAML::Comment("m, of the envelope read off the particle surfaces (median over the rim)");
        e << YAML::Key << "envelope" << YAML::Value << YAML::BeginMap << YAML::Key << "radius" << YAML::Value
          << envelope_.radius << YAML::Key << "bottom" << YAML::Value << envelope_.bottom << YAML::Key << "top"
          << YAML::Value << envelope_.top << YAML::EndMap;
        e << YAML::Key << "solidFraction" << YAML::Value << summary_.solidFraction
          << YAML::Comment("union of the spheres (overlaps once) inside the envelope / envelope volume");
        e << YAML::Key << "nominalSolidFraction" << YAML::Value << solid_.nominal
          << YAML::Comment("sum of the sphere volumes / envelope volume (overlaps counted twice)");
        e << YAML::Key << "solidFractionInDie" << YAML::Value << inDie_.honest
          << YAML::Comment("the same in the die once the upper punch came free");
        e << YAML::Key << "diameterInDie" << YAML::Value << 2.0 * inDieEnvelope_.radius << YAML::Comment("m");
        e << YAML::Key << "dieDiameter" << YAML::Value << 2.0 * p_.dieRadius << YAML::Comment("m");
        e << YAML::Key << "heightInDie" << YAML::Value << inDieEnvelope_.height << YAML::Comment("m");
        writeBonds(e);
        e << YAML::Key << "pouredSolidFraction" << YAML::Value << solidFraction(bedTop_)
          << YAML::Comment("of the bed before pressing, to its highest particle");
        e << YAML::Key << "solidFractionAtMaximumForce" << YAML::Value << summary_.maxSolidFraction
          << YAML::Comment("at the stop: the punch's lowest point");
        e << YAML::Key << "meanCoordination" << YAML::Value << summary_.meanCoordination;
        e << YAML::Key << "maximumPunchForce" << YAML::Value << summary_.maxForce << YAML::Comment("N");
        e << YAML::Key << "maximumPunchPressure" << YAML::Value << summary_.maxPressure_MPa << YAML::Comment("MPa");
        e << YAML::Key << "punchForceAtStop" << YAML::Value << summary_.stopForce
          << YAML::Comment("N, at the end of loading (contact damping included)");
        e << YAML::Key << "heldPunchForce" << YAML::Value << summary_.heldForce
          << YAML::Comment("N, mean over the second half of the hold at the stop");
        e << YAML::Key << "residualDisplacement" << YAML::Value << summary_.residualDisplacement
          << YAML::Comment("m, where the unloading punch came free");
        e << YAML::Key << "maximumDisplacement" << YAML::Value << summary_.maxDisplacement << YAML::Comment("m");
        e << YAML::Key << "residualDisplacementFraction" << YAML::Value << residualFraction()
          << YAML::Comment("residual / maximum displacement (plastic part of the punch travel)");
        e << YAML::Key << "elasticRecovery" << YAML::Value << summary_.elasticRecovery
          << YAML::Comment("axial: (envelope height ejected - at the stop) / at the stop");
        e << YAML::Key << "heightAtStop" << YAML::Value << atStopEnvelope_.height
          << YAML::Comment("m, envelope of the particle surfaces at the punch's lowest point");
        e << YAML::Key << "elasticRecoveryFromPunchGap" << YAML::Value
          << (summary_.height - summary_.minHeight) / summary_.minHeight
          << YAML::Comment("(envelope height ejected - punch gap at the stop) / punch gap: counts the particles' "
                           "overlap with the punch faces as recovery");
        e << YAML::Key << "ejectionForce" << YAML::Value << summary_.ejectionForce
          << YAML::Comment("N, maximum on the lower punch");
        e << YAML::Key << "lowerPunch" << YAML::Value << zLower_ << YAML::Comment("m, the tablet stands on it");
        e << YAML::Key << "contactModel" << YAML::Value << dem_.contact.type;
        e << YAML::Key << "timeStep" << YAML::Value << p_.timeStep << YAML::Comment("s");
        e << YAML::Key << "restart" << YAML::Value << "liggghts.restart";
        e << YAML::Key << "input" << YAML::Value << "../liggghts/in.compaction";
        e << YAML::EndMap;
        std::ofstream(file) << e.c_str() << '\n';
    }

    void postProcess() {
        auto& o = Log::out();
        try {
            const HeckelFit fit = fitHeckel(loadPressure_, loadSolidFraction_);
            {
                io::CsvWriter h(post_ / "heckel.csv", {"punch pressure [MPa]", "ln(1/(1-D)) [-]"},
                                io::CsvWriter::Mode::overwrite);
                for (std::size_t i = 0; i < loadPressure_.size(); ++i)
                    if (loadPressure_[i] > 0 && loadSolidFraction_[i] < 1)
                        h.row({loadPressure_[i], std::log(1.0 / (1.0 - loadSolidFraction_[i]))});
            }
            YAML::Emitter e;
            e << YAML::BeginMap << YAML::Key << "format" << YAML::Value << 1 << YAML::Key << "yieldPressure"
              << YAML::Value << fit.yieldPressure << YAML::Comment("MPa, 1/slope") << YAML::Key << "slope"
              << YAML::Value << fit.slope << YAML::Comment("1/MPa") << YAML::Key << "intercept" << YAML::Value
              << fit.intercept << YAML::Key << "r2" << YAML::Value << fit.r2 << YAML::Key << "pressureRange"
              << YAML::Value << YAML::Flow << YAML::BeginSeq << fit.pressureLow << fit.pressureHigh << YAML::EndSeq
              << YAML::Comment("MPa") << YAML::Key << "points" << YAML::Value << fit.points << YAML::Key << "rule"
              << YAML::Value << heckelRule() << YAML::EndMap;
            std::ofstream(post_ / "heckel.yaml") << e.c_str() << '\n';
            o << "Heckel: yield pressure " << fit.yieldPressure << " MPa (R^2 = " << fit.r2 << ") fitted over "
              << fit.pressureLow << " - " << fit.pressureHigh << " MPa, " << fit.points
              << " points; rule: " << heckelRule() << '\n';
            plot(fit);
        } catch (const Error& e) {
            Log::warning(std::string("no Heckel fit: ") + e.what());
            plot(std::nullopt);
        }
    }

    void plot(const std::optional<HeckelFit>& fit) {
        std::ofstream gp(post_ / "plot.gp");
        gp << "set terminal pngcairo size 900,600 noenhanced\nset datafile separator ','\nset key top left\nset grid\n"
           << "set output 'force-displacement.png'\nset xlabel 'upper punch displacement [mm]'\nset ylabel 'upper "
              "punch force [N]'\n"
           << "set title 'compaction: loading, hold, unloading'\nset xrange [0:" << 1.1e3 * summary_.maxDisplacement
           << "]\n"
           << "set arrow from " << 1e3 * summary_.residualDisplacement << ", graph 0.25 to "
           << 1e3 * summary_.residualDisplacement << ", graph 0 lw 1\nset label sprintf('residual %.3f mm = %.1f %% of "
           << "the maximum', " << 1e3 * summary_.residualDisplacement << ", " << 100 * residualFraction() << ") at "
           << 1e3 * summary_.residualDisplacement << ", graph 0.28 right\n"
           << "plot 'punch.csv' skip 1 using ($2*1e3):($8==1?$3:1/0) with lines lw 2 title 'loading', \\\n"
           << "     '' skip 1 using ($2*1e3):($8==2?$3:1/0) with lines lw 2 title 'hold', \\\n"
           << "     '' skip 1 using ($2*1e3):($8==3?$3:1/0) with lines lw 2 title 'unloading'\n";
        if (fit)
            gp << "unset arrow\nunset label\nset output 'heckel.png'\nset xlabel 'punch pressure [MPa]'\nset ylabel "
                  "'ln(1/(1-D))'\nset title "
                  "'Heckel plot, yield pressure "
               << fit->yieldPressure
               << " MPa'\nplot 'heckel.csv' skip 1 using 1:2 with points pt 7 ps 0.5 title 'loading', " << fit->slope
               << "*x+" << fit->intercept << " with lines lw 2 title sprintf('fit over %g-%g MPa', " << fit->pressureLow
               << ", " << fit->pressureHigh << ")\n";
        gp.close();
        const std::string cmd = "cd '" + post_.string() + "' && gnuplot plot.gp > gnuplot.log 2>&1";
        if (std::system(cmd.c_str()) != 0)
            Log::warning("gnuplot failed or is missing (apt-get install gnuplot-nox): no PNG plots; see " +
                         (post_ / "gnuplot.log").string());
        else
            Log::out() << "Plots: " << (post_ / "force-displacement.png").string() << (fit ? ", heckel.png" : "")
                       << '\n';
    }

    const Case& case_;
    MPI_Comm comm_;
    const DemSettings& dem_;
    const CompressionSettings& s_;
    const CompactionPlan& p_;
    int rank_ = 0;
    fs::path work_, post_;
    long long chunk_ = 1;
    Liggghts* lig_ = nullptr;
    std::unique_ptr<io::CsvWriter> csv_;
    // A compact out of the die that widens or loosens more than this is a powder heap.
    static constexpr double maxTabletWidening = 0.10, maxTabletLoosening = 0.15;
    std::unique_ptr<BondNetwork> bonds_;
    TabletEnvelope atStopEnvelope_, inDieEnvelope_, envelope_;
    SolidFraction inDie_, solid_;
    bool heap_ = false;
    std::vector<double> peakLoads_; // sorted, of every bond (BondNetwork::peakLoads)
    double t_ = 0, zUpper_ = 0, zUpper0_ = 0, zLower_ = 0, vUpper_ = 0, vLower_ = 0, bedTop_ = 0, diameter_ = 0;
    double contactDisplacement_ = -1;
    std::string input_ = "none";
    std::vector<char> onTablet_;
    long long offTablet_ = 0, lostFromBox_ = 0;
    std::vector<double> loadPressure_, loadSolidFraction_;
    CompactionSummary summary_;
    std::chrono::steady_clock::time_point lastProgress_;
};

} // namespace

CompactionSummary runCompaction(const Case& c, MPI_Comm comm, const DemSettings& dem, const CompressionSettings& s,
                                const CompactionPlan& p) {
    return CompactionRunner(c, comm, dem, s, p).run();
}

} // namespace tabletsim::dem
