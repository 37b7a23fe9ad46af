#pragma once
// What a run tells the user, OpenFOAM style: a banner, progress lines at a fixed wall-clock
// interval, warnings that name the parameter to change, and `End` as the last line. Only
// rank 0 writes; Allrun scripts send stdout to log.<application>.
#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

namespace tabletsim {

class Log {
public:
    static void setRank(int rank);
    static bool master();
    static std::ostream& out(); // rank 0: stdout; others: discarded
    static void info(const std::string& line);
    static void warning(const std::string& what); // "--> Warning: ..."; counted
    static int warnings();
    static void end(); // ExecutionTime line, then "End"
};

struct BannerInfo {
    std::string application;
    std::vector<std::string> commandLine;
    std::string casePath;
    int ranks = 1;
};
void printBanner(const BannerInfo& info);

// "2.5 s", "00:01:23" style durations for ETA and clock time.
std::string formatClock(double seconds);

// Progress of a time loop: call update() every step (cheap: it reads the clock every few
// calls); a line is printed every `interval` seconds of wall time, the first within it.
class Progress {
public:
    Progress(double endTime, double cellsPerStep = 0.0, double interval = 10.0);
    // Returns true when a line was printed.
    bool update(double simTime, long long step);
    void setInterval(double seconds) { interval_ = seconds; }

private:
    using Clock = std::chrono::steady_clock;
    double endTime_, cellsPerStep_, interval_;
    Clock::time_point start_, last_;
    double startSim_ = -1.0;
    long long startStep_ = 0, lastStep_ = 0;
    long long calls_ = 0;
};

} // namespace tabletsim
