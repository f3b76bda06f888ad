#include "auv/report/check.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "auv/fields.hpp"
#include "auv/io/field_io.hpp"
#include "auv/io/json.hpp"
#include "auv/metrics.hpp"
#include "auv/report/schema.hpp"
#include "auv/simulator.hpp"

namespace auv::report {
namespace {

using io::Json;
using io::JsonView;

// one comparable quantity: a number, null (does not exist) or an outcome string
using Quantities = std::vector<std::pair<std::string, JsonView>>;

// the channels of a fit report (residual_rms, prediction_error_rms)
constexpr const char* kFitChannels[] = {"theta", "psi", "u", "v", "w", "q", "r"};

// metrics are magnitudes: a negative one is a damaged report, not an improvement
void CheckMagnitude(const std::string& file, const std::string& path, JsonView v) {
  if (v.is_number() && v.number() < 0)
    throw ConfigError(file, path, v.Shown(), "must be >= 0 (every metric is a magnitude)");
}

void AddMetrics(
    const std::string& file, const std::string& json_path, const std::string& prefix, JsonView entry, Quantities* q) {
  q->emplace_back(prefix + "/outcome", entry.member("outcome"));
  for (const auto& [name, value] : entry.member("metrics").members()) {
    if (name == "samples") continue;  // a count, not a quality
    CheckMagnitude(file, json_path + "/metrics/" + name, value);
    q->emplace_back(prefix + "/" + name, value);
  }
}

Quantities Extract(JsonView j, const std::string& file) {
  const std::string kind = j.member("report").string();
  Quantities q;
  if (kind == "run") {
    AddMetrics(file, "", j.member("scenario").member("name").string() + "/" + j.member("controller").string(), j, &q);
  } else if (kind == "compare") {
    // a run is named by its "label" when it has one (e.g. tuned gains beside the paper's), else by its controller
    std::set<std::string> seen;
    const JsonView runs = j.member("runs");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const JsonView run = runs[i];
      const std::string id =
          run.member("label").is_string() ? run.member("label").string() : run.member("controller").string();
      if (!seen.insert(id).second) {
        throw ConfigError(file,
                          "/runs/" + std::to_string(i) + "/label",
                          "\"" + id + "\"",
                          "a run of this table is listed twice (labels must be unique)");
      }
      AddMetrics(file, "/runs/" + std::to_string(i), j.member("table").string() + "/" + id, run, &q);
    }
  } else if (kind == "tune") {
    const JsonView conv = j.member("convergence");
    q.emplace_back("best_objective", conv.size() ? conv[conv.size() - 1].member("best_objective") : JsonView());
    for (const char* section : {"training", "validation"}) {
      const JsonView set = j.member(section);
      // each scenario holds one run per gain set; the tuned gains' run is the one compared
      for (std::size_t i = 0; i < set.size(); ++i) {
        const JsonView s = set[i];
        const bool tuned = s.member("tuned").exists();
        AddMetrics(file,
                   "/" + std::string(section) + "/" + std::to_string(i) + (tuned ? "/tuned" : ""),
                   std::string(section) + "/" + s.member("scenario").string(),
                   tuned ? s.member("tuned") : s,
                   &q);
      }
    }
  } else if (kind == "evaluate") {
    // per gain set: its objective on each set, then every run of it
    const JsonView gains = j.member("gains");
    for (std::size_t g = 0; g < gains.size(); ++g) {
      const std::string label = gains[g].member("label").string();
      for (const char* section : {"training", "validation"}) {
        if (gains[g].member(section).exists()) {
          q.emplace_back(label + "/" + section + "/objective", gains[g].member(section).member("objective"));
        }
        const JsonView set = j.member(section);
        for (std::size_t i = 0; i < set.size(); ++i) {
          AddMetrics(file,
                     "/" + std::string(section) + "/" + std::to_string(i) + "/" + label,
                     label + "/" + section + "/" + set[i].member("scenario").string(),
                     set[i].member(label),
                     &q);
        }
      }
    }
  } else if (kind == "fit") {
    for (const auto& [ch, v] : j.member("residual_rms").members()) {
      CheckMagnitude(file, "/residual_rms/" + ch, v);
      q.emplace_back("residual_rms/" + ch, v);
    }
    const JsonView pe = j.member("validation").member("prediction_error_rms");
    for (const auto& [ch, v] : pe.members()) {
      CheckMagnitude(file, "/validation/prediction_error_rms/" + ch, v);
      q.emplace_back("validation/prediction_error_rms/" + ch, v);
    }
  } else if (kind == "campaign") {
    // per entry: its divergence rate and each statistic of each summarised metric (the point values)
    const JsonView entries = j.member("entries");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const JsonView e = entries[i];
      const std::string label = e.member("label").string();
      q.emplace_back(label + "/divergence_rate", e.member("divergence_rate").member("value"));
      for (const auto& [metric, v] : e.member("metrics").members()) {
        for (const char* stat : {"mean", "median", "p90", "p99", "worst", "cvar"}) {
          q.emplace_back(label + "/" + metric + "/" + stat, v.member(stat).member("value"));
        }
      }
    }
  } else {
    throw ConfigError(
        file,
        "/report",
        "\"" + kind + "\"",
        "check compares run, compare, tune, evaluate, fit and campaign reports; bench timings depend on the "
        "machine");
  }
  return q;
}

