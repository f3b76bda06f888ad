// `auvtune run`: one controller on one scenario.

#include <chrono>
#include <memory>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "auv/config_io.hpp"
#include "auv/file_io.hpp"
#include "auv/scenario.hpp"
#include "auv/simulator.hpp"
#include "auv/tuner/compare.hpp"
#include "auv/tuner/plot.hpp"
#include "auv/tuner/report.hpp"
#include "cli/command.hpp"

namespace auv::cli {
namespace {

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
  const Scenario sc = LoadScenario(a.scenario);
  ControllerInstance ci = MakeController(a.controller, a.gains, sc);
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  const Trajectory traj(sc.trajectory);

  const Progress progress(sc.name + "/" + ci.name, ShowProgress(a.progress, a.quiet));
  SimOptions opt;
  opt.record_log = !a.log.empty() || !a.plot.empty();
  opt.log_every = a.log_every;
  if (progress.enabled()) opt.progress = [&progress](double f) { progress(f); };

  const auto t0 = std::chrono::steady_clock::now();
  const RolloutResult res =
      Simulate(plant, ci.controller.get(), traj, sc.sim, sc.initial.ToState(), sc.metrics, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  RunRecord rec;
  rec.scenario = sc.name;
  rec.scenario_json = ScenarioToJson(sc);
  rec.controller = ci.name;
  rec.gains_json = ci.gains_json;
  rec.gains_source = ci.gains_source;
  rec.outcome = res.outcome;
  rec.message = res.message;
  rec.t_end = res.t_end;
  rec.metrics = res.metrics;
  rec.wall_time_s = wall;

  if (!a.log.empty()) WriteFileAtomically(a.log, LogToCsv(res.log));
  if (!a.plot.empty()) {
    WriteFileAtomically(a.plot, PlotSvg(res.log, DefaultPanels(), sc.name + " / " + ci.name + " (" +
                                                                                     OutcomeName(res.outcome) + ")"));
  }
  if (!a.report.empty()) WriteFileAtomically(a.report, RunReportJson(rec));
  std::cout << MetricsTable({rec});
  if (res.diverged()) {
    std::cout << "diverged: " << res.message << "\n";
    return kExitDiverged;
  }
  return 0;
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate one controller on one scenario and print its metrics");
  run_cmd->add_option("scenario", a->scenario,
                      "Scenario JSON file, or the name of an embedded scenario (table1, table2)")
      ->capture_default_str();
  run_cmd->add_option("--controller,-c", a->controller, "Controller: " + ControllerList())->capture_default_str();
  run_cmd->add_option("--gains,-g", a->gains, "Gains JSON file (default: the controller's built-in gains)");
  run_cmd->add_option("--log", a->log, "Write the control-rate log as CSV to this file");
  run_cmd->add_option("--log-every", a->log_every, "Keep one log row every N control steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run_cmd->add_option("--plot", a->plot, "Write an SVG figure (track, depth, error, inputs) to this file");
  run_cmd->add_option("--report", a->report, "Write a JSON report (metrics, scenario, gains, outcome, wall time)");
  run_cmd->add_flag("--progress", a->progress, "Show progress on stderr even when it is not a terminal");
  run_cmd->add_flag("--quiet,-q", a->quiet, "No progress output");

  return {run_cmd, [a] { return Run(*a); }};
}

}  // namespace auv::cli
