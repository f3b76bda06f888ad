#pragma once
/// @file campaign_run.hpp
/// Running a campaign: one row per run, computed on any worker and delivered in run order, so the
/// rows file is the same whatever the threads (or ranks) and a killed campaign resumes from it.

#include <functional>
#include <string>
#include <vector>

#include "auv/campaign/campaign_job.hpp"
#include "auv/eval/evaluate.hpp"
#include "auv/simulator.hpp"

namespace auv::campaign {

/// One row of the rows file: the record of run `run` (entry run % entries on scenario run /
/// entries).
using Row = eval::RunRecord;

struct RunOptions {
  int jobs{0};                                          // threads (0: one per core)
  std::function<void(long done, long total)> progress;  // after each row, may be empty
  eval::Backend* backend{nullptr};                      // who runs the runs (nullptr: this process's threads)
  /// Called before run `run` is simulated, on the thread that runs it (the tests inject faults).
  std::function<void(long run)> before_run;
};

/// Simulates run `run` of the campaign (deterministic: it depends on nothing else).
Row RunOne(const Campaign& c, long run, const RunOptions& o = {});

/// Runs [first, c.runs()) through Evaluate(), handing each row to `sink` in run order (from one
/// thread at a time, on the process that receives the rows). The first exception of a run is
/// rethrown once every worker has stopped. Returns whether this process received the rows.
bool RunCampaign(const Campaign& c, long first, const RunOptions& o, const std::function<void(const Row&)>& sink);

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
