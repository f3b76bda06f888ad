#pragma once
/// @file suite_run.hpp
/// Runs: one controller on one scenario, recorded as data (RunRecord), and every controller of a
/// suite on every scenario of it, in parallel and deterministic (RunSuite, for `auvtune compare`).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "auv/controller_registry.hpp"
#include "auv/log.hpp"
#include "auv/scenario.hpp"
#include "auv/simulator.hpp"
#include "auv/suite.hpp"

namespace auv {

/// One finished run: what was simulated with what, and how it ended.
struct RunRecord {
  Scenario scenario;  // as the controller believed it (its nominal model)
  const ControllerType* controller{nullptr};
  std::string label;                   // row name in a suite (default: the controller name)
  std::shared_ptr<const Gains> gains;  // the effective gains
  std::string gains_source;            // file or "defaults"
  Outcome outcome{Outcome::kCompleted};
  std::string message;  // divergence reason
  double t_end{0};      // s
  Metrics metrics;
  std::vector<LegMetrics> legs;  // the track metrics of each leg
  double wall_time_s{0};  // s, wall-clock time of the simulation
};

struct CompareOptions {
  int jobs{0};       // worker threads; 0: one per hardware core
  int log_every{0};  // > 0: keep a log of every run, one row every `log_every` control steps
  /// Called once per finished run with (runs done, runs total); may be empty.
  std::function<void(int, int)> progress;
};

/// The runs of one suite scenario, in the suite's controller order.
struct TableResult {
  const SuiteScenario* scenario{nullptr};
  std::vector<RunRecord> runs;
  std::vector<Log> logs;  // parallel to runs; empty logs unless CompareOptions::log_every > 0
  /// The run of a suite label, or nullptr.
  const RunRecord* Find(const std::string& label) const;
};

struct CompareResult {
  std::vector<TableResult> tables;
  double wall_time_s{0};  // s, whole suite
  int jobs{1};
};

/// Runs the suite. Builds every controller before any simulation, so a bad gains file fails
/// before work is done; simulations run on `jobs` threads and results are deterministic.
CompareResult RunSuite(const Suite& suite, const CompareOptions& options);

}  // namespace auv
