#include "Log.h"

#include "tabletsim/BuildInfo.h"
#include "tabletsim/GitRevision.h"

#include <mpi.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <streambuf>

namespace tabletsim {

namespace {
int rank_ = 0;
int warnings_ = 0;
const auto start = std::chrono::steady_clock::now();
const std::clock_t cpuStart = std::clock();

class NullBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return c; }
};
NullBuffer nullBuffer;
std::ostream nullStream(&nullBuffer);

std::string mpiVersion() {
    char v[MPI_MAX_LIBRARY_VERSION_STRING];
    int n = 0;
    MPI_Get_library_version(v, &n);
    std::string s(v, static_cast<std::size_t>(n));
    if (auto p = s.find(','); p != std::string::npos) s.resize(p); // "Open MPI v4.1.4"
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}
} // namespace

void Log::setRank(int rank) {
    rank_ = rank;
}
bool Log::master() {
    return rank_ == 0;
}
std::ostream& Log::out() {
    return rank_ == 0 ? std::cout : nullStream;
}

void Log::info(const std::string& line) {
    out() << line << '\n' << std::flush;
}

void Log::warning(const std::string& what) {
    ++warnings_;
    out() << "--> Warning: " << what << '\n' << std::flush;
}

int Log::warnings() {
    return warnings_;
}

void Log::end() {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << "ExecutionTime = " << cpu << " s  ClockTime = " << wall << " s";
    if (warnings_ > 0) s << "  (" << warnings_ << " warning" << (warnings_ > 1 ? "s" : "") << ")";
    out() << '\n' << s.str() << "\n\nEnd\n" << std::flush;
}

void printBanner(const BannerInfo& info) {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
    std::string cmd;
    for (const auto& a : info.commandLine) cmd += (cmd.empty() ? "" : " ") + a;

    auto& o = Log::out();
    o << "/*---------------------------------------------------------------------------*\\\n"
      << "  tabletsim: virtual USP dissolution tester (LBM + DEM)\n"
      << "\\*---------------------------------------------------------------------------*/\n";
    const auto row = [&](const char* key, const std::string& value) {
        o << std::left << std::setw(14) << key << ": " << value << '\n';
    };
    row("Application", info.application);
    row("Version", std::string(TABLETSIM_VERSION) + " (git " + TABLETSIM_GIT_REVISION + ")");
    row("Command", cmd);
    row("Date", date);
    row("Host", host);
    row("Ranks", std::to_string(info.ranks));
    row("Case", info.casePath);
    row("Libraries", std::string("LIGGGHTS ") + TABLETSIM_LIGGGHTS_VERSION + ", VTK " + TABLETSIM_VTK_VERSION +
                         ", yaml-cpp " + TABLETSIM_YAMLCPP_VERSION + ", " + mpiVersion());
    o << "\n" << std::flush;
}

std::string formatClock(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
    const long long s = std::llround(seconds);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

Progress::Progress(double endTime, double cellsPerStep, double interval)
    : endTime_(endTime), cellsPerStep_(cellsPerStep), interval_(interval), start_(Clock::now()), last_(start_) {}

bool Progress::update(double simTime, long long step) {
    if (startSim_ < 0) {
        startSim_ = simTime;
        startStep_ = lastStep_ = step;
    }
    // Reading the clock costs ~20 ns; solver steps cost far more, so read it every call.
    ++calls_;
    const auto now = Clock::now();
    const double sinceLast = std::chrono::duration<double>(now - last_).count();
    if (sinceLast < interval_) return false;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double stepsPerSecond = double(step - lastStep_) / sinceLast;
    const double done = endTime_ > startSim_ ? (simTime - startSim_) / (endTime_ - startSim_) : 1.0;
    const double eta = done > 0 ? elapsed * (1.0 - done) / done : NAN;
    std::ostringstream s;
    s << "Time = " << std::setprecision(6) << simTime << " s  step " << step << "  " << std::fixed
      << std::setprecision(1) << 100.0 * simTime / endTime_ << " %  " << std::setprecision(1) << stepsPerSecond
      << " steps/s";
    if (cellsPerStep_ > 0) s << "  " << std::setprecision(1) << stepsPerSecond * cellsPerStep_ * 1e-6 << " MLUPS";
    s << "  ETA " << formatClock(eta);
    Log::info(s.str());
    last_ = now;
    lastStep_ = step;
    return true;
}

} // namespace tabletsim
