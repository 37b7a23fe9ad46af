#include "Profile.h"

#include "core/Error.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

namespace tabletsim::analysis {

namespace fs = std::filesystem;

namespace {

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    std::string out(s.substr(b, e - b));
    // Spreadsheets quote header cells; the quotes are not part of the name.
    if (out.size() >= 2 && out.front() == '"' && out.back() == '"') out = out.substr(1, out.size() - 2);
    return out;
}

std::string lower(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::vector<std::string> split(const std::string& line, char delimiter) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t p = line.find(delimiter, start);
        fields.push_back(trim(std::string_view(line).substr(start, p == std::string::npos ? std::string::npos : p - start)));
        if (p == std::string::npos) break;
        start = p + 1;
    }
    return fields;
}

std::optional<double> parseNumber(const std::string& text) {
    if (text.empty()) return std::nullopt;
    const char* first = text.data();
    if (*first == '+') ++first;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(first, text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string at(const fs::path& file, std::size_t line) {
    return file.string() + ":" + std::to_string(line) + ": error: ";
}

bool parseBool(const std::string& v, const std::string& where) {
    const std::string l = lower(v);
    if (l == "yes" || l == "true" || l == "1") return true;
    if (l == "no" || l == "false" || l == "0") return false;
    throw InputError(where + "expected yes or no, got '" + v + "'");
}

} // namespace

std::vector<double> Profile::unitValues(std::size_t i) const {
    std::vector<double> v;
    v.reserve(units());
    for (const auto& c : released) v.push_back(c[i]);
    return v;
}

double Profile::mean(std::size_t i) const {
    double s = 0.0;
    for (const auto& c : released) s += c[i];
    return s / double(units());
}

double Profile::sd(std::size_t i) const {
    if (units() < 2) return 0.0;
    const double m = mean(i);
    double s = 0.0;
    for (const auto& c : released) s += (c[i] - m) * (c[i] - m);
    return std::sqrt(s / double(units() - 1));
}

double Profile::cv(std::size_t i) const {
    const double m = mean(i);
    return m == 0.0 ? 0.0 : 100.0 * sd(i) / m;
}

std::vector<double> Profile::meanProfile() const {
    std::vector<double> m(times());
    for (std::size_t i = 0; i < times(); ++i) m[i] = mean(i);
    return m;
}

double minutesPerUnit(const std::string& header, const std::string& where) {
    const std::string h = lower(header);
    // The unit follows the name after '_', ' ', '[' or '(': time_min, time [s], t (h).
    std::size_t p = h.find_first_of("_ [(");
    if (p == std::string::npos) return 1.0;
    std::string unit;
    for (char c : h.substr(p)) if (std::isalpha(static_cast<unsigned char>(c))) unit += c;
    if (unit.empty() || unit == "min" || unit == "mins" || unit == "minutes" || unit == "minute") return 1.0;
    if (unit == "s" || unit == "sec" || unit == "seconds") return 1.0 / 60.0;
    if (unit == "h" || unit == "hr" || unit == "hours" || unit == "hour") return 60.0;
    throw InputError(where + "unknown time unit '" + unit + "' in column '" + header + "'; valid: s, min, h");
}

Profile readProfile(const fs::path& file, const ReadOptions& options) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": error: cannot open the profile file");
    Profile p;
    p.source = file.string();
    p.name = file.stem().string();

    std::string line;
    std::size_t lineNo = 0, headerLine = 0;
    char delimiter = ',';
    std::vector<std::string> header;
    std::vector<std::size_t> rowLines;
    std::vector<std::vector<double>> rows;
    double toMinutes = 1.0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3); // UTF-8 mark from Excel
        const std::string t = trim(line);
        if (t.empty()) continue;
        if (t[0] == '#') {
            // Metadata only before the header; later '#' lines are comments.
            if (header.empty()) {
                const std::string body = trim(std::string_view(t).substr(1));
                const std::size_t colon = body.find(':');
                // "# key: value" with a one-word key is metadata; any other '#' line is a comment.
                const std::string key = colon == std::string::npos ? "" : trim(body.substr(0, colon));
                const bool word = !key.empty() && std::isalpha(static_cast<unsigned char>(key[0])) &&
                                  std::all_of(key.begin(), key.end(), [](char ch) {
                                      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
                                  });
                if (word) p.metadata[key] = trim(body.substr(colon + 1));
            }
            continue;
        }
        if (header.empty()) {
            headerLine = lineNo;
            delimiter = t.find(',') != std::string::npos ? ',' : t.find(';') != std::string::npos ? ';' : '\t';
            header = split(t, delimiter);
            if (header.size() < 2)
                throw InputError(at(file, lineNo) + "header '" + t +
                                 "' has no profile columns: expected time, then one column per unit");
            if (parseNumber(header[0]))
                throw InputError(at(file, lineNo) + "the first line must be a header (time_min, unit1, ...), got numbers");
            std::set<std::string> seen;
            for (std::size_t c = 0; c < header.size(); ++c) {
                if (header[c].empty()) throw InputError(at(file, lineNo) + "column " + std::to_string(c + 1) + " has no name");
                if (!seen.insert(header[c]).second) throw InputError(at(file, lineNo) + "column '" + header[c] + "' appears twice");
            }
            toMinutes = minutesPerUnit(header[0], at(file, lineNo));
            continue;
        }
        const std::vector<std::string> fields = split(t, delimiter);
        if (fields.size() != header.size())
            throw InputError(at(file, lineNo) + std::to_string(fields.size()) + " values, the header (line " +
                             std::to_string(headerLine) + ") has " + std::to_string(header.size()) + " columns");
        std::vector<double> row;
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const auto v = parseNumber(fields[c]);
            if (!v)
                throw InputError(at(file, lineNo) + "column '" + header[c] + "': " +
                                 (fields[c].empty() ? std::string("empty value") : "'" + fields[c] + "' is not a number") +
                                 (fields[c].find(',') == std::string::npos && delimiter == ';' ? " (decimal comma? use a point)" : ""));
            row.push_back(*v);
        }
        const double tMin = row[0] * toMinutes;
        if (tMin < 0.0) throw InputError(at(file, lineNo) + "negative time " + fields[0]);
        if (!rows.empty() && tMin <= rows.back()[0])
            throw InputError(at(file, lineNo) + "time " + fields[0] + " is not after the previous row's: times must increase");
        row[0] = tMin;
        rows.push_back(std::move(row));
        rowLines.push_back(lineNo);
    }
    if (header.empty()) throw InputError(at(file, std::max<std::size_t>(lineNo, 1)) + "empty file: expected a header (time_min, unit1, ...) and data rows");
    if (rows.empty()) throw InputError(at(file, lineNo) + "no data rows after the header on line " + std::to_string(headerLine));

    const auto meta = [&](const std::string& key) -> std::optional<std::string> {
        auto it = p.metadata.find(key);
        return it == p.metadata.end() ? std::nullopt : std::optional(it->second);
    };
    if (auto n = meta("name")) p.name = *n;
    const bool simulated = meta("kind") && lower(*meta("kind")) == "simulated";
    if (meta("kind") && !simulated && lower(*meta("kind")) != "units")
        throw InputError(file.string() + ": error: metadata kind '" + *meta("kind") + "': valid kinds are units, simulated");

    for (const auto& r : rows) p.time_min.push_back(r[0]);
    for (std::size_t c = 1; c < header.size(); ++c) {
        p.columns.push_back(header[c]);
        std::vector<double> v;
        for (const auto& r : rows) v.push_back(r[c]);
        p.released.push_back(std::move(v));
    }
    if (simulated) {
        // One run sampled several ways: analyse one sampling, not a spread over units.
        std::size_t pick = 0;
        if (options.column) {
            auto it = std::find(p.columns.begin(), p.columns.end(), *options.column);
            if (it == p.columns.end()) {
                std::string valid;
                for (const auto& c : p.columns) valid += (valid.empty() ? "" : ", ") + c;
                throw InputError(file.string() + ": error: no column '" + *options.column + "'; valid: " + valid);
            }
            pick = std::size_t(it - p.columns.begin());
        }
        p.columns = {p.columns[pick]};
        p.released = {p.released[pick]};
        p.replicates = false;
    }

    const auto metaNumber = [&](const std::string& key) -> std::optional<double> {
        auto v = meta(key);
        if (!v) return std::nullopt;
        auto d = parseNumber(*v);
        if (!d || *d < 0) throw InputError(file.string() + ": error: metadata " + key + ": expected a non-negative number, got '" + *v + "'");
        return d;
    };
    const auto sample = options.sampleVolume_mL ? options.sampleVolume_mL : metaNumber("sampleVolume_mL");
    const auto medium = options.mediumVolume_mL ? options.mediumVolume_mL : metaNumber("mediumVolume_mL");
    bool replaced = false;
    if (options.mediumReplaced) replaced = *options.mediumReplaced;
    else if (auto r = meta("mediumReplaced")) replaced = parseBool(*r, file.string() + ": error: metadata mediumReplaced: ");
    if (sample && *sample > 0.0) {
        if (!medium || *medium <= 0.0)
            throw InputError(file.string() + ": error: a sample volume needs the medium volume (metadata mediumVolume_mL or -medium-volume)");
        correctForWithdrawal(p, *sample, *medium, replaced);
    }
    return p;
}

void correctForWithdrawal(Profile& profile, double v, double V, bool replaced) {
    if (v <= 0.0) return;
    if (!replaced && v * double(profile.times()) >= V)
        throw InputError(profile.source + ": error: " + std::to_string(profile.times()) + " samples of " +
                         std::to_string(v) + " mL would empty the " + std::to_string(V) + " mL vessel");
    for (auto& c : profile.released) {
        const std::vector<double> raw = c;
        double removed = 0.0; // sum of earlier samples' %
        std::size_t taken = 0;
        for (std::size_t n = 0; n < raw.size(); ++n) {
            // A sample at time zero is not drawn (nothing has dissolved and labs do not take it).
            if (profile.time_min[n] == 0.0) continue;
            const double inVessel = replaced ? 1.0 : (V - double(taken) * v) / V;
            c[n] = raw[n] * inVessel + (v / V) * removed;
            removed += raw[n];
            ++taken;
        }
    }
}

} // namespace tabletsim::analysis
