#pragma once
// Small helpers shared by the core tests.

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "auv/state.hpp"

namespace auv::test {

inline nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

inline std::string DataPath(const std::string& rel) { return std::string(AUV_TEST_DATA) + "/" + rel; }
inline std::string SourcePath(const std::string& rel) { return std::string(AUV_SOURCE_DIR) + "/" + rel; }

}  // namespace auv::test
