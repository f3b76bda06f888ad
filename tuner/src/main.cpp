// auvtune: tune, compare and benchmark trajectory-tracking controllers for torpedo AUVs.
//
// Exit codes: 0 success; 2 bad input (config, arguments); 3 a run diverged; 1 any other failure.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>

#include <unistd.h>

#include "auv/config_io.hpp"
#include "auv/file_io.hpp"
#include "auv/scenario.hpp"
#include "auv/simulator.hpp"
#include "auv/tuner/compare.hpp"
#include "auv/tuner/plot.hpp"
#include "auv/tuner/report.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;

// prints "label  42 %" on stderr, overwriting the line, when enabled
class Progress {
 public:
  Progress(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}
  void operator()(double f) const {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s %3.0f %%", label_.c_str(), 100.0 * f);
    if (f >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
};

// an output path must be in an existing folder: checked before any work is done
void CheckOutputPath(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw auv::ConfigError("", option, path, "the output folder " + parent.string() + " does not exist");
  }
  if (fs::is_directory(path)) throw auv::ConfigError("", option, path, "is a folder, not a file name");
}

struct RunArgs {
  std::string scenario{"table1"};
  std::string controller{"los_pid"};
  std::string gains;
  std::string log;
  std::string report;
  std::string plot;
  int log_every{1};
  bool progress{false};
  bool quiet{false};
};

int Run(const RunArgs& a) {
  CheckOutputPath("--log", a.log);
  CheckOutputPath("--report", a.report);
  CheckOutputPath("--plot", a.plot);
  const auv::Scenario sc = auv::LoadScenario(a.scenario);
  auv::ControllerInstance ci = auv::MakeController(a.controller, a.gains, sc);
  const auv::Plant plant(auv::VehicleModel(sc.vehicle), auv::Current(sc.current));
  const auv::Trajectory traj(sc.trajectory);

  const Progress progress(sc.name + "/" + ci.name, a.progress || (!a.quiet && ::isatty(2)));
  auv::SimOptions opt;
  opt.record_log = !a.log.empty() || !a.plot.empty();
  opt.log_every = a.log_every;
  if (progress.enabled()) opt.progress = [&progress](double f) { progress(f); };

  const auto t0 = std::chrono::steady_clock::now();
  const auv::RolloutResult res =
      auv::Simulate(plant, ci.controller.get(), traj, sc.sim, sc.initial.ToState(), sc.metrics, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  auv::RunRecord rec;
  rec.scenario = sc.name;
  rec.scenario_json = auv::ScenarioToJson(sc);
  rec.controller = ci.name;
  rec.gains_json = ci.gains_json;
  rec.gains_source = ci.gains_source;
  rec.outcome = res.outcome;
  rec.message = res.message;
  rec.t_end = res.t_end;
  rec.metrics = res.metrics;
  rec.wall_time_s = wall;

  if (!a.log.empty()) auv::WriteFileAtomically(a.log, auv::LogToCsv(res.log));
  if (!a.plot.empty()) {
    auv::WriteFileAtomically(a.plot, auv::PlotSvg(res.log, auv::DefaultPanels(), sc.name + " / " + ci.name + " (" +
                                                                                     auv::OutcomeName(res.outcome) + ")"));
  }
  if (!a.report.empty()) auv::WriteFileAtomically(a.report, auv::RunReportJson(rec));
  std::cout << auv::MetricsTable({rec});
  if (res.diverged()) {
    std::cout << "diverged: " << res.message << "\n";
    return kExitDiverged;
  }
  return 0;
}

struct PlotArgs {
  std::string log;
  std::string out;
  std::string columns;
  std::string title;
};

int Plot(const PlotArgs& a) {
  CheckOutputPath("--out", a.out);
  std::ifstream in(a.log, std::ios::binary);
  if (!in) throw auv::ConfigError(a.log, "", "", "cannot open log file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const auv::Log log = auv::LogFromCsv(ss.str(), a.log);
  const auto panels = a.columns.empty() ? auv::DefaultPanels() : auv::PanelsFromSpec(a.columns);
  std::string svg;
  try {
    svg = auv::PlotSvg(log, panels, a.title.empty() ? a.log : a.title);
  } catch (const std::out_of_range& e) {
    throw auv::ConfigError(a.log, a.columns.empty() ? "(default panels)" : "--columns", a.columns, e.what());
  }
  const std::string out = a.out.empty() ? a.log + ".svg" : a.out;
  auv::WriteFileAtomically(out, svg);
  std::cout << "wrote " << out << "\n";
  return 0;
}

struct CompareArgs {
  std::string suite{"paper"};
  std::string out{"results"};
  int jobs{0};
  bool figures{false};
  bool progress{false};
  bool quiet{false};
};

int Compare(const CompareArgs& a) {
  namespace fs = std::filesystem;
  const auv::Suite suite = auv::LoadSuite(a.suite);  // reads and validates every referenced file
  const bool show = a.progress || (!a.quiet && ::isatty(2));
  auv::CompareOptions opt;
  opt.jobs = a.jobs;
  opt.log_every = a.figures ? 20 : 0;
  if (show) {
    opt.progress = [](int done, int total) {
      std::fprintf(stderr, "\rcompare: %d/%d runs", done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  }
  const auv::CompareResult res = auv::RunSuite(suite, opt);
  // render everything first, then write: a failure leaves no partial set of files
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<auv::RunRecord> all;
  for (const auv::TableResult& t : res.tables) {
    const std::string stem = (fs::path(a.out) / t.scenario->table).string();
    files.emplace_back(stem + ".md", auv::TableMarkdown(suite, t));
    files.emplace_back(stem + ".json", auv::TableJson(suite, t, res));
    all.insert(all.end(), t.runs.begin(), t.runs.end());
    if (a.figures) {
      for (std::size_t i = 0; i < t.runs.size(); ++i) {
        const auv::RunRecord& r = t.runs[i];
        files.emplace_back((fs::path(a.out) / "figures" / (t.scenario->table + "_" + r.controller + ".svg")).string(),
                           auv::PlotSvg(t.logs[i], auv::DefaultPanels(),
                                        t.scenario->table + " / " + r.controller + " (" + auv::OutcomeName(r.outcome) + ")",
                                        1000));
      }
    }
  }
  std::error_code ec;
  fs::create_directories(a.figures ? fs::path(a.out) / "figures" : fs::path(a.out), ec);
  if (ec) throw std::runtime_error(a.out + ": cannot create the output folder");
  for (const auto& [path, text] : files) auv::WriteFileAtomically(path, text);
  std::cout << auv::MetricsTable(all);
  std::printf("suite %s: %zu runs on %d threads in %.2f s; wrote", suite.name.c_str(), all.size(), res.jobs,
              res.wall_time_s);
  for (const auto& f : files) std::printf(" %s", f.first.c_str());
  std::printf("\n");
  bool diverged = false;
  for (const auv::RunRecord& r : all) diverged = diverged || r.outcome != auv::Outcome::kCompleted;
  return diverged ? kExitDiverged : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"auvtune: tune, compare and benchmark trajectory-tracking controllers for underactuated "
               "torpedo AUVs (Zhang et al., JMSE 2024, 12, 1643)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "auvtune 0.1.0");

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate one controller on one scenario and print its metrics");
  run_cmd->add_option("scenario", run.scenario,
                      "Scenario JSON file, or the name of an embedded scenario (table1, table2)")
      ->capture_default_str();
  run_cmd->add_option("--controller,-c", run.controller, "Controller: " + [] {
    std::string s;
    for (const auto& n : auv::ControllerNames()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }())->capture_default_str();
  run_cmd->add_option("--gains,-g", run.gains, "Gains JSON file (default: the controller's built-in gains)");
  run_cmd->add_option("--log", run.log, "Write the control-rate log as CSV to this file");
  run_cmd->add_option("--log-every", run.log_every, "Keep one log row every N control steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run_cmd->add_option("--plot", run.plot, "Write an SVG figure (track, depth, error, inputs) to this file");
  run_cmd->add_option("--report", run.report, "Write a JSON report (metrics, scenario, gains, outcome, wall time)");
  run_cmd->add_flag("--progress", run.progress, "Show progress on stderr even when it is not a terminal");
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress output");

  CompareArgs cmp;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "Run every controller of a suite on every scenario in parallel; write Markdown and JSON tables");
  compare_cmd->add_option("suite", cmp.suite, "Suite JSON file, or the name of an embedded suite (paper)")
      ->capture_default_str();
  compare_cmd->add_option("--out,-o", cmp.out, "Output folder for TABLE.md and TABLE.json")->capture_default_str();
  compare_cmd->add_option("--jobs,-j", cmp.jobs, "Worker threads (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  compare_cmd->add_flag("--figures", cmp.figures, "Also write OUT/figures/TABLE_CONTROLLER.svg for every run");
  compare_cmd->add_flag("--progress", cmp.progress, "Show progress on stderr even when it is not a terminal");
  compare_cmd->add_flag("--quiet,-q", cmp.quiet, "No progress output");

  PlotArgs plot;
  CLI::App* plot_cmd = app.add_subcommand("plot", "Plot a CSV log as SVG: track, depth, error, inputs, or chosen columns");
  plot_cmd->add_option("log", plot.log, "CSV log written by `auvtune run --log`")->required();
  plot_cmd->add_option("--out,-o", plot.out, "SVG file (default: LOG.svg)");
  plot_cmd->add_option("--columns", plot.columns,
                       "Panels of columns against time: \"a,b;c\" gives two panels (e.g. \"rho1_1,y1_1;xi1_2\")");
  plot_cmd->add_option("--title", plot.title, "Figure title");

  CLI::App* fields_cmd = app.add_subcommand("fields", "Print the reference of every configuration field (Markdown)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*run_cmd) return Run(run);
    if (*compare_cmd) return Compare(cmp);
    if (*plot_cmd) return Plot(plot);
    if (*fields_cmd) {
      std::cout << auv::FieldReferenceMarkdown();
      return 0;
    }
  } catch (const auv::ConfigError& e) {
    std::cerr << "auvtune: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "auvtune: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
