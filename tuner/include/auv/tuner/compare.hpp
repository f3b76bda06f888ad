#pragma once
/// @file compare.hpp
/// `auvtune compare`: every controller of a suite on every scenario, in parallel, rendered beside
/// the paper's published numbers, its claimed improvements and its qualitative claims.

#include <functional>
#include <string>
#include <vector>

#include "auv/suite.hpp"
#include "auv/tuner/report.hpp"

namespace auv {

struct CompareOptions {
  int jobs{0};  // worker threads; 0: one per hardware core
  int log_every{0};  // > 0: keep a log of every run, one row every `log_every` control steps
  /// Called once per finished run with (runs done, runs total); may be empty.
  std::function<void(int, int)> progress;
};

/// The runs of one suite scenario, in the suite's controller order.
struct TableResult {
  const SuiteScenario* scenario{nullptr};
  std::vector<RunRecord> runs;
  std::vector<Log> logs;  // parallel to runs; empty logs unless CompareOptions::log_every > 0
  const RunRecord* Find(const std::string& controller) const;
};

struct CompareResult {
  std::vector<TableResult> tables;
  double wall_time_s{0};  // s, whole suite
  int jobs{1};
};

/// Runs the suite. Builds every controller before any simulation, so a bad gains file fails
/// before work is done; simulations run on `jobs` threads and results are deterministic.
CompareResult RunSuite(const Suite& suite, const CompareOptions& options);

/// Markdown of one table (deterministic: no timings).
std::string TableMarkdown(const Suite& suite, const TableResult& table);
/// JSON of one table: runs, paper values, improvements, claims (with timings).
std::string TableJson(const Suite& suite, const TableResult& table, const CompareResult& all);

}  // namespace auv
