#pragma once
/// @file tune_job.hpp
/// A tuning job (configs/tune/*.json): which controller, which gains to search within which
/// bounds, on which scenarios, for which objective and constraints, with which algorithm and budget.
/// Loading validates everything, including that the gains at both corners of the search box build a
/// valid controller, so a bad job fails before any simulation runs.

#include <string>
#include <utility>
#include <vector>

#include "auv/scenario.hpp"
#include "auv/tuner/optimizer.hpp"

namespace auv {

/// One searched gain: a numeric field of the gains file, or one component of a vector field.
struct TuneParameter {
  std::string name;   // as written in the job: "k1[0]", "u_v"
  std::string field;  // gains field: "k1"
  int index{-1};      // component, or -1 for a scalar field
  double lower{0}, upper{1};
  bool log{false};    // log scale: the search is uniform in log(value)
  double start{0};    // the starting gains' value (clamped into the bounds)

  /// Unit-cube coordinate -> gain value (lower at 0, upper at 1; geometric when log).
  double ToValue(double unit) const;
  /// Gain value -> unit-cube coordinate (clamped to [0, 1]).
  double ToUnit(double value) const;
};

/// How per-scenario values combine over a scenario set.
enum class Aggregate { kMean, kWorst, kCvar };
const char* AggregateName(Aggregate a);

/// Weighted sum of metrics per scenario, aggregated over the training set.
struct ObjectiveSpec {
  std::vector<std::pair<std::string, double>> terms;  // metric name -> weight (sorted by name)
  Aggregate aggregate{Aggregate::kMean};
  double cvar_alpha{0.75};      // CVaR level: mean of the worst (1 - alpha) fraction of scenarios
  bool normalize{true};         // divide each metric by its training mean at the starting gains
  double divergence_penalty{1000};  // score of a run that diverged at t = 0 (halved linearly to the end)
};

/// aggregate over the training set of `metric` <= max; with `relative`, of metric / (its value at
/// the starting gains on the same scenario), so max = 1 means "no higher than the start".
struct ConstraintSpec {
  std::string metric;
  double max{0};
  Aggregate over{Aggregate::kWorst};
  bool relative{false};
};

/// A named scenario of a set, with where it came from.
struct JobScenario {
  Scenario scenario;
  std::string origin;  // file path, or the generator's draw ("V_max 0.53 m/s, beta 127 deg, ...")
};

/// Gains to evaluate beside the start and the tuned ones on the same scenarios (e.g. another job's result).
struct ReferenceGains {
  std::string label;
  std::string path;
};

struct TuneJob {
  std::string name;         // output stem: results/tuned/<name>.gains.json ...
  std::string description;
  std::string source;       // the job file
  std::string text;         // the job file's text (hashed into reports and checkpoints)
  std::string controller;
  std::string gains_path;   // starting gains ("" = the controller's defaults)
  std::string start_gains_json;  // the effective starting gains (every field)
  std::vector<TuneParameter> parameters;
  std::vector<JobScenario> training;
  std::vector<JobScenario> validation;
  ObjectiveSpec objective;
  std::vector<ConstraintSpec> constraints;
  bool never_diverge_constraint{false};  // "never_diverge": "constraint" (else handled by the penalty)
  SearchOptions search;
  int checkpoint_every{10};  // evaluations between checkpoints
  std::vector<ReferenceGains> references;

  /// Number of NLopt inequality constraints (metric bounds, plus never-diverge when a constraint).
  int ConstraintCount() const { return static_cast<int>(constraints.size()) + (never_diverge_constraint ? 1 : 0); }
  /// Gains JSON text with the parameters set to `values` (one per parameter).
  std::string GainsWith(const std::vector<double>& values) const;
  /// Parameter values at a unit-cube point.
  std::vector<double> Values(const std::vector<double>& unit_x) const;
};

/// Metric names the objective and constraints accept.
const std::vector<std::string>& TunableMetricNames();
/// Metric value by name (NaN settling time = still outside the band: reported as the run's end time).
double TuneMetric(const Metrics& m, const std::string& name, double t_end);

/// Reads and validates a job file; throws ConfigError (file, JSON path, value, rule).
TuneJob LoadTuneJob(const std::string& path);
/// Same, from text (`display_name` in messages, references resolved against `base_dir`).
TuneJob ParseTuneJob(const std::string& text, const std::string& display_name, const std::string& base_dir);

}  // namespace auv
