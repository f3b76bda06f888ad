#pragma once
/// @file run_report.hpp
/// The report of one run (`auvtune run --report`, and every run of a `compare` table) and the
/// text table of runs the commands print.

#include <string>
#include <vector>

#include "auv/eval/suite_run.hpp"
#include "auv/io/json.hpp"

namespace auv::report {

/// The resolved configuration of a run, as hashed into its "config_hash".
std::string ResolvedRunConfig(const eval::LabelledRun& record);
/// The stamped run report: scenario, controller, label, gains, outcome, metrics, wall time.
io::Json RunReportJson(const eval::LabelledRun& record);
/// Fixed-width text table of runs (one row per run, the metrics of the metrics table).
std::string MetricsTable(const std::vector<eval::LabelledRun>& records);

}  // namespace auv::report
