#include "auv/report/paired.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auv/report/stamp.hpp"

namespace auv::report {

using io::Json;

namespace {

double Median(std::vector<double> x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

std::string LabelOf(const eval::LabelledRun& r) { return r.label.empty() ? r.controller->name : r.label; }

}  // namespace

std::vector<std::string> SuiteLabels(const eval::CompareResult& result) {
  std::vector<std::string> labels;
  for (const eval::TableResult& t : result.tables) {
    for (const eval::LabelledRun& r : t.runs) {
      if (std::find(labels.begin(), labels.end(), LabelOf(r)) == labels.end()) labels.push_back(LabelOf(r));
    }
  }
  return labels;
}

std::vector<PairedComparison> PairedComparisons(const eval::CompareResult& result) {
  const std::vector<std::string> labels = SuiteLabels(result);
  std::vector<PairedComparison> out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      PairedComparison pc{labels[i], labels[j], {}};
      for (const MetricInfo& m : MetricTable()) {
        PairedMetric pm{m.name};
        std::vector<double> diffs;
        for (const eval::TableResult& t : result.tables) {
          const eval::LabelledRun* a = t.Find(labels[i]);
          const eval::LabelledRun* b = t.Find(labels[j]);
          if (!a || !b) continue;
          const double x = m.Of(a->metrics), y = m.Of(b->metrics);
          if (!std::isfinite(x) || !std::isfinite(y)) continue;
          ++pm.scenarios;
          pm.a_better += x < y;
          pm.b_better += y < x;
          pm.ties += x == y;
          diffs.push_back(x - y);
        }
        pm.median_difference = Median(diffs);
        pc.metrics.push_back(pm);
      }
      out.push_back(pc);
    }
  }
  return out;
}

Json PairedJson(const std::string& suite, const eval::CompareResult& result) {
  Json j = Json::Object();
  std::string resolved = suite;
  for (const eval::TableResult& t : result.tables) resolved += "|" + t.scenario->table;
  StampReport("paired", resolved, 0.0, &j);
  j.Erase("git_revision");  // deterministic: depends only on the tables
  j.Erase("wall_time_s");
  j["suite"] = Json(suite);
  Json scenarios = Json::Array();
  for (const eval::TableResult& t : result.tables) scenarios.Push(Json(t.scenario->table));
  j["scenarios"] = scenarios;
  j["labels"] = Json(SuiteLabels(result));
  j["pairs"] = Json::Array();
  for (const PairedComparison& pc : PairedComparisons(result)) {
    Json metrics = Json::Object();
    for (const PairedMetric& pm : pc.metrics) {
      metrics[pm.metric] = Json::Object(
          {{"scenarios", Json(pm.scenarios)},
           {"a_better", Json(pm.a_better)},
           {"b_better", Json(pm.b_better)},
           {"ties", Json(pm.ties)},
           {"median_difference", std::isfinite(pm.median_difference) ? Json(pm.median_difference) : Json(nullptr)}});
    }
    j["pairs"].Push(Json::Object({{"a", Json(pc.a)}, {"b", Json(pc.b)}, {"metrics", metrics}}));
  }
  return j;
}

std::string PairedMarkdown(const std::string& suite, const eval::CompareResult& result) {
  std::string md =
      "# Suite " + suite + ": paired comparison over its " + std::to_string(result.tables.size()) + " scenarios\n\n";
  md +=
      "For each pair of labels A and B and each metric: the scenarios where both have a value, on how many A is "
      "lower (every metric is lower-is-better), on how many B is, and the median of the paired differences A - B "
      "(negative: A better).\n";
  for (const PairedComparison& pc : PairedComparisons(result)) {
    md += "\n## " + pc.a + " (A) against " + pc.b + " (B)\n\n";
    md += "| metric | scenarios | A better | B better | ties | median A - B |\n|---|---:|---:|---:|---:|---:|\n";
    for (const PairedMetric& pm : pc.metrics) {
      const MetricInfo* m = FindMetric(pm.metric);
      md += "| " + pm.metric + " [" + m->unit + "] | " + std::to_string(pm.scenarios) + " | " +
            std::to_string(pm.a_better) + " | " + std::to_string(pm.b_better) + " | " + std::to_string(pm.ties) +
            " | " + FormatSignificant(pm.median_difference, 4) + " |\n";
    }
  }
  return md;
}

}  // namespace auv::report