// the thing a report is of: its table (compare), its job (tune); "" when any two of its kind compare
std::string Subject(JsonView j, std::string* path) {
  const std::string kind = j.member("report").string();
  if (kind == "compare") {
    *path = "/table";
    return j.member("table").string();
  }
  if (kind == "tune" || kind == "evaluate") {
    *path = "/job/name";
    return j.member("job").member("name").string();
  }
  if (kind == "campaign") {
    *path = "/name";
    return j.member("name").string();
  }
  return "";
}

struct Tolerances {
  ToleranceFile file;
  // exact key first, then each path component from the last (the metric name) to the first
  Tolerance For(const std::string& key) const {
    if (auto it = file.metrics.find(key); it != file.metrics.end()) return it->second;
    std::string rest = key;
    while (!rest.empty()) {
      const std::size_t slash = rest.rfind('/');
      const std::string part = slash == std::string::npos ? rest : rest.substr(slash + 1);
      if (auto it = file.metrics.find(part); it != file.metrics.end()) return it->second;
      if (slash == std::string::npos) break;
      rest = rest.substr(0, slash);
    }
    return file.fallback;
  }
};

Tolerances ParseTolerances(const std::string& text, const std::string& name) {
  Tolerances t;
  if (text.empty()) return t;
  const Json doc = io::ParseJson(text, name);
  io::ReadStruct(doc, {name, ""}, &t.file);
  return t;
}

// a tolerance must name something: a metric, a fit channel, best_objective, or (a part of) a key
void CheckToleranceNames(const Tolerances& tols, const Quantities& baseline, const std::string& file) {
  std::set<std::string> known = {"best_objective", "outcome", "residual_rms", "prediction_error_rms"};
  for (const MetricInfo& m : MetricTable()) known.insert(m.name);
  for (const char* ch : kFitChannels) known.insert(ch);
  for (const auto& [key, value] : baseline) {
    known.insert(key);
    std::size_t a = 0;
    while (a <= key.size()) {
      const std::size_t b = std::min(key.find('/', a), key.size());
      known.insert(key.substr(a, b - a));
      known.insert(key.substr(0, b));
      a = b + 1;
    }
  }
  for (const auto& [name, tol] : tols.file.metrics) {
    if (!known.count(name)) {
      throw ConfigError(file, "/metrics/" + name, "", "names no metric, channel or quantity of the baseline (a typo?)");
    }
  }
}

