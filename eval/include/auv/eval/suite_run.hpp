#pragma once
/// @file suite_run.hpp
/// A suite's evaluation (`auvtune compare`): every controller of the suite on every scenario of it,
/// through Evaluate(), each run kept with what was run (LabelledRun) for the reports.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "auv/controller_registry.hpp"
#include "auv/eval/evaluate.hpp"
#include "auv/log.hpp"
#include "auv/scenario.hpp"
#include "auv/suite.hpp"

namespace auv::eval {

/// A run with what it ran: the record, the entry, and the scenario as the controller believed it.
struct LabelledRun : RunRecord {
  Scenario believed;  // the scenario with the entry's nominal model
  const ControllerType* controller{nullptr};
  std::string label;                   // row name in a suite (default: the controller name)
  std::shared_ptr<const Gains> gains;  // the effective gains
  std::string gains_source;            // file or "defaults"
};

/// The record `r` of entry `e` on scenario `s`, labelled.
LabelledRun Labelled(RunRecord r, const Entry& e, const Scenario& s);

struct CompareOptions {
  int jobs{0};       // worker threads; 0: one per hardware core
  int log_every{0};  // > 0: keep a log of every run, one row every `log_every` control steps
  /// Called once per finished run with (runs done, runs total); may be empty.
  std::function<void(int, int)> progress;
};

/// The runs of one suite scenario, in the suite's controller order.
struct TableResult {
  const SuiteScenario* scenario{nullptr};
  std::vector<LabelledRun> runs;
  std::vector<Log> logs;  // parallel to runs; empty logs unless CompareOptions::log_every > 0
  /// The run of a suite label, or nullptr.
  const LabelledRun* Find(const std::string& label) const;
};

struct CompareResult {
  std::vector<TableResult> tables;
  double wall_time_s{0};  // s, whole suite
  int jobs{1};
};

/// The suite's controllers as evaluation entries (gains loaded; throws ConfigError).
std::vector<Entry> SuiteEntries(const Suite& suite);

/// Runs the suite. Builds every controller before any simulation, so a bad gains file fails
/// before work is done; simulations run on `jobs` threads and results are deterministic.
CompareResult RunSuite(const Suite& suite, const CompareOptions& options);

}  // namespace auv::eval
