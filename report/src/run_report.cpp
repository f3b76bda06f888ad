#include "auv/report/run_report.hpp"

#include <cmath>
#include <cstdio>

#include "auv/config_io.hpp"
#include "auv/report/stamp.hpp"

namespace auv::report {

using io::Json;

std::string ResolvedRunConfig(const eval::LabelledRun& r) {
  return ScenarioJson(r.believed).Dump() + r.controller->name + GainsJson(*r.controller, *r.gains).Dump();
}

Json RunReportJson(const eval::LabelledRun& r) {
  Json j = Json::Object();
  StampReport("run", ResolvedRunConfig(r), r.wall_time_s, &j);
  j["scenario"] = ScenarioJson(r.believed);
  j["controller"] = Json(r.controller->name);
  j["label"] = Json(r.label.empty() ? r.controller->name : r.label);
  j["gains"] = GainsJson(*r.controller, *r.gains);
  j["gains_source"] = Json(r.gains_source);
  j["outcome"] = Json(OutcomeName(r.outcome));
  j["diverged"] = Json(r.outcome != Outcome::kCompleted);
  j["message"] = Json(r.message);
  j["t_end"] = Json(r.t_end);
  j["metrics"] = MetricsJson(r.metrics);
  // per leg: its times and track metrics (null where the run did not reach it)
  Json legs = Json::Array();
  auto num = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  for (const LegMetrics& l : r.legs) {
    legs.Push(Json::Object({{"name", Json(l.name)},
                            {"t0", num(l.t0)},
                            {"t1", num(l.t1)},
                            {"samples", Json(l.samples)},
                            {"cross_track_rms", num(l.cross_track_rms)},
                            {"cross_track_max", num(l.cross_track_max)},
                            {"along_track_rms", num(l.along_track_rms)},
                            {"along_track_max", num(l.along_track_max)},
                            {"depth_error_rms", num(l.depth_error_rms)},
                            {"depth_error_max", num(l.depth_error_max)}}));
  }
  j["legs"] = legs;
  return j;
}

std::string MetricsTable(const std::vector<eval::LabelledRun>& records) {
  char cell[64];
  std::string out;
  std::snprintf(cell, sizeof(cell), "%-10s %-14s", "scenario", "control");
  out += cell;
  for (const MetricInfo& m : MetricTable()) {
    std::snprintf(cell, sizeof(cell), " %12s", (std::string(m.name) + "[" + m.unit + "]").c_str());
    out += cell;
  }
  out += "  outcome\n";
  for (const eval::LabelledRun& r : records) {
    std::snprintf(cell,
                  sizeof(cell),
                  "%-10s %-14s",
                  r.believed.name.c_str(),
                  (r.label.empty() ? r.controller->name : r.label).c_str());
    out += cell;
    for (const MetricInfo& m : MetricTable()) {
      std::snprintf(cell, sizeof(cell), " %12s", FormatFixed(m.Of(r.metrics), m.decimals).c_str());
      out += cell;
    }
    out += std::string("  ") + OutcomeName(r.outcome) + "\n";
  }
  return out;
}

}  // namespace auv::report
