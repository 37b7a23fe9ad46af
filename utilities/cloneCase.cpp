// cloneCase: OpenFOAM's foamCloneCase with dictionary overrides. Copies a case's input (system/,
// constant/, Allrun, Allclean, anything that is not output) to a new directory, optionally with
// its time folders, and sets dictionary keys on the way: `cloneCase base dx05 fluid.resolution.dx=5e-4`.
// Every override is checked against the case's dictionary and the defaults in etc/ before
// anything is written; the clone is built in <DST>.cloneCase.tmp and renamed to DST when
// complete, so a failed or killed clone leaves no half-made DST.
#include "core/Application.h"
#include "core/Case.h"
#include "core/Dict.h"
#include "core/Error.h"
#include "core/Log.h"
#include "core/TimeName.h"
#include "io/AtomicFile.h"
#include "tabletsim/BuildInfo.h"
#include "tabletsim/GitRevision.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

using namespace tabletsim;
namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "(none)" : out;
}

// A node as one line, as it would be written in flow style: 1.0e-3, [1, 2], {type: bgk}.
std::string flowText(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "~";
    YAML::Node flow = YAML::Clone(n); // a node keeps the style it was read with: force flow
    flow.SetStyle(YAML::EmitterStyle::Flow);
    YAML::Emitter e;
    e << flow;
    return e.c_str();
}

std::string kindName(const YAML::Node& n) {
    if (n.IsMap()) return "a dictionary";
    if (n.IsSequence()) return "a list";
    return "a value";
}

// Not there: an undefined node (a default-constructed YAML::Node is a defined null).
YAML::Node absent() {
    return YAML::Node(YAML::NodeType::Undefined);
}

// yaml-cpp's Node::operator= assigns through to the node it refers to: rebind with reset().
YAML::Node child(const YAML::Node& parent, const std::string& key) {
    YAML::Node out = absent();
    const YAML::Node& p = parent;
    if (p.IsDefined() && p.IsMap() && p[key]) out.reset(p[key]);
    return out;
}
YAML::Node child(const YAML::Node& parent, std::size_t index) {
    YAML::Node out = absent();
    if (parent.IsDefined() && parent.IsSequence() && index < parent.size()) out.reset(parent[index]);
    return out;
}

std::optional<std::size_t> parseIndex(const std::string& s) {
    if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    return static_cast<std::size_t>(std::stoul(s));
}

// One dictionary of the clone: the source's system/<name>.yaml (or a new one) over etc/<name>.yaml.
struct Dictionary {
    std::string name;
    fs::path sourceFile; // SRC/system/<name>.yaml
    fs::path defaultsFile;
    bool created = false; // the source has none: written with format: 1 and the overrides
    YAML::Node user;
    YAML::Node defaults = absent(); // without an etc/ file
    std::vector<std::string> changes;
};

struct Override {
    std::string argument; // as given
    std::string dictionary;
    std::vector<std::string> keys;
    YAML::Node value;
};

Override parseOverride(const std::string& a) {
    const auto eq = a.find('=');
    if (eq == std::string::npos)
        throw InputError("argument '" + a + "': expected an override file.key.path=value (or an option with one dash)");
    Override o{a, {}, {}, {}};
    const std::string path = a.substr(0, eq), text = a.substr(eq + 1);
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const auto dot = path.find('.', start);
        parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    for (const auto& p : parts)
        if (p.empty()) throw InputError("override '" + a + "': empty component in the key path '" + path + "'");
    if (parts.size() < 2)
        throw InputError("override '" + a +
                         "': give the dictionary and the key, e.g. fluid.rpm=75 (system/fluid.yaml, key rpm)");
    o.dictionary = parts.front();
    o.keys.assign(parts.begin() + 1, parts.end());
    if (text.empty()) throw InputError("override '" + a + "': no value after '='");
    try {
        o.value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError("override '" + a + "': the value is not YAML: " + e.msg);
    }
    return o;
}

class Overrides {
public:
    Overrides(fs::path source, fs::path etc) : source_(std::move(source)), etc_(std::move(etc)) {}

