#include "auv/tuner/check.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "auv/fields.hpp"
#include "auv/tuner/json_schema.hpp"
#include "auv/tuner/report_stamp.hpp"

namespace auv {
namespace {

using nlohmann::json;

// one comparable quantity: a number, null (does not exist) or an outcome string
using Quantities = std::vector<std::pair<std::string, json>>;

json ParseChecked(const std::string& text, const std::string& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw ConfigError(name, "", "", std::string("malformed JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw ConfigError(name, "/", j.dump().substr(0, 40), "a report must be a JSON object");
  // the version first: a report of a newer schema should say so, not fail on some field
  if (!j.contains("schema_version")) {
    throw ConfigError(name, "/schema_version", "", "required field is missing (not an auvtune report of a known schema)");
  }
  const json& v = j["schema_version"];
  if (!v.is_number_integer() || v.get<long long>() != kReportSchemaVersion) {
    throw ConfigError(name, "/schema_version", v.dump(),
                      "unknown schema version: this auvtune reads version " + std::to_string(kReportSchemaVersion));
  }
  ValidateReport(text, name);
  return j;
}

void AddMetrics(const std::string& prefix, const json& entry, Quantities* q) {
  q->emplace_back(prefix + "/outcome", entry["outcome"]);
  for (const auto& [name, value] : entry["metrics"].items()) {
    if (name == "samples") continue;  // a count, not a quality
    q->emplace_back(prefix + "/" + name, value);
  }
}

Quantities Extract(const json& j, const std::string& name) {
  const std::string kind = j["report"].get<std::string>();
  Quantities q;
  if (kind == "run") {
    AddMetrics(j["scenario"]["name"].get<std::string>() + "/" + j["controller"].get<std::string>(), j, &q);
  } else if (kind == "compare") {
    // a run is named by its "label" when it has one (e.g. tuned gains beside the paper's), else by
    // its controller; a repeated name gets "#2", "#3", ... in report order
    std::map<std::string, int> seen;
    for (const json& run : j["runs"]) {
      std::string id = run.contains("label") && run["label"].is_string() ? run["label"].get<std::string>()
                                                                         : run["controller"].get<std::string>();
      if (const int n = ++seen[id]; n > 1) id += "#" + std::to_string(n);
      AddMetrics(j["table"].get<std::string>() + "/" + id, run, &q);
    }
  } else if (kind == "tune") {
    q.emplace_back("best_objective", j["convergence"].back()["best_objective"]);
    for (const char* section : {"training", "validation"}) {
      if (!j.contains(section)) continue;
      // each scenario holds one run per gain set; the tuned gains' run is the one compared
      for (const json& s : j[section]) {
        AddMetrics(std::string(section) + "/" + s["scenario"].get<std::string>(), s.contains("tuned") ? s["tuned"] : s, &q);
      }
    }
  } else if (kind == "fit") {
    for (const auto& [ch, v] : j["residual_rms"].items()) q.emplace_back("residual_rms/" + ch, v);
    if (j.contains("validation") && j["validation"].contains("prediction_error_rms")) {
      for (const auto& [ch, v] : j["validation"]["prediction_error_rms"].items()) {
        q.emplace_back("validation/prediction_error_rms/" + ch, v);
      }
    }
  } else {
    throw ConfigError(name, "/report", "\"" + kind + "\"",
                      "check compares run, compare, tune and fit reports; bench timings depend on the machine");
  }
  return q;
}

Tolerance ReadTolerance(const json& t, const std::string& file, const std::string& path) {
  if (!t.is_object()) throw ConfigError(file, path, t.dump(), "must be an object {\"relative\": r, \"absolute\": a}");
  Tolerance tol;
  for (const auto& [key, v] : t.items()) {
    if (key != "relative" && key != "absolute") throw ConfigError(file, path + "/" + key, v.dump(), "unknown field");
    if (!v.is_number() || !(v.get<double>() >= 0) || !std::isfinite(v.get<double>())) {
      throw ConfigError(file, path + "/" + key, v.dump(), "must be a finite number >= 0");
    }
    (key == "relative" ? tol.relative : tol.absolute) = v.get<double>();
  }
  return tol;
}

struct Tolerances {
  Tolerance fallback;
  std::map<std::string, Tolerance> by_name;
  // exact key first, then each path component from the last (the metric name) to the first
  Tolerance For(const std::string& key) const {
    if (auto it = by_name.find(key); it != by_name.end()) return it->second;
    std::string rest = key;
    while (!rest.empty()) {
      const std::size_t slash = rest.rfind('/');
      const std::string part = slash == std::string::npos ? rest : rest.substr(slash + 1);
      if (auto it = by_name.find(part); it != by_name.end()) return it->second;
      if (slash == std::string::npos) break;
      rest = rest.substr(0, slash);
    }
    return fallback;
  }
};

Tolerances ParseTolerances(const std::string& text, const std::string& file) {
  Tolerances t;
  if (text.empty()) return t;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw ConfigError(file, "", "", std::string("malformed JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw ConfigError(file, "/", "", "a tolerance file must be a JSON object");
  for (const auto& [key, v] : j.items()) {
    if (key == "schema_version") {
      if (v != kReportSchemaVersion) {
        throw ConfigError(file, "/schema_version", v.dump(), "unknown schema version: this auvtune reads version 1");
      }
    } else if (key == "default") {
      t.fallback = ReadTolerance(v, file, "/default");
    } else if (key == "metrics") {
      if (!v.is_object()) throw ConfigError(file, "/metrics", v.dump(), "must be an object of metric name -> tolerance");
      for (const auto& [m, tv] : v.items()) t.by_name[m] = ReadTolerance(tv, file, "/metrics/" + m);
    } else if (key != "$comment") {
      throw ConfigError(file, "/" + key, v.dump(), "unknown field (allowed: schema_version, default, metrics, $comment)");
    }
  }
  return t;
}

std::string Show(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.10g", v.get<double>());
    return buf;
  }
  return v.dump();
}

CheckRow Compare(const std::string& key, const json& base, const json* value, const Tolerances& tols) {
  CheckRow row;
  row.key = key;
  row.baseline = Show(base);
  row.relative_change = NAN;
  if (!value) {
    row.value = "-";
    row.status = CheckStatus::kRegression;
    row.note = "missing from the report";
    return row;
  }
  const json& v = *value;
  row.value = Show(v);
  if (base.is_string() || v.is_string()) {  // outcomes
    if (base == v) return row;
    const bool was_ok = base == "completed", is_ok = v == "completed";
    row.status = was_ok ? CheckStatus::kRegression : is_ok ? CheckStatus::kBetter : CheckStatus::kWorseWithinTolerance;
    row.note = "outcome changed";
    return row;
  }
  if (base.is_null() && v.is_null()) return row;
  if (base.is_null()) {
    row.status = CheckStatus::kBetter;
    row.note = "now exists";
    return row;
  }
  if (v.is_null()) {
    row.status = CheckStatus::kRegression;
    row.note = "no longer exists (null)";
    return row;
  }
  const double b = base.get<double>(), x = v.get<double>();
  if (b != 0) row.relative_change = (x - b) / std::fabs(b);
  if (x == b) return row;
  const Tolerance tol = tols.For(key);
  const double allowed = tol.absolute + tol.relative * std::fabs(b);
  if (x < b) {
    row.status = b - x > allowed ? CheckStatus::kBetter : CheckStatus::kSame;
    if (row.status == CheckStatus::kSame) row.note = "better within tolerance";
  } else {
    row.status = x - b > allowed ? CheckStatus::kRegression : CheckStatus::kWorseWithinTolerance;
  }
  return row;
}

}  // namespace

CheckResult CheckReport(const std::string& report,
                        const std::string& report_name,
                        const std::string& baseline,
                        const std::string& baseline_name,
                        const std::string& tolerance_text,
                        const std::string& tolerance_name) {
  const Tolerances tols = ParseTolerances(tolerance_text, tolerance_name);
  const json r = ParseChecked(report, report_name);
  const json b = ParseChecked(baseline, baseline_name);
  CheckResult out;
  out.kind = r["report"].get<std::string>();
  if (b["report"] != r["report"]) {
    throw ConfigError(report_name, "/report", r["report"].dump(),
                      "must be of the baseline's kind " + b["report"].dump() + " (" + baseline_name + ")");
  }
  const Quantities rq = Extract(r, report_name);
  const Quantities bq = Extract(b, baseline_name);
  std::map<std::string, const json*> in_report;
  for (const auto& [k, v] : rq) in_report[k] = &v;
  std::map<std::string, bool> in_baseline;
  for (const auto& [k, v] : bq) {
    in_baseline[k] = true;
    const auto it = in_report.find(k);
    out.rows.push_back(Compare(k, v, it == in_report.end() ? nullptr : it->second, tols));
  }
  for (const auto& [k, v] : rq) {
    if (in_baseline.count(k)) continue;
    CheckRow row;
    row.key = k;
    row.baseline = "-";
    row.value = Show(v);
    row.relative_change = NAN;
    row.status = CheckStatus::kNew;
    row.note = "not in the baseline";
    out.rows.push_back(row);
  }
  for (const CheckRow& row : out.rows) {
    out.regressions += row.status == CheckStatus::kRegression;
    out.improvements += row.status == CheckStatus::kBetter;
  }
  if (r["config_hash"] != b["config_hash"]) {
    out.notes.push_back("the configuration hash differs from the baseline's (" + r["config_hash"].get<std::string>() +
                        " vs " + b["config_hash"].get<std::string>() + "): the runs are not of the same configuration");
  }
  return out;
}

std::string CheckTable(const CheckResult& result, bool all_rows) {
  auto word = [](CheckStatus s) {
    switch (s) {
      case CheckStatus::kSame: return "same";
      case CheckStatus::kBetter: return "better";
      case CheckStatus::kWorseWithinTolerance: return "worse (within tolerance)";
      case CheckStatus::kRegression: return "REGRESSION";
      case CheckStatus::kNew: return "new";
    }
    return "?";
  };
  std::string out;
  char line[512];
  std::snprintf(line, sizeof(line), "%-34s %18s %18s %10s  %s\n", "quantity", "baseline", "report", "change", "status");
  out += line;
  int same = 0;
  for (const CheckRow& row : result.rows) {
    if (!all_rows && row.status == CheckStatus::kSame) {
      ++same;
      continue;
    }
    char change[32] = "";
    if (std::isfinite(row.relative_change)) std::snprintf(change, sizeof(change), "%+.3g%%", 100.0 * row.relative_change);
    std::snprintf(line, sizeof(line), "%-34s %18s %18s %10s  %s%s%s\n", row.key.c_str(), row.baseline.c_str(),
                  row.value.c_str(), change, word(row.status), row.note.empty() ? "" : ": ", row.note.c_str());
    out += line;
  }
  for (const std::string& n : result.notes) out += "note: " + n + "\n";
  std::snprintf(line, sizeof(line), "%s report: %zu quantities, %d regressions, %d improvements beyond tolerance%s\n",
                result.kind.c_str(), result.rows.size(), result.regressions, result.improvements,
                all_rows || same == 0 ? "" : (", " + std::to_string(same) + " unchanged rows not shown").c_str());
  out += line;
  return out;
}

}  // namespace auv
