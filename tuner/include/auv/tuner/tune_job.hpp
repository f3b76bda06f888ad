#pragma once
/// @file tune_job.hpp
/// A tuning job (configs/tune/*.json): which controller, which gains to search within which
/// bounds, on which scenarios, for which objective and constraints, with which algorithm and budget.
///
/// The file is described by field tables (TuneJobFile and its parts), so the reader is the strict
/// one of every config and `auvtune fields` documents it. Loading then resolves it (LoadTuneJob):
/// the scenarios are read and generated, the starting gains built, every parameter located in the
/// gains, and the gains at both corners of the search box checked, so a bad job fails before any
/// simulation runs.

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "auv/controller_registry.hpp"
#include "auv/eval/scenario_set.hpp"
#include "auv/gains.hpp"
#include "auv/io/field_io.hpp"
#include "auv/scenario.hpp"
#include "auv/tuner/optimizer.hpp"

namespace auv::tuner {

/// How per-scenario values combine over a scenario set.
enum class Aggregate { kMean, kWorst, kCvar };
constexpr std::array<const char*, 3> kAggregateNames{"mean", "worst", "cvar"};
const char* AggregateName(Aggregate a);

// ---------------------------------------------------------------- the job file

/// One searched gain as the file gives it.
struct ParameterSpec {
  enum class Scale { kLinear, kLog };
  static constexpr std::array<const char*, 2> kScaleNames{"linear", "log"};
  std::string name;  // "k1[0]", "u_v"
  double lower{0}, upper{1};
  Scale scale{Scale::kLinear};

  void VisitFields(FieldVisitor& v) {
    v.Text("name", &name, "a numeric gains field, or field[i] for component i of a vector field", Presence::kRequired);
    v.Field("lower", &lower, AnyFinite(), "gain", "lower bound", Presence::kRequired);
    v.Field("upper", &upper, AnyFinite(), "gain", "upper bound (> lower)", Presence::kRequired);
    v.Choice("scale", &scale, kScaleNames, "linear, or log (uniform in log(value); lower > 0)");
  }
};

/// Weighted sum of metrics per scenario, aggregated over the training set.
struct ObjectiveSpec {
  std::map<std::string, double> terms;  // metric name -> weight
  Aggregate aggregate{Aggregate::kMean};
  double cvar_alpha{0.75};          // CVaR level: mean of the worst (1 - alpha) fraction of scenarios
  bool normalize{true};             // divide each metric by its training mean at the starting gains
  double divergence_penalty{1000};  // score of a run that diverged at t = 0 (halved linearly to the end)

  void VisitFields(FieldVisitor& v) {
    v.Field(
        "terms", &terms, NonNegative(), "-", "{metric: weight}; metrics of the metrics table", Presence::kRequired, 1);
    v.Choice("aggregate", &aggregate, kAggregateNames, "how the scenarios' scores combine: mean | worst | cvar");
    v.Field("cvar_alpha", &cvar_alpha, Rule{0.0, 1.0, false, true}, "-", "CVaR level (mean of the worst 1 - alpha)");
    v.Flag("normalize", &normalize, "divide each metric by its training mean at the starting gains");
    v.Field("divergence_penalty", &divergence_penalty, Positive(), "-", "score P of a run diverged at t = 0");
  }
};

/// aggregate over the training set of `metric` <= max; with `relative`, of metric / (its value at
/// the starting gains on the same scenario), so max = 1 means "no higher than the start".
struct ConstraintSpec {
  std::string metric;
  double max{0};
  Aggregate over{Aggregate::kWorst};
  bool relative{false};

  void VisitFields(FieldVisitor& v) {
    v.Text("metric", &metric, "a metric of the metrics table", Presence::kRequired);
    v.Field("max", &max, Positive(), "metric", "upper bound of the aggregate", Presence::kRequired);
    v.Choice("over", &over, kAggregateNames, "aggregate over the training set");
    v.Flag("relative_to_start", &relative, "divide by the metric at the starting gains on the same scenario");
  }
};

/// Gains to evaluate beside the start and the tuned ones on the same scenarios.
struct ReferenceSpec {
  std::string label;
  std::string gains;  // gains file, relative to the job

  void VisitFields(FieldVisitor& v) {
    v.Text("label", &label, "name in the report", Presence::kRequired);
    v.Text("gains", &gains, "gains file (relative to the job)", Presence::kRequired);
  }
};

/// The job file, as written.
struct TuneJobFile {
  enum class NeverDiverge { kPenalty, kConstraint };
  static constexpr std::array<const char*, 2> kNeverDivergeNames{"penalty", "constraint"};
  static constexpr int kMaxCheckpointEvery = 1000000;

