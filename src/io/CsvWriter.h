#pragma once
// CSV for postProcessing/<tool>/<startTime>/ (DESIGN.md §2): a header of column names with
// units ("time [s]", "torque [N m]"), then one row of doubles per call, each flushed, so a killed
// run keeps every completed row.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace tabletsim::io {

class CsvWriter {
public:
    enum class Mode {
        createNew, // refuse an existing file: postProcessing output is never overwritten
        overwrite, // start the file afresh
        append     // continue an existing file (a continued run); its header must match
    };

    // Throws tabletsim::Error naming the file: cannot open, exists (createNew), or a header
    // that differs from `columns` (append).
    CsvWriter(std::filesystem::path file, std::vector<std::string> columns, Mode mode = Mode::createNew);

    // Values are written in the shortest form that reads back exactly.
    void row(std::span<const double> values);
    void row(std::initializer_list<double> values) { row(std::span(values.begin(), values.size())); }

    const std::filesystem::path& path() const { return path_; }
    const std::vector<std::string>& columns() const { return columns_; }

private:
    std::filesystem::path path_;
    std::vector<std::string> columns_;
    std::ofstream out_;
};

} // namespace tabletsim::io
