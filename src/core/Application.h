#pragma once
// The frame every executable shares: one-dash options (-case, -dry-run, -parallel, -help and
// the application's own), MPI when running in parallel, the banner, errors as messages, `End`.
#include "Case.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tabletsim {

struct Option {
    std::string name;     // without the dash
    std::string argument; // empty: a switch; else the value's name for -help, e.g. "TIME"
    std::string help;
};

struct ApplicationSpec {
    std::string name;
    std::string description;
    std::vector<Option> options{}; // beyond the common ones
    std::string positional{};      // e.g. "REF.csv TEST.csv..."; empty: none accepted
    bool needsMpi = false;         // LIGGGHTS and the solvers need a communicator
    bool banner = true;
};

class Application {
public:
    Application(int argc, char** argv, ApplicationSpec spec);
    ~Application();
    Application(const Application&) = delete;
    Application& operator=(const Application&) = delete;

    const Case& runCase() const { return *case_; }
    bool dryRun() const { return has("dry-run"); }
    bool parallel() const { return has("parallel"); }
    bool has(const std::string& option) const { return given_.count(option) > 0; }
    std::string value(const std::string& option) const;
    std::optional<double> number(const std::string& option) const;
    const std::vector<std::string>& positional() const { return positional_; }
    int rank() const { return rank_; }
    int ranks() const { return size_; }
    bool helpRequested() const { return help_; }
    void printUsage() const;

private:
    ApplicationSpec spec_;
    std::map<std::string, std::string> given_;
    std::vector<std::string> positional_;
    std::vector<std::string> commandLine_;
    std::unique_ptr<Case> case_;
    bool help_ = false;
    bool mpi_ = false;
    int rank_ = 0, size_ = 1;
};

// Runs `body` inside the frame: parses options, prints the banner, turns an Error into a
// message on stderr and exit status 1, ends a good run with `End`.
int runApplication(int argc, char** argv, const ApplicationSpec& spec, const std::function<void(Application&)>& body);

} // namespace tabletsim
