#include "io/CsvWriter.h"

#include "core/NumberText.h"
#include "io/Text.h"

#include "core/Error.h"

#include <cerrno>
#include <cstring>

namespace tabletsim::io {

namespace {

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& why) {
    throw Error("CSV file '" + file.string() + "': " + why);
}

// RFC 4180 quoting, only where a name needs it.
std::string quoted(const std::string& name) {
    if (name.find_first_of(",\"\n\r") == std::string::npos) return name;
    std::string out = "\"";
    for (char c : name) {
        if (c == '"') out += '"'; // a quote inside a quoted field is doubled
        out += c;
    }
    out += '"';
    return out;
}

std::string headerLine(const std::vector<std::string>& columns) {
    std::string line;
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i) line += ',';
        line += quoted(columns[i]);
    }
    return line;
}

// A run killed in the middle of a row leaves a partial last line; cut it so the appended rows
// start on a line of their own. Returns the first line (the header).
std::string trimPartialRow(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) refuse(file, std::string("cannot open for reading: ") + std::strerror(errno));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto lastNewline = text.rfind('\n');
    const std::size_t keep = lastNewline == std::string::npos ? 0 : lastNewline + 1;
    if (keep != text.size()) std::filesystem::resize_file(file, keep);
    const auto firstNewline = text.find('\n');
    return firstNewline == std::string::npos ? std::string() : text.substr(0, firstNewline);
}

} // namespace

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<std::string> columns, Mode mode)
    : path_(std::move(file)), columns_(std::move(columns)) {
    if (columns_.empty()) refuse(path_, "no columns");
    const std::string header = headerLine(columns_);
    std::error_code ec;
    const bool exists = std::filesystem::exists(path_, ec);
    if (exists && mode == Mode::createNew) refuse(path_, "exists already; postProcessing output is never overwritten");

    bool writeHeader = true;
    if (exists && mode == Mode::append) {
        const std::string existing = trimPartialRow(path_);
        if (!existing.empty()) {
            std::string_view found = existing;
            if (!found.empty() && found.back() == '\r') found.remove_suffix(1);
            if (found != header)
                refuse(path_, "has columns \"" + std::string(found) + "\", expected \"" + header + "\"");
            writeHeader = false;
        }
    }
    const auto openMode = (mode == Mode::append) ? std::ios::app : std::ios::trunc;
    out_.open(path_, std::ios::out | openMode);
    if (!out_) refuse(path_, std::string("cannot open for writing: ") + std::strerror(errno));
    if (writeHeader) {
        out_ << header << '\n' << std::flush;
        if (!out_) refuse(path_, "write error");
    }
}

void CsvWriter::row(std::span<const double> values) {
    if (values.size() != columns_.size())
        refuse(path_, "row has " + std::to_string(values.size()) + " values for " + std::to_string(columns_.size()) +
                          " columns");
    std::string line;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) line += ',';
        line += exactText(values[i]);
    }
    line += '\n';
    // One write per row, flushed, so a kill leaves at most one partial row (cut on append).
    out_.write(line.data(), static_cast<std::streamsize>(line.size()));
    out_.flush();
    if (!out_) refuse(path_, "write error (disk full?)");
}

} // namespace tabletsim::io
