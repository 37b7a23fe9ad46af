#include "Case.h"

#include "Error.h"
#include "tabletsim/BuildInfo.h"

#include <cstdlib>
#include <system_error>

namespace tabletsim {

namespace fs = std::filesystem;

namespace {
bool isInstall(const fs::path& dir) {
    return fs::exists(dir / "etc" / "RunFunctions");
}
} // namespace

fs::path installDir() {
    if (const char* env = std::getenv("TABLETSIM_DIR"); env && *env && isInstall(env)) return fs::path(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) // <install>/build/bin/<app>
        for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
            if (isInstall(p)) return p;
    if (isInstall(TABLETSIM_SOURCE_DIR)) return fs::path(TABLETSIM_SOURCE_DIR);
    throw Error("cannot find the tabletsim installation (its etc/ folder): source etc/bashrc or set TABLETSIM_DIR");
}

fs::path etcDir() {
    return installDir() / "etc";
}

Case::Case(fs::path root) : root_(std::move(root)) {
    if (!fs::is_directory(root_)) throw InputError("case directory '" + root_.string() + "' does not exist");
}

fs::path Case::system(const std::string& name) const {
    return root_ / "system" / (name + ".yaml");
}
fs::path Case::defaults(const std::string& name) const {
    return etcDir() / (name + ".yaml");
}
fs::path Case::constant(const std::string& relative) const {
    return root_ / "constant" / relative;
}
fs::path Case::postProcessing(const std::string& tool) const {
    return root_ / "postProcessing" / tool;
}

bool Case::hasDictionary(const std::string& name) const {
    return fs::exists(system(name));
}

Dict Case::dictionary(const std::string& name) const {
    const fs::path def = defaults(name);
    if (!fs::exists(def)) throw Error("no defaults for dictionary '" + name + "' in " + etcDir().string());
    if (!hasDictionary(name)) return Dict::defaultsOnly(def);
    return Dict::read(system(name).lexically_normal(), def);
}

const std::vector<std::string>& Case::dictionaryNames() {
    static const std::vector<std::string> names{"geometry",    "control",     "fluid",    "dem",
                                                "compression", "dissolution", "decompose"};
    return names;
}

} // namespace tabletsim