    // Applies `o` to the dictionaries in memory, or throws naming the file, key path and the
    // keys valid where it failed. Nothing is written here.
    void apply(const Override& o) {
        Dictionary& d = dictionary(o.dictionary, o.argument);
        const std::string file = d.sourceFile.string() + (d.created ? " (not in the case: it gets one)" : "");
        const std::string notInDefaults =
            d.defaults.IsDefined() ? " nor in " + d.defaultsFile.string() : std::string(" (no defaults file)");
        YAML::Node u = d.user, def = d.defaults;
        std::string here; // the key path walked so far
        for (std::size_t i = 0; i < o.keys.size(); ++i) {
            const std::string& k = o.keys[i];
            const bool last = i + 1 == o.keys.size();
            const std::string at = here.empty() ? k : here + "." + k;
            const std::string from = " (override " + o.argument + ")";
            if (u.IsSequence()) {
                const auto index = parseIndex(k);
                if (!index || *index >= u.size())
                    throw InputError(
                        file + ": error: " + (index ? "no entry " + k : "'" + k + "' is not an entry index") +
                        " in the list '" + here + "'" + from + "\n    valid entries here: " +
                        (u.size() ? "0.." + std::to_string(u.size() - 1) : std::string("none (the list is empty)")));
                YAML::Node uc = child(u, *index), dc = child(def, *index);
                if (last) {
                    set(
                        d, at, uc, false, o.value, [&](const YAML::Node& v) { u[*index] = v; }, o.argument);
                    return;
                }
                if (!uc.IsMap() && !uc.IsSequence())
                    throw InputError(file + ": error: key '" + at + "' is " + kindName(uc) + " (" + flowText(uc) +
                                     "): it has no keys below it" + from);
                u.reset(uc);
                def.reset(dc);
                here = at;
                continue;
            }
            // A map (the root is one; below, only maps and lists are descended into).
            YAML::Node uc = child(u, k), dc = child(def, k);
            if (!uc.IsDefined() && !dc.IsDefined()) {
                std::set<std::string> valid;
                if (u.IsMap())
                    for (const auto& kv : u) valid.insert(kv.first.Scalar());
                if (def.IsDefined() && def.IsMap())
                    for (const auto& kv : def) valid.insert(kv.first.Scalar());
                throw InputError(file + ": error: unknown key '" + at + "'" +
                                 (here.empty() ? "" : " in '" + here + "'") + from + ": not in the case's dictionary" +
                                 notInDefaults + "\n    valid keys here: " + joined({valid.begin(), valid.end()}));
            }
            if (last) {
                const bool fromDefaults = !uc.IsDefined();
                set(
                    d, at, fromDefaults ? dc : uc, fromDefaults, o.value, [&](const YAML::Node& v) { u[k] = v; },
                    o.argument);
                return;
            }
            const YAML::Node& shape = uc.IsDefined() && !uc.IsNull() ? uc : dc;
            if (!shape.IsMap() && !shape.IsSequence())
                throw InputError(file + ": error: key '" + at + "' is " + kindName(shape) + " (" + flowText(shape) +
                                 "): it has no keys below it" + from);
            if (!uc.IsDefined() || uc.IsNull()) {
                // Not in the case: a dictionary starts empty (the defaults fill the rest), a list
                // is taken whole from the defaults (lists are not merged entry by entry).
                u[k] = shape.IsMap() ? YAML::Node(YAML::NodeType::Map) : YAML::Clone(shape);
                uc.reset(child(u, k));
            }
            u.reset(uc);
            def.reset(dc);
            here = at;
        }
    }

