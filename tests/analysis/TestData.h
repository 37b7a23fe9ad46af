#pragma once
// Test data live in tests/analysis/data (STYLE.md "tests that are data").
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace tabletsim::analysis::test {

inline std::filesystem::path dataDir() { return ANALYSIS_DATA_DIR; }
inline std::filesystem::path data(const std::string& relative) { return dataDir() / relative; }
inline YAML::Node yamlFile(const std::string& relative) { return YAML::LoadFile(data(relative).string()); }

} // namespace tabletsim::analysis::test
