#pragma once
// LIGGGHTS in-process (DESIGN.md §5): one LAMMPS_NS::LAMMPS on the program's communicator,
// owned here and deleted with this object. Every command handed over is kept, so the input
// that ran can be saved with the run. LIGGGHTS' own errors end the process (exit or
// MPI_Abort): what can be predicted is validated before a command gets here.
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace tabletsim::dem {

// Every particle, on rank 0 after gather(), ordered by LIGGGHTS tag.
struct Particles {
    std::vector<std::int32_t> tag, type;
    std::vector<double> x, v, f, omega; // 3 per particle (omega: angular velocity, rad/s)
    std::vector<double> radius, mass;
    std::size_t size() const { return radius.size(); }
};

// The particle state a restart must reproduce exactly (tags, positions, velocities, radii), as
// 16 hex digits: written into time.yaml, compared after read_restart.
std::string particleHash(const Particles& p);

class Liggghts {
public:
    // `logFile`: LIGGGHTS' log (thermo included). Screen output goes to stdout (our log) on
    // rank 0 while screenOn(), nowhere otherwise.
    Liggghts(MPI_Comm comm, const std::filesystem::path& logFile);
    ~Liggghts();
    Liggghts(const Liggghts&) = delete;
    Liggghts& operator=(const Liggghts&) = delete;

    void command(const std::string& line);
    // A command that is not part of the saved set-up (write_restart, velocity changes).
    void execute(const std::string& line);
    void commands(const std::vector<std::string>& lines);
    // Runs `steps` steps; the first run (or `setup`) does LIGGGHTS' full set-up ("pre yes").
    void run(long long steps, bool setup = false);
    // LIGGGHTS' screen on stdout during runs (its thermo lines, warnings) or silenced for the
    // chunked runs; commands always print.
    void screenOn(bool on);

    // A global vector element of a fix, e.g. the force on a mesh (fix mesh/surface/stress).
    double fixVector(const std::string& fixId, int index) const;
    long long particleCount() const;
    long long step() const;
    // Collective; the result is complete on rank 0 only (other ranks get their own particles).
    Particles gather() const;
    // Collective; every rank gets every particle, ordered by tag.
    Particles gatherAll() const;
    // Collective reductions over the local particles.
    double maxSpeed() const;
    double rmsSpeed() const;
    double maxTop() const; // highest z + r (m)
    // Particles whose centre lies farther than `radius` from the z axis.
    long long countOutside(double radius) const;

    // The input that ran, one command a line, with the header comment.
    std::string script() const;
    LAMMPS_NS::LAMMPS& lammps() { return *lmp_; }

private:
    struct Deleter {
        void operator()(LAMMPS_NS::LAMMPS* p) const;
    };
    MPI_Comm comm_;
    std::unique_ptr<LAMMPS_NS::LAMMPS, Deleter> lmp_;
    std::vector<std::string> script_;
    std::FILE* screen_ = nullptr; // LIGGGHTS' screen while on (rank 0: stdout)
    bool setUp_ = false;
    bool quietRuns_ = false;
};

} // namespace tabletsim::dem