    std::vector<Dictionary>& dictionaries() { return dictionaries_; }

private:
    template <class Assign>
    void set(Dictionary& d, const std::string& at, const YAML::Node& old, bool fromDefaults, const YAML::Node& value,
             Assign assign, const std::string& argument) {
        const bool oldIsNull = !old.IsDefined() || old.IsNull();
        const bool sameKind = oldIsNull || (old.IsMap() && value.IsMap()) || (old.IsSequence() && value.IsSequence()) ||
                              (old.IsScalar() && (value.IsScalar() || value.IsNull()));
        if (!sameKind) {
            std::string hint;
            if (old.IsMap()) {
                std::vector<std::string> keys;
                for (const auto& kv : old) keys.push_back(kv.first.Scalar());
                hint = "; set one of its keys (" + joined(keys) + ") as " + argument.substr(0, argument.find('=')) +
                       ".KEY=VALUE, or give a whole dictionary {KEY: VALUE, ...}";
            }
            throw InputError(d.sourceFile.string() + (d.created ? " (not in the case: it gets one)" : "") +
                             ": error: key '" + at + "' is " + kindName(old) + " (" + flowText(old) +
                             "), the override gives " + kindName(value) + " (override " + argument + ")" + hint);
        }
        const std::string oldText = flowText(old); // before the assignment, which writes through `old`
        assign(YAML::Clone(value));
        d.changes.push_back(d.name + ": " + at + ": " + oldText + (fromDefaults ? " (default)" : "") + " -> " +
                            flowText(value));
    }

    Dictionary& dictionary(const std::string& name, const std::string& argument) {
        for (auto& d : dictionaries_)
            if (d.name == name) return d;
        Dictionary d;
        d.name = name;
        d.sourceFile = (source_ / "system" / (name + ".yaml")).lexically_normal();
        d.defaultsFile = etc_ / (name + ".yaml");
        const auto& known = Case::dictionaryNames();
        const bool isCaseDictionary = std::find(known.begin(), known.end(), name) != known.end();
        const bool inSource = fs::is_regular_file(d.sourceFile);
        const bool hasDefaults = fs::is_regular_file(d.defaultsFile);
        if (!inSource && !(isCaseDictionary && hasDefaults)) {
            std::set<std::string> valid(known.begin(), known.end());
            for (const auto& e : fs::directory_iterator(source_ / "system"))
                if (const std::string stem = e.path().stem().string();
                    e.path().extension() == ".yaml" && stem.find('.') == std::string::npos) // not fluid.test.yaml
                    valid.insert(stem);
            throw InputError("override '" + argument + "': no dictionary '" + name + "': " + d.sourceFile.string() +
                             " does not exist" +
                             (isCaseDictionary ? " and there are no defaults " + d.defaultsFile.string()
                                               : " and '" + name + "' is not a case dictionary") +
                             "\n    valid dictionaries: " + joined({valid.begin(), valid.end()}));
        }
        // Dict reports YAML syntax errors and a missing or wrong format key with file and line.
        if (inSource)
            (void)Dict::read(d.sourceFile, hasDefaults ? d.defaultsFile : fs::path());
        else
            (void)Dict::defaultsOnly(d.defaultsFile);
        if (inSource) {
            d.user = YAML::LoadFile(d.sourceFile.string());
        } else {
            d.created = true;
            d.user = YAML::Node(YAML::NodeType::Map);
            d.user["format"] = 1;
        }
        if (hasDefaults) d.defaults = YAML::LoadFile(d.defaultsFile.string());
        dictionaries_.push_back(std::move(d));
        return dictionaries_.back();
    }

    fs::path source_, etc_;
    std::vector<Dictionary> dictionaries_;
};

std::string dictionaryText(const Dictionary& d) {
    YAML::Emitter e;
    e << YAML::Comment("written by cloneCase; comments of the source's file are not kept");
    e << d.user;
    return std::string(e.c_str()) + "\n";
}

enum class KeepTimes { none, latest, all };

// What is copied from the source's top level: input always; output by `keep`. Time folders are
// found with the time-name parser the solvers use (core/TimeName.h); io::listTimes is not used
// because it repairs an interrupted rewrite in the folder it lists, and the source is only read.
struct Plan {
    std::vector<fs::path> copied;     // top-level entries of the source
    std::vector<std::string> times;   // time folder names kept
    std::vector<std::string> leftOut; // top-level entries not copied
};

