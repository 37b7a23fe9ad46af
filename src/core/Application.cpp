#include "Application.h"

#include "Error.h"
#include "Log.h"
#include "tabletsim/BuildInfo.h"

#include <mpi.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>

namespace tabletsim {

namespace {

const std::vector<Option>& commonOptions() {
    static const std::vector<Option> common{
        {"case", "DIR", "case directory (default: the current directory)"},
        {"dry-run", "", "read and check the case, print the plan, compute nothing"},
        {"parallel", "", "run in parallel (under mpirun; ranks from system/decompose.yaml)"},
        {"help", "", "print this usage and exit"},
    };
    return common;
}

int worldSizeFromLauncher() {
    for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
        if (const char* v = std::getenv(var)) return std::atoi(v);
    return 1;
}

} // namespace

Application::Application(int argc, char** argv, ApplicationSpec spec) : spec_(std::move(spec)) {
    for (int i = 0; i < argc; ++i) commandLine_.emplace_back(argv[i]);
    std::vector<Option> all = commonOptions();
    all.insert(all.end(), spec_.options.begin(), spec_.options.end());
    const auto find = [&](const std::string& name) -> const Option* {
        for (const auto& o : all)
            if (o.name == name) return &o;
        return nullptr;
    };
    const auto validList = [&] {
        std::string s;
        for (const auto& o : all) s += (s.empty() ? "-" : ", -") + o.name;
        return s;
    };
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')) {
            std::string name = a.substr(1);
            if (name == "-help") name = "help";
            if (name.size() > 1 && name[0] == '-')
                throw InputError("option '" + a + "': options take one dash (-" + name.substr(1) + ")");
            const Option* o = find(name);
            if (!o) throw InputError("unknown option '" + a + "'; valid options: " + validList());
            std::string value;
            if (!o->argument.empty()) {
                if (i + 1 >= argc) throw InputError("option -" + name + " needs a value (" + o->argument + ")");
                value = argv[++i];
            }
            given_[name] = value;
        } else {
            if (spec_.positional.empty())
                throw InputError("unexpected argument '" + a + "'; valid options: " + validList());
            positional_.push_back(a);
        }
    }
    help_ = has("help");
    if (help_) return;

    const int launched = worldSizeFromLauncher();
    if (launched > 1 && !parallel())
        throw InputError("started by mpirun with " + std::to_string(launched) +
                         " ranks but without -parallel: add -parallel (or run without mpirun)");
    if (parallel() || spec_.needsMpi) {
        int provided = 0;
        MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
        mpi_ = true;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
        Log::setRank(rank_);
    }
    case_ = std::make_unique<Case>(has("case") ? value("case") : ".");
}

Application::~Application() {
    if (mpi_) {
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (!finalized) MPI_Finalize();
    }
}

std::string Application::value(const std::string& option) const {
    auto it = given_.find(option);
    return it == given_.end() ? std::string() : it->second;
}

std::optional<double> Application::number(const std::string& option) const {
    if (!has(option)) return std::nullopt;
    const std::string v = value(option);
    try {
        std::size_t used = 0;
        const double d = std::stod(v, &used);
        if (used == v.size()) return d;
    } catch (const std::exception&) {
    }
    throw InputError("option -" + option + ": expected a number, got '" + v + "'");
}

void Application::printUsage() const {
    std::cout << "Usage: " << spec_.name << " [OPTIONS]" << (spec_.positional.empty() ? "" : " " + spec_.positional)
              << "\n\n"
              << spec_.description << "\n\nOptions:\n";
    std::vector<Option> all = spec_.options;
    all.insert(all.end(), commonOptions().begin(), commonOptions().end());
    for (const auto& o : all) {
        const std::string left = "-" + o.name + (o.argument.empty() ? "" : " " + o.argument);
        std::cout << "  " << std::left << std::setw(22) << left << o.help << '\n';
    }
    std::cout << "\ntabletsim " << TABLETSIM_VERSION << '\n';
}

int runApplication(int argc, char** argv, const ApplicationSpec& spec, const std::function<void(Application&)>& body) {
    // Line-buffered before any output: LIGGGHTS' errors print and then MPI_Abort without a
    // flush, so a block-buffered log (stdout into log.<app>) would lose the message that says why.
    std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
    std::unique_ptr<Application> app;
    try {
        app = std::make_unique<Application>(argc, argv, spec);
        if (app->helpRequested()) {
            app->printUsage();
            return 0;
        }
        if (spec.banner) {
            std::string casePath = std::filesystem::absolute(app->runCase().root()).lexically_normal().string();
            if (casePath.size() > 1 && casePath.back() == '/') casePath.pop_back();
            const BannerInfo info{spec.name, {argv, argv + argc}, casePath, app->ranks()};
            printBanner(info);
        }
        body(*app);
        Log::end();
        return 0;
    } catch (const Error& e) {
        std::cout << std::flush;
        std::cerr << "\n--> " << spec.name << ": " << e.what() << "\n" << std::flush;
        if (app && app->ranks() > 1) MPI_Abort(MPI_COMM_WORLD, 1);
        return 1;
    }
}

} // namespace tabletsim