  std::string name, description, controller, gains;
  std::vector<ParameterSpec> parameters;
  eval::ScenarioSetSpec training, validation;
  ObjectiveSpec objective;
  std::vector<ConstraintSpec> constraints;
  NeverDiverge never_diverge{NeverDiverge::kPenalty};
  SearchOptions search;
  int checkpoint_every{10};
  std::vector<ReferenceSpec> references;

  void VisitFields(FieldVisitor& v);
};

// ---------------------------------------------------------------- the resolved job

/// One searched gain, located in the gains: a numeric field, or one component of a vector field.
struct TuneParameter {
  std::string name;   // as written in the job: "k1[0]", "u_v"
  std::string field;  // gains field: "k1"
  int index{-1};      // component, or -1 for a scalar field
  double lower{0}, upper{1};
  bool log{false};  // log scale: the search is uniform in log(value)
  double start{0};  // the starting gains' value (clamped into the bounds)

  /// Unit-cube coordinate -> gain value (lower at 0, upper at 1; geometric when log); the
  /// coordinate ToUnit(start) gives `start` exactly, so the search's first point is the start.
  double ToValue(double unit) const;
  /// Gain value -> unit-cube coordinate (clamped to [0, 1]).
  double ToUnit(double value) const;
};

/// Gains evaluated beside the start and the tuned ones.
struct ReferenceGains {
  std::string label;
  std::string path;
  std::shared_ptr<const Gains> gains;
};

struct TuneJob {
  TuneJobFile file;  // as written
  std::string name;  // output stem: results/tuned/<name>.gains.json ...
  std::string description;
  std::string source;  // the job file
  std::string text;    // the job file's text (hashed into reports and checkpoints)
  const ControllerType* controller{nullptr};
  std::string gains_path;                    // starting gains ("" = the controller's defaults)
  std::shared_ptr<const Gains> start_gains;  // the effective starting gains (every field)
  std::vector<TuneParameter> parameters;
  std::vector<eval::SetScenario> training;
  std::vector<eval::SetScenario> validation;
  ObjectiveSpec objective;
  std::vector<ConstraintSpec> constraints;
  bool never_diverge_constraint{false};  // "never_diverge": "constraint" (else handled by the penalty)
  SearchOptions search;
  int checkpoint_every{10};  // evaluations between checkpoints
  std::vector<ReferenceGains> references;

  /// Number of constraints as the job states them (metric bounds, plus never-diverge when a
  /// constraint): the values reports and `tune --score` give.
  int ConstraintCount() const { return static_cast<int>(constraints.size()) + (never_diverge_constraint ? 1 : 0); }
  /// Whether the search sees constraint `c` once per training run (search.worst_constraints
  /// "each", or "each_polish" in the polishes): a bound on the worst run (max_i m_i <= max) is the
  /// same feasible set as m_i <= max for every i, whose values are smooth where the max has kinks.
  bool SplitForSearch(const ConstraintSpec& c) const {
    return c.over == Aggregate::kWorst && search.worst_constraints != "worst";
  }
  /// The stated constraint behind each constraint the search sees, in order: a split constraint
  /// once per training run, never-diverge (when a constraint) last.
  std::vector<int> SearchConstraintGroups() const {
    std::vector<int> g;
    for (std::size_t k = 0; k < constraints.size(); ++k) {
      g.insert(g.end(), SplitForSearch(constraints[k]) ? training.size() : 1, static_cast<int>(k));
    }
    if (never_diverge_constraint) g.push_back(static_cast<int>(constraints.size()));
    return g;
  }
  /// Number of NLopt inequality constraints: ConstraintCount(), each split constraint counted
  /// once per training run.
  int SearchConstraintCount() const { return static_cast<int>(SearchConstraintGroups().size()); }
  /// The starting gains with the parameters set to `values` (one per parameter).
  std::unique_ptr<Gains> GainsWith(const std::vector<double>& values) const;
  /// Parameter values at a unit-cube point.
  std::vector<double> Values(const std::vector<double>& unit_x) const;
};

/// Metric value by name for objectives and constraints (a NaN settling time, still outside the
/// band, counts as the run's end time); `metric` must be in the metrics table.
double TuneMetric(const Metrics& m, const std::string& metric, double t_end);

/// Reads and resolves a job file; throws ConfigError (file, JSON path, value, rule).
TuneJob LoadTuneJob(const std::string& path);
/// Same, from text (`display_name` in messages, references resolved against `base_dir`).
TuneJob ParseTuneJob(const std::string& text, const std::string& display_name, const std::string& base_dir);

/// Markdown tables of the job file (for `auvtune fields`).
std::string FieldReferenceMarkdown();

}  // namespace auv::tuner