Plan plan(const fs::path& source, KeepTimes keep) {
    std::vector<fs::directory_entry> entries(fs::directory_iterator(source), fs::directory_iterator{});
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
    std::optional<std::pair<double, fs::path>> latest;
    for (const auto& e : entries) {
        if (!e.is_directory()) continue;
        const auto t = parseTimeName(e.path().filename().string());
        if (t && fs::exists(e.path() / "time.yaml") && (!latest || *t > latest->first)) latest = {{*t, e.path()}};
    }
    std::vector<std::pair<double, std::string>> times;
    Plan p;
    for (const auto& e : entries) {
        const std::string n = e.path().filename().string();
        const bool dir = e.is_directory();
        bool copy = true;
        if (n.ends_with(".tmp") || n.starts_with("log.")) {
            copy = false; // incomplete output; logs would make runApplication skip the clone's steps
        } else if (const auto t = dir ? parseTimeName(n) : std::nullopt) {
            copy = keep == KeepTimes::all || (keep == KeepTimes::latest && latest && latest->second == e.path());
            if (copy) times.emplace_back(*t, n);
        } else if (dir && n == "compaction") {
            copy = keep != KeepTimes::none;
        } else if ((dir && (n == "postProcessing" || n == "VTK" || n == "liggghts")) || (!dir && n.ends_with(".pvd"))) {
            copy = keep == KeepTimes::all; // a .pvd lists every time folder
        }
        if (copy)
            p.copied.push_back(e.path());
        else
            p.leftOut.push_back(n + (dir ? "/" : ""));
    }
    std::sort(times.begin(), times.end());
    for (const auto& t : times) p.times.push_back(t.second);
    return p;
}

// The first missing folder on the way to `dir` (removed again if the clone fails), or empty.
fs::path firstMissing(const fs::path& dir) {
    fs::path missing;
    for (fs::path p = dir; !p.empty() && !fs::exists(p); p = p.parent_path()) {
        missing = p;
        if (p == p.parent_path()) break;
    }
    return missing;
}

} // namespace

