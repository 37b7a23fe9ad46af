#pragma once
// The analysis report as one tree, rendered as plain text for the terminal and as YAML or CSV for
// scripts, so the three always say the same.
#include "core/NumberText.h"

#include <string>
#include <vector>

namespace tabletsim::analysis {

struct ReportNode {
    std::string key;
    std::string value;   // machine form: numbers in full (shortest round-trip) precision
    std::string shown;   // terminal form (rounded); empty: `value`
    std::vector<ReportNode> children;
    bool sequence = false; // children are list items (YAML "- ", CSV index)

    ReportNode& add(std::string key, std::string value, std::string shown = "");
    ReportNode& add(std::string key, double value, int digits);   // shown with `digits` decimals
    ReportNode& section(std::string key, bool sequence = false);
};

std::string fixed(double v, int digits);

enum class ReportFormat { text, yaml, csv };
ReportFormat reportFormat(const std::string& name); // text, yaml, csv; unknown names list the valid ones
std::string render(const ReportNode& root, ReportFormat format);

} // namespace tabletsim::analysis
