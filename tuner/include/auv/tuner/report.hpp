#pragma once
/// @file report.hpp
/// Run records and their JSON / text renderings (the machine-readable reports CI gates on).

#include <string>
#include <vector>

#include "auv/simulator.hpp"

namespace auv {

/// One finished run: what was simulated with what, and how it ended.
struct RunRecord {
  std::string scenario;       // scenario name
  std::string scenario_json;  // the resolved scenario (ScenarioToJson)
  std::string controller;     // controller name
  std::string label;          // row name in a suite (default: the controller name)
  std::string gains_json;     // the effective gains
  std::string gains_source;   // file or "defaults"
  Outcome outcome{Outcome::kCompleted};
  std::string message;        // divergence reason
  double t_end{0};            // s
  Metrics metrics;
  double wall_time_s{0};      // s, wall-clock time of the simulation
};

/// JSON text of one run: {"tool", "version", "scenario", "controller", "gains", "outcome", "metrics", ...}.
std::string RunReportJson(const RunRecord& record);
/// `x` with `prec` decimals, or "-" when it is not finite (a metric that does not exist).
std::string FixedOrDash(double x, int prec);
/// Fixed-width text table of runs (one row per run).
std::string MetricsTable(const std::vector<RunRecord>& records);

}  // namespace auv
