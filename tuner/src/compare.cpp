#include "auv/tuner/compare.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>

#include "auv/config_io.hpp"
#include "auv/tuner/parallel.hpp"
#include "auv/tuner/report_stamp.hpp"

namespace auv {
namespace {

using nlohmann::json;

std::string Fmt(double x, int prec) {
  if (!std::isfinite(x)) return "–";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.*f", prec, x);
  return buf;
}

std::string Percent(double x) {
  if (!std::isfinite(x)) return "–";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%+.1f %%", x);
  return buf;
}

double Change(double value, double baseline) { return 100.0 * (value - baseline) / baseline; }

const char* kMetrics[] = {"e_l", "e_b", "E_2", "L2_tau1", "L2_tau23"};
const int kPrecision[] = {4, 4, 4, 2, 2};

std::string DisplayName(const std::string& c) {
  static const char* const kNames[][2] = {{"gappc", "GAPPC"}, {"ppc", "PPC"}, {"dcarc", "DCARC"}, {"los_pid", "LOS-PID"}};
  for (const auto& n : kNames) {
    if (c == n[0]) return n[1];
  }
  // a suite label "<controller>_<variant>" reads "CONTROLLER (variant)"
  for (const auto& n : kNames) {
    const std::string prefix = std::string(n[0]) + "_";
    if (c.rfind(prefix, 0) == 0 && c.size() > prefix.size()) return std::string(n[1]) + " (" + c.substr(prefix.size()) + ")";
  }
  return c;
}

// evaluates a rank claim on a set of values; returns -1 if some value is missing
int RankHolds(const RankClaim& c, const std::function<double(const std::string&)>& value) {
  const double mine = value(c.controller);
  if (!std::isfinite(mine)) return -1;
  for (const std::string& other : c.among) {
    if (other == c.controller) continue;
    const double v = value(other);
    if (!std::isfinite(v)) return -1;
    if (c.highest ? !(mine > v) : !(mine < v)) return 0;
  }
  return 1;
}

// a published improvement evaluated on the paper's table and on our runs (NaN: not computable)
struct ImprovementRow {
  const ImprovementClaim* claim;
  double paper_table;  // %
  double ours;         // %
};

// a rank claim evaluated on both (-1: not computable, 0: fails, 1: holds)
struct ClaimRow {
  const RankClaim* claim;
  int paper;
  int ours;
};

double PaperValue(const SuiteScenario& ss, const std::string& controller, const std::string& metric) {
  const auto it = ss.paper.find(controller);
  return it == ss.paper.end() ? NAN : PaperByName(it->second, metric);
}

double OurValue(const TableResult& table, const std::string& controller, const std::string& metric) {
  const RunRecord* r = table.Find(controller);
  return r ? MetricByName(r->metrics, metric) : NAN;
}

std::vector<ImprovementRow> EvaluateImprovements(const TableResult& table) {
  const SuiteScenario& ss = *table.scenario;
  std::vector<ImprovementRow> rows;
  for (const ImprovementClaim& c : ss.improvements) {
    rows.push_back({&c, Change(PaperValue(ss, c.controller, c.metric), PaperValue(ss, c.baseline, c.metric)),
                    Change(OurValue(table, c.controller, c.metric), OurValue(table, c.baseline, c.metric))});
  }
  return rows;
}

std::vector<ClaimRow> EvaluateClaims(const TableResult& table) {
  const SuiteScenario& ss = *table.scenario;
  std::vector<ClaimRow> rows;
  for (const RankClaim& c : ss.claims) {
    rows.push_back({&c, RankHolds(c, [&](const std::string& n) { return PaperValue(ss, n, c.metric); }),
                    RankHolds(c, [&](const std::string& n) { return OurValue(table, n, c.metric); })});
  }
  return rows;
}

}  // namespace

const RunRecord* TableResult::Find(const std::string& controller) const {
  for (const RunRecord& r : runs) {
    if (r.label == controller) return &r;
  }
  return nullptr;
}

CompareResult RunSuite(const Suite& suite, const CompareOptions& options) {
  struct Task {
    std::size_t table;
    std::unique_ptr<Controller> controller;
    RunRecord record;
    Log log;
  };
  const auto t0 = std::chrono::steady_clock::now();
  CompareResult out;
  std::vector<Task> tasks;
  // build every controller first: bad gains fail before any work is done
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) {
    const Scenario& sc = suite.scenarios[s].scenario;
    for (const SuiteController& c : suite.controllers) {
      // an entry may carry its own nominal model (the controller's belief; the plant is unchanged)
      Scenario believed = sc;
      if (c.has_nominal) believed.nominal = c.nominal;
      ControllerInstance ci = MakeController(c.name, c.gains_path, believed);
      Task t;
      t.table = s;
      t.controller = std::move(ci.controller);
      t.record.scenario = sc.name;
      t.record.scenario_json = ScenarioToJson(believed);
      t.record.controller = ci.name;
      t.record.label = c.label.empty() ? ci.name : c.label;
      t.record.gains_json = ci.gains_json;
      t.record.gains_source = ci.gains_source;
      tasks.push_back(std::move(t));
    }
  }
  const int jobs = std::min(ResolveThreads(options.jobs), static_cast<int>(std::max<std::size_t>(1, tasks.size())));
  out.jobs = jobs;
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  std::vector<std::string> errors(tasks.size());
  ParallelFor(static_cast<int>(tasks.size()), jobs, [&](int i) {
    Task& t = tasks[i];
    try {
      const Scenario& sc = suite.scenarios[t.table].scenario;
      const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
      const Trajectory traj(sc.trajectory);
      const auto s0 = std::chrono::steady_clock::now();
      SimOptions sim_opt;
      sim_opt.record_log = options.log_every > 0;
      sim_opt.log_every = std::max(1, options.log_every);
      RolloutResult r = Simulate(plant, t.controller.get(), traj, sc.sim, sc.initial.ToState(), sc.metrics, sim_opt);
      t.log = std::move(r.log);
      t.record.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
      t.record.outcome = r.outcome;
      t.record.message = r.message;
      t.record.t_end = r.t_end;
      t.record.metrics = r.metrics;
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    const int n = ++done;
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(n, static_cast<int>(tasks.size()));
    }
  });
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error("compare: " + e);
  }
  out.tables.resize(suite.scenarios.size());
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) out.tables[s].scenario = &suite.scenarios[s];
  for (Task& t : tasks) {
    out.tables[t.table].runs.push_back(std::move(t.record));
    out.tables[t.table].logs.push_back(std::move(t.log));
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::string TableMarkdown(const Suite& suite, const TableResult& table) {
  const SuiteScenario& ss = *table.scenario;
  std::string md = "# " + ss.title + "\n\n";
  md += "Generated by `auvtune compare` from suite `" + suite.name + "` (" + suite.source + "), scenario `" +
        ss.scenario.name + "` (" + ss.scenario.source + "). Do not edit: rerun the command.\n\n";
  md += "Ours: this build's simulation of the scenario. Paper: the published value. Metrics in m, N and N·m "
        "(SPEC 8); `–` marks a value that does not exist (no published number, or a run that diverged before "
        "the window).\n\n";
  md += "| controller |";
  for (const char* m : kMetrics) md += std::string(" ") + m + " ours | " + m + " paper |";
  md += " outcome |\n|---|";
  for (int i = 0; i < 5; ++i) md += "---:|---:|";
  md += "---|\n";
  for (const RunRecord& r : table.runs) {
    md += "| " + DisplayName(r.label) + " |";
    const auto p = ss.paper.find(r.label);
    for (int i = 0; i < 5; ++i) {
      md += " " + Fmt(MetricByName(r.metrics, kMetrics[i]), kPrecision[i]) + " | " +
            (p == ss.paper.end() ? "–" : Fmt(PaperByName(p->second, kMetrics[i]), kPrecision[i])) + " |";
    }
    md += std::string(" ") + OutcomeName(r.outcome) + " |\n";
  }

  if (!ss.improvements.empty()) {
    md += "\n## The paper's claimed improvements, recomputed\n\n";
    md += "Relative change (value − baseline) / baseline. *Printed*: as stated in the paper's text; "
          "*paper table*: recomputed from the paper's own table; *ours*: recomputed on our numbers.\n\n";
    md += "| comparison | metric | printed | paper table | ours |\n|---|---|---:|---:|---:|\n";
    for (const ImprovementRow& row : EvaluateImprovements(table)) {
      const ImprovementClaim& c = *row.claim;
      md += "| " + DisplayName(c.controller) + " vs " + DisplayName(c.baseline) + " | " + c.metric + " | " +
            Percent(c.paper_percent) + " | " + Percent(row.paper_table) + " | " + Percent(row.ours) + " |\n";
    }
  }
  if (!ss.claims.empty()) {
    md += "\n## The paper's qualitative claims\n\n";
    md += "Each claim compares the paper's three controllers only.\n\n";
    md += "| claim | holds on the paper's numbers | holds on ours | our values |\n|---|---|---|---|\n";
    auto word = [](int h) { return h < 0 ? std::string("n/a") : h ? std::string("yes") : std::string("**no**"); };
    for (const ClaimRow& row : EvaluateClaims(table)) {
      const RankClaim& c = *row.claim;
      std::string values;
      for (const std::string& n : c.among) {
        values += (values.empty() ? "" : ", ") + DisplayName(n) + " " + Fmt(OurValue(table, n, c.metric), 4);
      }
      md += "| " + c.text + " | " + word(row.paper) + " | " + word(row.ours) + " | " + values + " |\n";
    }
  }
  return md;
}

std::string TableJson(const Suite& suite, const TableResult& table, const CompareResult& all) {
  const SuiteScenario& ss = *table.scenario;
  json j;
  // the resolved configuration: the scenario and every controller with its effective gains
  std::string resolved = ScenarioToJson(ss.scenario);
  for (const RunRecord& r : table.runs) resolved += r.controller + r.gains_json;
  StampReport("compare", resolved, all.wall_time_s, &j);
  j["suite"] = suite.name;
  j["suite_source"] = suite.source;
  j["table"] = ss.table;
  j["title"] = ss.title;
  j["scenario"] = json::parse(ScenarioToJson(ss.scenario));
  j["runs"] = json::array();
  for (const RunRecord& r : table.runs) {
    json run = json::parse(RunReportJson(r));
    run.erase("scenario");  // given once above, with the common header
    for (const char* k : {"schema_version", "tool", "tool_version", "git_revision", "report"}) run.erase(k);
    j["runs"].push_back(run);
  }
  json paper_values = json::object();
  for (const auto& [name, row] : ss.paper) {
    paper_values[name] = {{"e_l", row.e_l}, {"e_b", row.e_b}, {"E_2", row.E_2}, {"L2_tau1", row.L2_tau1}, {"L2_tau23", row.L2_tau23}};
  }
  j["paper"] = paper_values;
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  j["improvements"] = json::array();
  for (const ImprovementRow& row : EvaluateImprovements(table)) {
    const ImprovementClaim& c = *row.claim;
    j["improvements"].push_back({{"controller", c.controller},
                                 {"baseline", c.baseline},
                                 {"metric", c.metric},
                                 {"paper_printed_percent", c.paper_percent},
                                 {"paper_table_percent", num(row.paper_table)},
                                 {"ours_percent", num(row.ours)}});
  }
  auto tri = [](int h) { return h < 0 ? json(nullptr) : json(h == 1); };
  j["claims"] = json::array();
  for (const ClaimRow& row : EvaluateClaims(table)) {
    const RankClaim& c = *row.claim;
    j["claims"].push_back({{"text", c.text},
                           {"controller", c.controller},
                           {"metric", c.metric},
                           {"rank", c.highest ? "highest" : "lowest"},
                           {"among", c.among},
                           {"holds_on_paper", tri(row.paper)},
                           {"holds_on_ours", tri(row.ours)}});
  }
  j["suite_wall_time_s"] = all.wall_time_s;
  j["jobs"] = all.jobs;
  return j.dump(2) + "\n";
}

}  // namespace auv
