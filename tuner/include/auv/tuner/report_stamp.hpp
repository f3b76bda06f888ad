#pragma once
/// @file report_stamp.hpp
/// The common header every JSON report of auvtune carries (run, compare, tune, fit, bench), so
/// that `auvtune check` and CI can tell what produced a report and whether two are comparable.

#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace auv {

/// Version of the report schema; bump it when a field changes meaning or is removed.
constexpr int kReportSchemaVersion = 1;

/// auvtune's version string ("0.1.0").
const char* ToolVersion();
/// The git revision the tool was built from ("unknown" outside a git checkout).
const char* GitRevision();

/// 64-bit FNV-1a hash of `text`, as 16 lowercase hex digits (used for the resolved-config hash).
std::string Fnv1aHex(const std::string& text);

/// Adds the common header to `report`: "schema_version", "tool", "tool_version", "git_revision",
/// "report" (= kind: run, compare, tune, fit, bench), "config_hash" (Fnv1aHex of the resolved
/// configuration text) and "wall_time_s".
void StampReport(const std::string& kind, const std::string& resolved_config, double wall_time_s,
                 nlohmann::json* report);

}  // namespace auv
