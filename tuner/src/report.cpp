#include "auv/tuner/report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "auv/config_io.hpp"
#include "auv/tuner/report_stamp.hpp"

namespace auv {

std::string RunReportJson(const RunRecord& r) {
  using nlohmann::json;
  json j;
  StampReport("run", r.scenario_json + r.controller + r.gains_json, r.wall_time_s, &j);
  j["scenario"] = json::parse(r.scenario_json);
  j["controller"] = r.controller;
  j["label"] = r.label.empty() ? r.controller : r.label;
  j["gains"] = json::parse(r.gains_json);
  j["gains_source"] = r.gains_source;
  j["outcome"] = OutcomeName(r.outcome);
  j["diverged"] = r.outcome != Outcome::kCompleted;
  j["message"] = r.message;
  j["t_end"] = r.t_end;
  j["metrics"] = json::parse(MetricsToJson(r.metrics));
  return j.dump(2) + "\n";
}

std::string FixedOrDash(double x, int prec) {
  if (!std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", prec, x);
  return buf;
}

std::string MetricsTable(const std::vector<RunRecord>& records) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof(line), "%-10s %-14s %9s %9s %9s %10s %10s %9s %9s  %s\n", "scenario", "control", "e_l[m]",
                "e_b[m]", "E_2[m]", "L2tau1[N]", "L2tau23", "max_e[m]", "settle[s]", "outcome");
  out += line;
  for (const RunRecord& r : records) {
    const Metrics& m = r.metrics;
    std::snprintf(line, sizeof(line), "%-10s %-14s %9s %9s %9s %10s %10s %9s %9s  %s\n", r.scenario.c_str(),
                  (r.label.empty() ? r.controller : r.label).c_str(), FixedOrDash(m.e_l, 4).c_str(), FixedOrDash(m.e_b, 4).c_str(), FixedOrDash(m.E_2, 4).c_str(),
                  FixedOrDash(m.L2_tau1, 2).c_str(), FixedOrDash(m.L2_tau23, 2).c_str(), FixedOrDash(m.max_error, 3).c_str(),
                  FixedOrDash(m.settling_time, 1).c_str(), OutcomeName(r.outcome));
    out += line;
  }
  return out;
}

}  // namespace auv
