#include "Dict.h"

#include "Error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace tabletsim {

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "(none)" : out;
}

std::string location(const std::string& file, const YAML::Mark& mark) {
    if (mark.is_null()) return file;
    return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

YAML::Node loadFile(const std::string& text, const std::string& name) {
    try {
        YAML::Node node = YAML::Load(text);
        if (!node.IsDefined() || node.IsNull()) node.reset(YAML::Node(YAML::NodeType::Map));
        if (!node.IsMap())
            throw InputError(location(name, node.Mark()) + ": error: expected a dictionary (key: value lines)");
        return node;
    } catch (const YAML::ParserException& e) {
        throw InputError(location(name, e.mark) + ": error: YAML syntax: " + e.msg);
    }
}

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": error: cannot open dictionary");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void checkFormat(const YAML::Node& root, const std::string& name) {
    const YAML::Node f = root["format"];
    if (!f) throw InputError(name + ":1:1: error: missing key 'format' (this version reads format: 1)");
    int v = 0;
    try {
        v = f.as<int>();
    } catch (const YAML::Exception&) {
        throw InputError(location(name, f.Mark()) + ": error: key 'format': expected an integer, got '" + f.Scalar() +
                         "' (this version reads format: 1)");
    }
    if (v != 1)
        throw InputError(location(name, f.Mark()) + ": error: key 'format': " + std::to_string(v) +
                         " is not supported (this version reads format: 1)");
}

std::string nodeText(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a dictionary";
    return "nothing";
}

} // namespace

bool Range::contains(double v) const {
    if (std::isnan(v)) return false;
    const bool lo = minOpen ? v > min : v >= min;
    const bool hi = maxOpen ? v < max : v <= max;
    return lo && hi;
}

std::string Range::describe() const {
    std::ostringstream s;
    s.precision(10);
    const bool hasMin = std::isfinite(min), hasMax = std::isfinite(max);
    if (hasMin && hasMax)
        s << (minOpen ? "(" : "[") << min << ", " << max << (maxOpen ? ")" : "]");
    else if (hasMin)
        s << (minOpen ? "> " : ">= ") << min;
    else if (hasMax)
        s << (maxOpen ? "< " : "<= ") << max;
    else
        s << "any finite value";
    return s.str();
}

Dict::Dict(YAML::Node user, YAML::Node defaults, std::string file, std::string defaultsFile, std::string path,
           std::shared_ptr<Tracker> tracker)
    : user_(std::move(user)), defaults_(std::move(defaults)), file_(std::move(file)),
      defaultsFile_(std::move(defaultsFile)), path_(std::move(path)), tracker_(std::move(tracker)) {
    if (user_.IsDefined() && user_.IsMap()) tracker_->maps.emplace_back(path_, user_);
    tracker_->accessed[path_]; // this level exists even if nothing is read
}

Dict Dict::parse(const std::string& text, const std::string& name, const std::string& defaultsText,
                 const std::string& defaultsName) {
    YAML::Node user = loadFile(text, name);
    checkFormat(user, name);
    YAML::Node defaults;
    if (!defaultsName.empty()) {
        defaults = loadFile(defaultsText, defaultsName);
        checkFormat(defaults, defaultsName);
    }
    Dict d(user, defaults, name, defaultsName, "", std::make_shared<Tracker>());
    d.touch("format");
    return d;
}

Dict Dict::read(const std::filesystem::path& file, const std::filesystem::path& defaultsFile) {
    const std::string defaultsText = defaultsFile.empty() ? std::string() : slurp(defaultsFile);
    return parse(slurp(file), file.string(), defaultsText, defaultsFile.string());
}

Dict Dict::defaultsOnly(const std::filesystem::path& defaultsFile) {
    const std::string text = slurp(defaultsFile);
    return parse("format: 1\n", defaultsFile.string() + " (defaults)", text, defaultsFile.string());
}

std::pair<YAML::Node, const std::string*> Dict::lookup(const std::string& key) const {
    if (user_.IsDefined() && user_.IsMap()) {
        const YAML::Node& u = user_;
        if (YAML::Node n = u[key]; n) return {n, &file_};
    }
    if (defaults_.IsDefined() && defaults_.IsMap()) {
        const YAML::Node& d = defaults_;
        if (YAML::Node n = d[key]; n) return {n, &defaultsFile_};
    }
    return {YAML::Node(), nullptr};
}

void Dict::touch(const std::string& key) const {
    tracker_->accessed[path_].insert(key);
}

void Dict::accept(const std::string& key) const {
    touch(key);
}

bool Dict::has(const std::string& key) const {
    touch(key);
    return lookup(key).second != nullptr;
}

bool Dict::userHas(const std::string& key) const {
    touch(key);
    const YAML::Node& u = user_;
    return u.IsDefined() && u.IsMap() && u[key];
}

std::string Dict::path(const std::string& key) const {
    if (path_.empty()) return key;
    if (key.empty()) return path_;
    return path_ + "." + key;
}

