#include "auv/tuner/report_stamp.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

#ifndef AUVTUNE_VERSION
#define AUVTUNE_VERSION "0.0.0"
#endif
#ifndef AUVTUNE_GIT_REVISION
#define AUVTUNE_GIT_REVISION "unknown"
#endif

namespace auv {

const char* ToolVersion() { return AUVTUNE_VERSION; }
const char* GitRevision() { return AUVTUNE_GIT_REVISION; }

std::string Fnv1aHex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void StampReport(const std::string& kind, const std::string& resolved_config, double wall_time_s,
                 nlohmann::json* report) {
  nlohmann::json& j = *report;
  j["schema_version"] = kReportSchemaVersion;
  j["tool"] = "auvtune";
  j["tool_version"] = ToolVersion();
  j["git_revision"] = GitRevision();
  j["report"] = kind;
  j["config_hash"] = Fnv1aHex(resolved_config);
  j["wall_time_s"] = wall_time_s;
}

}  // namespace auv
