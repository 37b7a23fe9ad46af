#include "Report.h"

#include "core/Error.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace tabletsim::analysis {

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return exactText(v);
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(digits);
    s << v;
    return s.str();
}

ReportNode& ReportNode::add(std::string k, std::string v, std::string s) {
    children.push_back({std::move(k), std::move(v), std::move(s), {}, false});
    return children.back();
}

ReportNode& ReportNode::add(std::string k, double v, int digits) { return add(std::move(k), exactText(v), fixed(v, digits)); }

ReportNode& ReportNode::section(std::string k, bool seq) {
    children.push_back({std::move(k), "", "", {}, seq});
    return children.back();
}

ReportFormat reportFormat(const std::string& name) {
    if (name == "text") return ReportFormat::text;
    if (name == "yaml") return ReportFormat::yaml;
    if (name == "csv") return ReportFormat::csv;
    throw InputError("unknown format '" + name + "'; valid: text, yaml, csv");
}

namespace {

void text(const ReportNode& n, int depth, std::ostream& o) {
    const std::string indent(std::size_t(2 * depth), ' ');
    if (n.children.empty()) {
        o << indent << n.key << " = " << (n.shown.empty() ? n.value : n.shown) << '\n';
        return;
    }
    // A list item of plain values reads best on one line: "t = 10 min: mean_pct = 20.0, sd_pct = 1.2".
    const bool flat = std::all_of(n.children.begin(), n.children.end(), [](const ReportNode& c) { return c.children.empty(); });
    if (flat && n.children.size() <= 6 && depth > 0) {
        o << indent << n.key << ':';
        for (std::size_t i = 0; i < n.children.size(); ++i)
            o << (i ? ", " : " ") << n.children[i].key << " = "
              << (n.children[i].shown.empty() ? n.children[i].value : n.children[i].shown);
        o << '\n';
        return;
    }
    o << indent << n.key << (n.value.empty() ? "" : "  " + (n.shown.empty() ? n.value : n.shown)) << '\n';
    for (const auto& c : n.children) text(c, depth + 1, o);
}

// YAML scalars: numbers as numbers, everything else as the emitter quotes it.
void yaml(const ReportNode& n, YAML::Emitter& e) {
    if (n.children.empty()) {
        e << n.value;
        return;
    }
    if (n.sequence) {
        e << YAML::BeginSeq;
        for (const auto& c : n.children) yaml(c, e);
        e << YAML::EndSeq;
        return;
    }
    e << YAML::BeginMap;
    if (!n.value.empty()) e << YAML::Key << "title" << YAML::Value << n.value;
    for (const auto& c : n.children) {
        e << YAML::Key << c.key << YAML::Value;
        yaml(c, e);
    }
    e << YAML::EndMap;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

void csv(const ReportNode& n, const std::string& path, std::ostream& o) {
    if (n.children.empty()) {
        o << csvField(path) << ',' << csvField(n.value) << '\n';
        return;
    }
    if (!n.value.empty()) o << csvField(path + ".title") << ',' << csvField(n.value) << '\n';
    for (std::size_t i = 0; i < n.children.size(); ++i) {
        const auto& c = n.children[i];
        const std::string key = n.sequence ? std::to_string(i + 1) : c.key;
        csv(c, path.empty() ? key : path + "." + key, o);
    }
}

} // namespace

std::string render(const ReportNode& root, ReportFormat format) {
    std::ostringstream o;
    switch (format) {
    case ReportFormat::text:
        for (const auto& c : root.children) {
            text(c, 0, o);
            o << '\n';
        }
        break;
    case ReportFormat::yaml: {
        YAML::Emitter e;
        yaml(root, e);
        o << e.c_str() << '\n';
        break;
    }
    case ReportFormat::csv:
        o << "key,value\n";
        csv(root, "", o);
        break;
    }
    return o.str();
}

} // namespace tabletsim::analysis
