#pragma once
/// @file campaign_run.hpp
/// Running a campaign: one row per run, computed on any worker and delivered in run order, so the
/// rows file is the same whatever the threads (or ranks) and a killed campaign resumes from it.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "auv/campaign/campaign_job.hpp"
#include "auv/simulator.hpp"

namespace auv::campaign {

/// One run: entry `entry` on scenario `scenario` (run = scenario * entries + entry).
struct Row {
  long run{0};
  int scenario{0}, entry{0};
  Outcome outcome{Outcome::kCompleted};
  double t_end{0};
  Metrics metrics;
};

/// Simulates run `run` of the campaign (deterministic: it depends on nothing else). Throws when
/// the run cannot be made (for the tests of failure handling, also when the environment variable
/// AUVTUNE_FAULT_RUN names it). For the tests of a killed job, the run AUVTUNE_HOLD_RUN names
/// waits until the process is killed.
Row RunOne(const Campaign& c, long run);

/// Hands rows on in run order: a row that finishes ahead of an earlier one waits here. Not
/// thread-safe: the caller serialises Add().
class RowsInOrder {
 public:
  RowsInOrder(long first,
              long total,
              std::function<void(const Row&)> sink,
              std::function<void(long done, long total)> progress)
      : next_(first), total_(total), sink_(std::move(sink)), progress_(std::move(progress)) {}
  /// Takes a finished row; hands on every row that is now next in order.
  void Add(Row row);
  /// The first run not yet handed on.
  long next() const { return next_; }

 private:
  long next_, total_;
  std::function<void(const Row&)> sink_;
  std::function<void(long, long)> progress_;
  std::map<long, Row> pending_;
};

struct RunOptions {
  int jobs{0};                                          // threads (0: one per core)
  std::function<void(long done, long total)> progress;  // after each row, may be empty
};
/// Runs [first, c.runs()) on the threads, handing each row to `sink` in run order (from one thread
/// at a time). The first exception of a run is rethrown once every thread has stopped.
void RunCampaign(const Campaign& c, long first, const RunOptions& o, const std::function<void(const Row&)>& sink);

/// The rows file: a first line naming the campaign and the hash of its text, the column header
/// (run, scenario, entry label, outcome, t_end, the scenario's drawn parameters, every metric of
/// the metrics table), then one line per row.
std::string RowsPreamble(const Campaign& c);
std::string FormatRow(const Campaign& c, const Row& r);
/// The rows of an existing rows file of this campaign, in order, and the byte length of their
/// complete lines (a line cut short by a kill is not a row). Throws ConfigError when the file
/// belongs to another campaign or holds a line that is not a row of this one.
std::vector<Row> ReadRows(const Campaign& c, const std::string& path, std::size_t* valid_bytes);
/// The same, from the file's text (`path` names it in messages).
std::vector<Row> ParseRows(const Campaign& c,
                           const std::string& text,
                           const std::string& path,
                           std::size_t* valid_bytes);

/// The scenario parameters of the rows file, by scenario: current speed and direction, nominal
/// factor, initial position.
std::vector<std::string> ScenarioParameterNames();
std::vector<double> ScenarioParameters(const Scenario& s);

}  // namespace auv::campaign