std::string Show(JsonView v) {
  if (!v.exists() || v.is_null()) return "null";
  if (v.is_string()) return v.string();
  if (v.is_number()) return FormatSignificant(v.number(), 10);
  return v.Shown();
}

CheckRow Compare(const std::string& key, JsonView base, const JsonView* value, const Tolerances& tols) {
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
  const JsonView v = *value;
  row.value = Show(v);
  if (base.is_string() || v.is_string()) {  // outcomes
    if (base == v) return row;
    const std::string completed = OutcomeName(Outcome::kCompleted);
    const bool was_ok = base.is_string() && base.string() == completed;
    const bool is_ok = v.is_string() && v.string() == completed;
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
  const double b = base.number(), x = v.number();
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
  const Json r = ReadReport(report, report_name);
  const Json b = ReadReport(baseline, baseline_name);
  CheckResult out;
  out.kind = r.member("report").string();
  if (b.member("report") != r.member("report")) {
    throw ConfigError(report_name,
                      "/report",
                      r.member("report").Shown(),
                      "must be of the baseline's kind " + b.member("report").Shown() + " (" + baseline_name + ")");
  }
  std::string path;
  const std::string subject = Subject(r, &path), base_subject = Subject(b, &path);
  if (subject != base_subject) {
    throw ConfigError(
        report_name,
        path,
        "\"" + subject + "\"",
        "must be the baseline's \"" + base_subject + "\" (" + baseline_name + "): the reports are of different things");
  }
  const Quantities rq = Extract(r, report_name);
  const Quantities bq = Extract(b, baseline_name);
  CheckToleranceNames(tols, bq, tolerance_name);
  std::map<std::string, JsonView> in_report;
  for (const auto& [k, v] : rq) in_report[k] = v;
  std::set<std::string> in_baseline;
  for (const auto& [k, v] : bq) {
    in_baseline.insert(k);
    const auto it = in_report.find(k);
    out.rows.push_back(Compare(k, v, it == in_report.end() ? nullptr : &it->second, tols));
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
  if (r.member("config_hash") != b.member("config_hash")) {
    out.notes.push_back("the configuration hash differs from the baseline's (" + r.member("config_hash").string() +
                        " vs " + b.member("config_hash").string() + "): the runs are not of the same configuration");
  }
  return out;
}

std::string ToleranceFieldReference() {
  return io::FieldDocs(
      "Tolerance files (`auvtune check --tolerance`, `results/baselines/tolerance.json`)",
      "All fields optional. A quantity regresses when value - baseline > absolute + relative |baseline|.",
      ToleranceFile{});
}

std::string CheckTable(const CheckResult& result, bool all_rows) {
  auto word = [](CheckStatus s) {
    switch (s) {
      case CheckStatus::kSame:
        return "same";
      case CheckStatus::kBetter:
        return "better";
      case CheckStatus::kWorseWithinTolerance:
        return "worse (within tolerance)";
      case CheckStatus::kRegression:
        return "REGRESSION";
      case CheckStatus::kNew:
        return "new";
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
    if (std::isfinite(row.relative_change))
      std::snprintf(change, sizeof(change), "%+.3g%%", 100.0 * row.relative_change);
    std::snprintf(line,
                  sizeof(line),
                  "%-34s %18s %18s %10s  %s%s%s\n",
                  row.key.c_str(),
                  row.baseline.c_str(),
                  row.value.c_str(),
                  change,
                  word(row.status),
                  row.note.empty() ? "" : ": ",
                  row.note.c_str());
    out += line;
  }
  for (const std::string& n : result.notes) out += "note: " + n + "\n";
  std::snprintf(line,
                sizeof(line),
                "%s report: %zu quantities, %d regressions, %d improvements beyond tolerance%s\n",
                result.kind.c_str(),
                result.rows.size(),
                result.regressions,
                result.improvements,
                all_rows || same == 0 ? "" : (", " + std::to_string(same) + " unchanged rows not shown").c_str());
  out += line;
  return out;
}

}  // namespace auv::report
