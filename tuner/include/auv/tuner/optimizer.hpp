#pragma once
/// @file optimizer.hpp
/// Derivative-free minimisation on the unit cube with NLopt: a seeded global phase per start, then a
/// local polish of the best point, under an evaluation and a wall-time budget, with inequality
/// constraints handled natively (ISRES, COBYLA, ORIG_DIRECT) or by NLopt's augmented Lagrangian.
///
/// The optimizer knows nothing of AUVs: the tuner maps the unit cube to gains (tune_job.hpp) and
/// supplies the evaluation. Every evaluation is recorded, so a run can be checkpointed and
/// resumed by replay: the recorded values are fed back to the same seeded algorithm, which then
/// retraces its path exactly and continues where it stopped.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "auv/fields.hpp"

namespace auv::tuner {

/// The value of one point: the objective and the inequality constraints c_k(x) <= 0.
struct PointValue {
  double objective{0};
  std::vector<double> constraints;  // feasible when every c_k <= tolerance
  /// Sum of the positive parts of the constraints.
  double Violation() const;
};

/// Minimise `evaluate` over [0, 1]^dimension subject to its constraints.
struct OptimizationProblem {
  int dimension{0};
  int constraint_count{0};
  std::vector<double> start;  // in [0, 1]^dimension: the first start's initial point
  /// Must return a finite objective and `constraint_count` finite constraints.
  std::function<PointValue(const std::vector<double>& unit_x)> evaluate;
};

/// How to search. Algorithm names are NLopt's without the prefix ("GN_CRS2_LM", "LN_BOBYQA").
struct SearchOptions {
  std::string global{"GN_CRS2_LM"};  // "" : no global phase
  std::string local{"LN_BOBYQA"};    // "" : no local polish
  int starts{1};                     // seeded global phases (start 0 from `start`, the rest random)
  int max_evaluations{200};          // whole budget, all phases
  double global_share{0.6};          // fraction of the budget given to the global phases
  double max_wall_time_s{600};       // s, whole budget (checked before every evaluation)
  int seed{1};                       // seeds the random starts and NLopt's own generator
  double constraint_tolerance{1e-9};
  double local_initial_step{0.1};  // in unit-cube coordinates
  double local_xtol{1e-4};         // relative x tolerance of the local polish

  static constexpr int kMaxEvaluations = 10000000;
  static constexpr int kMaxStarts = 1000;

  /// Throws ConfigError for an unknown algorithm, no algorithm at all, or a field outside its rule.
  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Text("global", &global, "global algorithm (NLopt name without NLOPT_), or \"\" for none");
    v.Text("local", &local, "local algorithm polishing the best point, or \"\" for none");
    v.Field("starts", &starts, Closed(1, kMaxStarts), "-", "seeded global phases (a limit of 1000)");
    v.Field("max_evaluations",
            &max_evaluations,
            Closed(1, kMaxEvaluations),
            "-",
            "evaluation budget of all phases together (a limit of 10 million)");
    v.Field(
        "global_share", &global_share, Rule{0.0, 1.0, true, false}, "-", "fraction of the budget of the global phases");
    v.Field("max_wall_time_s", &max_wall_time_s, Positive(), "s", "wall-time budget (checked before each evaluation)");
    v.Field("seed", &seed, Closed(0, 2147483647), "-", "seed of the random starts and of NLopt's generator");
    v.Field("local_initial_step",
            &local_initial_step,
            Rule{0.0, 1.0, true, false},
            "-",
            "initial step of the local phase, in unit-cube coordinates");
    v.Field("local_xtol", &local_xtol, Positive(), "-", "relative x tolerance of the local phase");
  }
};

/// One evaluation, in call order.
struct EvaluationRecord {
  int index{0};           // 0-based evaluation number
  int phase{0};           // index into OptimizeResult::phases
  std::vector<double> x;  // unit-cube point
  PointValue value;
};

struct OptimizeResult {
  std::vector<double> best_x;  // unit cube
  PointValue best;
  int best_index{-1};    // evaluation that produced best_x
  bool feasible{false};  // best satisfies every constraint
  int evaluations{0};
  int replayed{0};                  // evaluations answered from the replay record
  int replay_mismatch_at{-1};       // first evaluation whose point differed from the record (-1: none)
  std::string termination;          // why the search ended
  std::vector<std::string> phases;  // what each phase ran, with its constraint handling
  std::vector<EvaluationRecord> history;
};

/// Hooks into a running search; all may be empty.
struct SearchHooks {
  /// Called after each evaluation with the record and the best so far.
  std::function<void(const EvaluationRecord&, const OptimizeResult&)> on_evaluation;
  /// Polled before each evaluation; true stops the search (e.g. SIGINT).
  std::function<bool()> stop_requested;
  /// Evaluations of an earlier, interrupted run of the same problem and options; they are replayed.
  const std::vector<EvaluationRecord>* replay{nullptr};
  double elapsed_before_s{0};  // s, wall time already spent (resume), counted against the budget
  /// A search replicated on several processes (MPI ranks): combines this process's decision to
  /// stop (signal, wall time) with every other's, true when any stops, so that all stop at the
  /// same evaluation. Called once before each evaluation that is not replayed; empty: one process.
  std::function<bool(bool)> agree;
};

/// True for the names Optimize accepts as global / local algorithms.
bool IsGlobalAlgorithm(const std::string& name);
bool IsLocalAlgorithm(const std::string& name);
/// True when the algorithm takes inequality constraints itself (else they go through AUGLAG).
bool SupportsConstraints(const std::string& name);
/// Comma-separated names accepted for the global and local phases (for error messages).
std::string GlobalAlgorithmNames();
std::string LocalAlgorithmNames();

/// Runs the search. Throws std::invalid_argument on bad options; never throws for a bad point
/// (the problem must return finite values).
OptimizeResult Optimize(const OptimizationProblem& problem, const SearchOptions& options, const SearchHooks& hooks);

/// Uniform in [0, 1) from the top 53 bits of one draw: the same sequence on every platform (the
/// std:: distributions are implementation-defined). Used for random starts and generated scenarios.
inline double Uniform01(std::mt19937_64* rng) { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; }

/// Is `a` a better result than `b`? Feasible beats infeasible; then lower objective (feasible) or
/// lower violation (infeasible).
bool Better(const PointValue& a, const PointValue& b, double tolerance);

}  // namespace auv::tuner