std::string Dict::where(const std::string& key) const {
    if (!key.empty()) {
        auto [node, file] = lookup(key);
        if (file) return location(*file, node.Mark());
    }
    if (user_.IsMap()) return location(file_, user_.Mark());
    return location(defaultsFile_, defaults_.Mark());
}

void Dict::failAt(const YAML::Node& node, const std::string& file, const std::string& key,
                  const std::string& what) const {
    throw InputError(location(file, node.Mark()) + ": error: key '" + path(key) + "': " + what);
}

void Dict::fail(const std::string& key, const std::string& what) const {
    auto [node, file] = lookup(key);
    if (file) failAt(node, *file, key, what);
    throw InputError(where() + ": error: key '" + path(key) + "': " + what);
}

YAML::Node Dict::require(const std::string& key, const std::string& expected) const {
    touch(key);
    auto [node, file] = lookup(key);
    if (!file) {
        const std::string hint = defaultsFile_.empty() ? "" : " (and no default in " + defaultsFile_ + ")";
        throw InputError(where() + ": error: missing key '" + path(key) + "': expected " + expected + hint);
    }
    if (file == &defaultsFile_ && tracker_->reported.insert(path(key)).second) {
        YAML::Emitter e;
        e << YAML::Flow << node;
        tracker_->fromDefaults.emplace_back(path(key), e.c_str());
    }
    return node;
}

double Dict::number(const std::string& key, const Range& range) const {
    const YAML::Node n = require(key, "a number");
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
        fail(key, "expected a number, got " + nodeText(n));
    if (!range.contains(v)) {
        std::ostringstream s;
        s.precision(10);
        s << "value " << v << " is out of range: expected " << range.describe();
        fail(key, s.str());
    }
    return v;
}

long long Dict::integer(const std::string& key, const Range& range) const {
    const YAML::Node n = require(key, "an integer");
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) fail(key, "expected an integer, got " + nodeText(n));
    if (!range.contains(static_cast<double>(v)))
        fail(key, "value " + std::to_string(v) + " is out of range: expected " + range.describe());
    return v;
}

bool Dict::flag(const std::string& key) const {
    const YAML::Node n = require(key, "true or false");
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false, got " + nodeText(n));
    return v;
}

std::string Dict::text(const std::string& key) const {
    const YAML::Node n = require(key, "a text value");
    if (!n.IsScalar()) fail(key, "expected a text value, got " + nodeText(n));
    return n.Scalar();
}

std::string Dict::word(const std::string& key, const std::vector<std::string>& choices) const {
    const YAML::Node n = require(key, "one of: " + joined(choices));
    if (!n.IsScalar()) fail(key, "expected one of: " + joined(choices) + "; got " + nodeText(n));
    const std::string v = n.Scalar();
    if (std::find(choices.begin(), choices.end(), v) == choices.end())
        fail(key, "unknown name '" + v + "'; valid choices: " + joined(choices));
    return v;
}

std::vector<std::string> Dict::texts(const std::string& key) const {
    const YAML::Node n = require(key, "a list of text values");
    if (!n.IsSequence()) fail(key, "expected a list of text values (lines starting with '- '), got " + nodeText(n));
    const std::string* file = lookup(key).second;
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        if (!n[i].IsScalar()) failAt(n[i], *file, key, "entry " + std::to_string(i + 1) + ": expected a text value");
        out.push_back(n[i].Scalar());
    }
    return out;
}

std::vector<std::string> Dict::words(const std::string& key, const std::vector<std::string>& choices) const {
    const YAML::Node n = require(key, "a list of names from: " + joined(choices));
    if (!n.IsSequence()) fail(key, "expected a list like [" + joined(choices) + "], got " + nodeText(n));
    const std::string* file = lookup(key).second;
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node e = n[i];
        if (!e.IsScalar() || std::find(choices.begin(), choices.end(), e.Scalar()) == choices.end())
            failAt(e, *file, key,
                   "entry " + std::to_string(i + 1) + ": unknown name " + nodeText(e) +
                       "; valid choices: " + joined(choices));
        out.push_back(e.Scalar());
    }
    return out;
}

std::vector<double> Dict::numbers(const std::string& key, const Range& range, std::size_t minCount,
                                  std::size_t maxCount) const {
    const YAML::Node n = require(key, "a list of numbers");
    if (!n.IsSequence()) fail(key, "expected a list of numbers like [1, 2, 3], got " + nodeText(n));
    if (n.size() < minCount || n.size() > maxCount) {
        const std::string want = minCount == maxCount ? std::to_string(minCount)
                                                      : "between " + std::to_string(minCount) + " and " +
                                                            (maxCount == std::numeric_limits<std::size_t>::max()
                                                                 ? std::string("any number of")
                                                                 : std::to_string(maxCount));
        fail(key, "expected " + want + " numbers, got " + std::to_string(n.size()));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node e = n[i];
        double v = 0;
        const auto* file = lookup(key).second;
        if (!e.IsScalar() || !YAML::convert<double>::decode(e, v) || !std::isfinite(v))
            failAt(e, *file, key, "entry " + std::to_string(i + 1) + ": expected a number, got " + nodeText(e));
        if (!range.contains(v)) {
            std::ostringstream s;
            s.precision(10);
            s << "entry " << i + 1 << ": value " << v << " is out of range: expected " << range.describe();
            failAt(e, *file, key, s.str());
        }
        out.push_back(v);
    }
    return out;
}

