#pragma once
/// @file tune.hpp
/// `auvtune tune`: the objective of a tuning job (gains -> simulations -> one number and the
/// constraint values), its search with checkpoints, and the tuned-gains file.
///
/// Per training scenario i with completed run, score_i = sum_m w_m * metric_m,i / n_m, where n_m is
/// the training mean of metric m at the starting gains (1 when `normalize` is off). A run that
/// diverged at time t scores P (1 - t / (2 T)), P the divergence penalty and T the duration, so it
/// is finite, worse than any completed run, and worse the earlier it fails. The objective is the
/// mean, worst or CVaR_alpha of the scores; constraint k is (aggregate of metric_k - max_k) / max_k
/// (P when any training run diverged). Scenarios of one evaluation run in parallel, and their
/// results are combined in set order, so the outcome does not depend on the thread count.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "auv/eval/evaluate.hpp"
#include "auv/io/json.hpp"
#include "auv/simulator.hpp"
#include "auv/tuner/checkpoint.hpp"
#include "auv/tuner/optimizer.hpp"
#include "auv/tuner/tune_job.hpp"

namespace auv::tuner {

/// One simulated scenario of an evaluation, scored (Score).
struct ScenarioRun : eval::RunRecord {
  double score{0};
};

/// Simulates `gains` (of job.controller) on every scenario of `set` through Evaluate(), on
/// `threads` threads (through `backend` when given, e.g. MPI ranks that all receive every run).
/// Gains that break a cross-field rule give a recorded failure (invalid_gains), not an error.
std::vector<ScenarioRun> RunGains(const TuneJob& job,
                                  const Gains& gains,
                                  const std::vector<eval::SetScenario>& set,
                                  int threads,
                                  eval::Backend* backend = nullptr);

/// The job's objective over the unit cube; also the scorer of reported runs.
class TuneObjective {
 public:
  /// `start_runs`: the training runs at the starting gains (normalizers, relative constraints).
  TuneObjective(const TuneJob& job, int threads, std::vector<ScenarioRun> start_runs, eval::Backend* backend = nullptr);
  /// Runs the training set at the gains of `unit_x`; the runs are kept until the next call.
  /// Returns the value the search sees (SearchValue).
  PointValue operator()(const std::vector<double>& unit_x) const;
  /// The same at parameter values (in the parameters' units, inside their bounds), with the
  /// job's constraints as stated (Evaluate).
  PointValue AtValues(const std::vector<double>& values) const;
  const std::vector<ScenarioRun>& last_runs() const { return last_runs_; }
  /// Scores runs in place and returns the objective and constraints they give. Relative
  /// constraints compare run i with run i of `reference`: the start gains' runs on the same set
  /// (default: the training start runs; a set they do not match scores the divergence penalty).
  PointValue Evaluate(std::vector<ScenarioRun>* runs, const std::vector<ScenarioRun>* reference = nullptr) const;
  /// Evaluate on training runs, with each constraint the job splits for the search
  /// (TuneJob::SplitForSearch) given once per run, in run order: job.SearchConstraintCount() values.
  PointValue SearchValue(std::vector<ScenarioRun>* runs) const;
  const std::vector<double>& normalizers() const { return normalizers_; }

 private:
  double Score(const ScenarioRun& r) const;
  PointValue Value(std::vector<ScenarioRun>* runs, const std::vector<ScenarioRun>* reference, bool split) const;
  void RunTraining(const std::vector<double>& values) const;  // simulates the training set into last_runs_
  const TuneJob& job_;
  int threads_;
  eval::Backend* backend_;
  std::vector<ScenarioRun> start_runs_;
  std::vector<double> normalizers_;
  mutable std::vector<ScenarioRun> last_runs_;  // written by operator() (called from the search thread only)
};

/// Per-term normalizers from runs at the starting gains: the mean over completed runs (1 if none or zero).
std::vector<double> Normalizers(const TuneJob& job, const std::vector<ScenarioRun>& start_runs);

/// A set of gains evaluated on the training and validation sets.
struct GainsEvaluation {
  std::string label;  // "start", "tuned", or a reference's label
  std::shared_ptr<const Gains> gains;
  std::string source;  // the gains file ("defaults": the built-in gains; "tuned": the search's result)
  std::vector<ScenarioRun> training, validation;
  PointValue training_value;    // objective and constraints on the training set
  PointValue validation_value;  // the same aggregate on the validation set (empty when no set)
};

/// Gains to score, labelled.
struct LabelledGains {
  std::string label;
  std::shared_ptr<const Gains> gains;
  std::string source;  // the gains file, or what the gains are
};

/// The job's start gains (label "start") then each of `gains`, on the job's training and
/// validation sets, scored exactly as `tune` scores its start, tuned and reference gains: the
/// normalizers of `objective` (from `start_runs`, the start gains' training runs), relative
/// constraints against the start gains' run on the same scenario, the divergence penalty.
std::vector<GainsEvaluation> EvaluateGains(const TuneJob& job,
                                           const TuneObjective& objective,
                                           const std::vector<ScenarioRun>& start_runs,
                                           const std::vector<LabelledGains>& gains,
                                           int threads,
                                           eval::Backend* backend = nullptr);

struct TuneOptions {
  int threads{0};  // 0: one per core
  /// Called after each evaluation with its record, the best so far, and the training runs it
  /// simulated (nullptr when the evaluation was replayed from a checkpoint).
  std::function<void(const EvaluationRecord&, const OptimizeResult&, const std::vector<ScenarioRun>*)> on_evaluation;
  std::function<bool()> stop_requested;
  const std::vector<EvaluationRecord>* replay{nullptr};  // resume
  double elapsed_before_s{0};
  /// Where checkpoints go (empty paths: none); written every job.checkpoint_every evaluations and
  /// when the search is stopped on request.
  CheckpointPolicy checkpoints;
  /// A search replicated on MPI ranks: who runs the scenarios of an evaluation (every rank must
  /// receive every run), and how the ranks agree to stop (SearchHooks::agree). Empty: this
  /// process alone.
  eval::Backend* backend{nullptr};
  std::function<bool(bool)> agree;
  /// Runs the search's independent starts (SearchHooks::run_starts), e.g. on groups of MPI ranks.
  StartRunner run_starts;
};

struct TuneResult {
  OptimizeResult search;
  std::vector<double> normalizers;
  std::vector<double> best_values;           // parameter values
  std::vector<GainsEvaluation> evaluations;  // start, tuned, references (empty when interrupted)
  bool interrupted{false};
  int threads{1};  // per process
  int ranks{1};    // MPI ranks that shared the scenarios (set by the caller)
  double wall_time_s{0};
};

/// Evaluates the start gains, searches, then evaluates the start, tuned and reference gains on
/// the training and validation sets.
TuneResult RunTune(const TuneJob& job, const TuneOptions& options);

/// A tuned-gains file: the full gains object (usable by `run --gains` and suites) with a description.
io::Json TunedGainsFile(const TuneJob& job, const std::vector<double>& values, const std::string& note);

}  // namespace auv::tuner