int main(int argc, char** argv) {
    const ApplicationSpec spec{
        .name = "cloneCase",
        .description =
            "Copies the case SRC to the new directory DST, as OpenFOAM's foamCloneCase: system/, constant/, Allrun,\n"
            "Allclean and every other input; not the time folders, *.tmp, postProcessing/, compaction/, VTK/, liggghts/,\n"
            "*.pvd or log.* (so the clone's Allrun runs every step). Each override file.key.path=value sets a key of\n"
            "system/<file>.yaml, e.g. fluid.resolution.dx=5e-4, control.spinUp.endTime=10,\n"
            "dem.particleTypes.0.massFraction=0.5 (list entries by index); the value is YAML: 0.002, true, bgk,\n"
            "[1, 2], {type: trt}. A key must be in the case's dictionary or in $TABLETSIM_DIR/etc/<file>.yaml; a\n"
            "case without system/<file>.yaml gets one. Every override is checked before anything is written; DST\n"
            "must not exist and appears only when complete. Comments of a rewritten dictionary are not kept.",
        .options = {{"keepTimes", "", "also copy every time folder, compaction/, postProcessing/, VTK/, liggghts/ and *.pvd"},
                    {"latestTime", "", "also copy the latest complete time folder and compaction/"}},
        .positional = "SRC DST [file.key.path=value ...]",
        .banner = false};
    return runApplication(argc, argv, spec, [](Application& app) {
        const std::string usage = "usage: cloneCase SRC DST [file.key.path=value ...] [-keepTimes | -latestTime]";
        if (app.has("case")) throw InputError("cloneCase takes the source case as SRC, not -case; " + usage);
        if (app.parallel()) throw InputError("cloneCase runs serially: drop -parallel");
        if (app.has("keepTimes") && app.has("latestTime")) throw InputError("give -keepTimes or -latestTime, not both");
        const auto& args = app.positional();
        if (args.size() < 2) throw InputError("give the source and the new case; " + usage);
        for (std::size_t i = 0; i < 2; ++i)
            if (args[i].find('=') != std::string::npos)
                throw InputError("'" + args[i] + "' looks like an override: give SRC and DST first; " + usage);
        const fs::path source = args[0];
        fs::path target = fs::path(args[1]).lexically_normal();
        if (!target.has_filename()) target = target.parent_path(); // "new/" names "new"
        const KeepTimes keep = app.has("keepTimes")    ? KeepTimes::all
                               : app.has("latestTime") ? KeepTimes::latest
                                                       : KeepTimes::none;

        // Everything is checked before anything is written.
        if (!fs::is_directory(source)) throw InputError("source case '" + source.string() + "' does not exist");
        if (!fs::is_directory(source / "system"))
            throw InputError("'" + source.string() + "' is not a case: it has no system/ folder");
        if (fs::exists(fs::symlink_status(target)))
            throw InputError("'" + target.string() +
                             "' exists: cloneCase writes a new case only (remove it or choose another name)");
        if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
            throw InputError("'" + args[1] + "': give the new case's directory name");
        const fs::path sourceAbs = fs::canonical(source), targetAbs = fs::weakly_canonical(fs::absolute(target));
        {
            const auto rel = targetAbs.lexically_relative(sourceAbs);
            if (!rel.empty() && *rel.begin() != "..")
                throw InputError("'" + target.string() + "' is inside the source case '" + source.string() + "'");
        }
        Overrides overrides(source, etcDir());
        for (std::size_t i = 2; i < args.size(); ++i) overrides.apply(parseOverride(args[i]));
        const Plan p = plan(source, keep);
        std::vector<std::pair<fs::path, std::string>> texts; // system/<name>.yaml of the clone, relative
        for (const auto& d : overrides.dictionaries())
            texts.emplace_back(fs::path("system") / (d.name + ".yaml"), dictionaryText(d));

        auto& out = Log::out();
        out << "cloneCase (tabletsim " << TABLETSIM_VERSION << ", git " << TABLETSIM_GIT_REVISION << ")\n"
            << "    from: " << sourceAbs.string() << "\n"
            << "    to:   " << targetAbs.string() << "\n"
            << "    time folders kept: ";
        if (keep == KeepTimes::none)
            out << "none (-latestTime or -keepTimes keeps them)";
        else if (p.times.empty())
            out << "none (the source has no complete time folder)";
        else
            out << joined(p.times);
        if (keep != KeepTimes::none) {
            const bool compaction = fs::is_directory(source / "compaction");
            out << (compaction ? ", compaction/" : "");
        }
        out << "\n    not copied: " << joined(p.leftOut) << "\n";
        for (const auto& d : overrides.dictionaries()) {
            if (d.created) out << "    " << d.name << ": system/" << d.name << ".yaml created (format: 1)\n";
            for (const auto& c : d.changes) out << "    " << c << "\n";
        }
        if (overrides.dictionaries().empty()) out << "    no overrides\n";
        if (app.dryRun()) {
            out << "-dry-run: nothing written\n";
            return;
        }

        // Built beside DST and renamed when complete; any error removes what was made.
        const fs::path staging = target.string() + ".cloneCase.tmp";
        const fs::path madeParent = firstMissing(target.parent_path());
        bool renamed = false;
        struct Cleanup {
            const fs::path& staging;
            const fs::path& madeParent;
            const bool& renamed;
            ~Cleanup() {
                if (renamed) return;
                std::error_code ignored;
                fs::remove_all(staging, ignored);
                if (!madeParent.empty()) fs::remove_all(madeParent, ignored);
            }
        } cleanup{staging, madeParent, renamed};
        try {
            if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
            fs::remove_all(staging); // left by a killed cloneCase
            fs::create_directory(staging);
            for (const auto& e : p.copied)
                fs::copy(e, staging / e.filename(), fs::copy_options::recursive | fs::copy_options::copy_symlinks);
            for (const auto& [rel, text] : texts) io::writeTextAtomically(staging / rel, text);
            if (fs::exists(fs::symlink_status(target)))
                throw InputError("'" + target.string() + "' appeared while cloning: nothing written");
            fs::rename(staging, target);
            renamed = true;
        } catch (const fs::filesystem_error& e) {
            throw Error("cannot write the clone " + target.string() + ": " + e.what() + " (nothing left behind)");
        }
        out << "Written " << target.string() << "\n";
    });
}