std::vector<double> Dict::vector(const std::string& key, std::size_t count, const Range& range) const {
    return numbers(key, range, count, count);
}

Dict Dict::sub(const std::string& key) const {
    if (auto d = optionalSub(key)) return *d;
    require(key, "a dictionary");
    fail(key, "expected a dictionary");
}

std::optional<Dict> Dict::optionalSub(const std::string& key) const {
    touch(key);
    // yaml-cpp's Node::operator= assigns through to the node: rebind with reset().
    // A default-constructed Node is a defined null: track presence separately.
    YAML::Node u, d;
    bool hasU = false, hasD = false;
    if (user_.IsMap()) {
        const YAML::Node& cu = user_;
        if (cu[key]) u.reset(cu[key]), hasU = true;
    }
    if (defaults_.IsMap()) {
        const YAML::Node& cd = defaults_;
        if (cd[key] && cd[key].IsMap()) d.reset(cd[key]), hasD = true;
    }
    if (hasU && !u.IsMap()) failAt(u, file_, key, "expected a dictionary, got " + nodeText(u));
    if (!hasU && !hasD) return std::nullopt;
    // Once the user names another model type, the defaults written for the default type do
    // not apply: only keys common to both are taken (each model reads what it needs).
    return Dict(u, d, file_, defaultsFile_, path(key), tracker_);
}

std::vector<std::string> Dict::userKeys() const {
    std::vector<std::string> out;
    if (user_.IsDefined() && user_.IsMap())
        for (const auto& kv : user_) out.push_back(kv.first.Scalar());
    return out;
}

std::vector<std::string> Dict::keys() const {
    std::vector<std::string> out = userKeys();
    if (!user_.IsMap() && defaults_.IsDefined() && defaults_.IsMap())
        for (const auto& kv : defaults_) out.push_back(kv.first.Scalar());
    return out;
}

std::vector<Dict> Dict::list(const std::string& key) const {
    const YAML::Node n = require(key, "a list of dictionaries");
    if (!n.IsSequence()) fail(key, "expected a list of dictionaries (lines starting with '- '), got " + nodeText(n));
    const std::string* file = lookup(key).second;
    const bool fromUser = file == &file_;
    std::vector<Dict> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node e = n[i];
        if (!e.IsMap()) failAt(e, *file, key, "entry " + std::to_string(i + 1) + ": expected a dictionary");
        const std::string p = path(key) + "[" + std::to_string(i) + "]";
        if (fromUser)
            out.push_back(Dict(e, YAML::Node(), file_, defaultsFile_, p, tracker_));
        else
            out.push_back(Dict(YAML::Node(), e, file_, defaultsFile_, p, tracker_));
    }
    return out;
}

void Dict::checkUnknown() const {
    for (const auto& [mapPath, node] : tracker_->maps) {
        if (mapPath.size() < path_.size() || mapPath.compare(0, path_.size(), path_) != 0) continue;
        const auto& known = tracker_->accessed[mapPath];
        std::set<std::string> seen;
        for (const auto& kv : node) {
            const std::string key = kv.first.Scalar();
            const std::string full = mapPath.empty() ? key : mapPath + "." + key;
            if (!seen.insert(key).second)
                throw InputError(location(file_, kv.first.Mark()) + ": error: key '" + full +
                                 "' appears twice (the second would be ignored)");
            if (!known.count(key)) {
                std::vector<std::string> valid(known.begin(), known.end());
                throw InputError(location(file_, kv.first.Mark()) + ": error: unknown key '" + full + "'" +
                                 (mapPath.empty() ? "" : " in '" + mapPath + "'") +
                                 "\n    valid keys here: " + joined(valid));
            }
        }
    }
}

YAML::Node Dict::merged() const {
    YAML::Node out(YAML::NodeType::Map);
    if (defaults_.IsDefined() && defaults_.IsMap())
        for (const auto& kv : defaults_) out[kv.first.Scalar()] = YAML::Clone(kv.second);
    if (user_.IsDefined() && user_.IsMap())
        for (const auto& kv : user_) {
            const std::string k = kv.first.Scalar();
            if (kv.second.IsMap()) {
                auto d = optionalSub(k);
                out[k] = d ? d->merged() : YAML::Clone(kv.second);
            } else {
                out[k] = YAML::Clone(kv.second);
            }
        }
    return out;
}

} // namespace tabletsim
