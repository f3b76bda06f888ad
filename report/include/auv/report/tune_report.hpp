#pragma once
/// @file tune_report.hpp
/// The report of a tuning run (`OUT/NAME.report.json`) and its Markdown summary (`OUT/NAME.md`).

#include <string>
#include <vector>

#include "auv/io/json.hpp"
#include "auv/tuner/tune.hpp"
#include "auv/tuner/tune_job.hpp"

namespace auv::report {

/// The stamped "tune" report: job, search, constraint handling, parameters, metrics of the start,
/// tuned and reference gains on every training and validation scenario, the convergence.
io::Json TuneReportJson(const tuner::TuneJob& job, const tuner::TuneResult& result);
/// Markdown summary of the same.
std::string TuneSummaryMarkdown(const tuner::TuneJob& job, const tuner::TuneResult& result);

/// The stamped "evaluate" report (`auvtune evaluate JOB GAINS...`): the job, its objective (with
/// the normalizers of its start gains) and constraints, each gain set's objective, constraints,
/// feasibility and diverged scenarios on the training and validation sets, and every run.
io::Json EvaluateReportJson(const tuner::TuneJob& job,
                            const std::vector<double>& normalizers,
                            const std::vector<tuner::GainsEvaluation>& evaluations,
                            double wall_time_s);
/// The Markdown table of the same: per gain set, training and held-out objective and largest
/// constraint, and the held-out scenarios on which it diverged.
std::string EvaluateMarkdown(const tuner::TuneJob& job, const std::vector<tuner::GainsEvaluation>& evaluations);

}  // namespace auv::report
