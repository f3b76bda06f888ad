#pragma once
/// @file optimizer.hpp
/// Derivative-free minimisation on the unit cube with NLopt: independent seeded starts (a global
/// phase each, or a local one without a global algorithm), then a local polish from the best
/// points, under an evaluation and a wall-time budget, with inequality constraints handled
/// natively (ISRES, COBYLA, ORIG_DIRECT) or by NLopt's augmented Lagrangian.
///
/// The starts are independent: start s has a fixed share of the budget, its own seed and start
/// point, and sees only its own evaluations, so the starts can run in any order or at once (on
/// groups of MPI ranks) and give the same result. Nothing is evaluated twice: a start answers a
/// point it has evaluated from its record, and the polish any point evaluated before it; only
/// real evaluations count against the budget.
///
/// The optimizer knows nothing of AUVs: the tuner maps the unit cube to gains (tune_job.hpp) and
/// supplies the evaluation. Every evaluation is recorded, so a run can be checkpointed and
/// resumed by replay: the recorded values answer the same seeded algorithms, which then retrace
/// their paths exactly and continue where they stopped.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "auv/fields.hpp"

namespace auv::tuner {

/// The value of one point: the objective and the inequality constraints c_k(x) <= 0.
struct PointValue {
  double objective{0};
  std::vector<double> constraints;  // feasible when every c_k <= tolerance
  int failed{0};                    // runs behind the value that diverged or could not start (for reports)
  /// Sum of the positive parts of the constraints.
  double Violation() const;
  /// The fields (the binary form the MPI ranks exchange).
  void VisitFields(FieldVisitor& v) {
    v.Field("objective", &objective, AnyFinite(), "-", "objective");
    v.Field("constraints", &constraints, AnyFinite(), "-", "constraint values");
    v.Field("failed", &failed, AtLeast(0), "-", "runs that diverged or could not start");
  }
};

/// Minimise `evaluate` over [0, 1]^dimension subject to its constraints.
struct OptimizationProblem {
  int dimension{0};
  int constraint_count{0};
  std::vector<double> start;  // in [0, 1]^dimension: the first start's initial point
  /// Must return a finite objective and `constraint_count` finite constraints.
  std::function<PointValue(const std::vector<double>& unit_x)> evaluate;
  /// Points whose value is known before the search (e.g. the start, simulated to fix the
  /// normalizers): answered without an evaluation, by every phase.
  std::vector<std::pair<std::vector<double>, PointValue>> known;
  /// How far inside its bound the algorithms are asked to keep each constraint: they see
  /// c_k + margin_k <= 0, while feasibility and the best point are judged on c_k <= 0 (empty: no
  /// margins). A local algorithm that follows an active constraint then steps on its feasible side.
  std::vector<double> constraint_margins;
  /// Constraints that are parts of one bound (a bound on the worst of several runs, given once per
  /// run): constraint k is part of bound constraint_groups[k] (0, 1, ... in order). When given,
  /// the starts see each bound as the max of its parts, c_g = max_{k in g} (c_k + margin_k), and
  /// the polishes see every part (empty: every phase sees every constraint).
  std::vector<int> constraint_groups;
};

/// How to search. Algorithm names are NLopt's without the prefix ("GN_CRS2_LM", "LN_BOBYQA").
struct SearchOptions {
  // The default is what the tuner-efficiency benchmark measured best over the shipped jobs
  // (scripts/tuner-efficiency.py; results/tuned/efficiency/explore/ and polish/ chose it,
  // efficiency/ measures it against Optuna's TPE): a screen of 3 x dimension spread points, then
  // three COBYLA starts (from the given gains with small steps, from the two best screened points
  // with larger ones), each keeping the constraints 1 % inside their bounds, feasibility first,
  // sharing 70 % of the budget; then a polish of the best point with the rest. A tuning job's bound
  // on its worst run reaches the starts as that one bound (the max) and the polish as one bound per
  // run (worst_constraints "each_polish", measured against "worst" and "each":
  // results/tuned/efficiency/each/).
  std::string global{""};           // "" : no global phase (the starts are local phases)
  std::string local{"LN_COBYLA"};   // "" : no local phase
  int starts{3};                    // independent seeded starts (start 0 from `start`, the rest spread)
  std::string start_points{"lds"};  // the other starts' points: "random" or "lds" (shifted Halton)
  int polish_from{1};               // local polishes, from the best this many distinct points
  int screen{-1};  // spread points evaluated first, the later starts begin at the best (0: none; -1: 3 x dimension)
  int abandon_after{-1};     // a start whose first this many evaluations all failed ends (0: never; -1: dimension + 2)
  int max_evaluations{200};  // whole budget, all phases
  double global_share{0.6};  // fraction of the budget given to the global phases
  double polish_share{0.3};  // fraction of the budget kept for the polishes after local starts
  double max_wall_time_s{600};  // s, whole budget (checked before every evaluation)
  int seed{1};                  // seeds the random starts and NLopt's own generator
  double constraint_tolerance{1e-9};
  double constraint_margin{0.01};  // the algorithms keep each bounded metric this fraction inside its bound
  // a tuning constraint on the worst run: "each_polish" (the max in the starts, each run's in the
  // polishes), "worst" (the max) or "each" run's; the tuner reads it when it builds the problem
  std::string worst_constraints{"each_polish"};
  double local_initial_step{0.1};    // in unit-cube coordinates
  double spread_initial_step{0.25};  // of the local starts after the first (0: local_initial_step)
  double local_xtol{1e-4};           // relative x tolerance of the local polish

  static constexpr int kMaxEvaluations = 10000000;
  static constexpr int kMaxStarts = 1000;

  /// Throws ConfigError for an unknown algorithm, no algorithm at all, or a field outside its rule.
  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Text("global", &global, "global algorithm (NLopt name without NLOPT_), or \"\" for none");
    v.Text("local", &local, "local algorithm polishing the best point, or \"\" for none");
    v.Field("starts", &starts, Closed(1, kMaxStarts), "-", "independent seeded starts (a limit of 1000)");
    v.Text("start_points",
           &start_points,
           "points of the starts after the first: \"random\" (uniform) or \"lds\" (a Halton sequence, randomly "
           "shifted by the seed: better spread)");
    v.Field("screen",
            &screen,
            Closed(-1, kMaxEvaluations),
            "-",
            "spread points (start_points) evaluated before the starts, out of the starts' budget; the starts after "
            "the first then begin at the best of them, feasible first, rather than at spread points (0: no screen; "
            "-1: 3 x the number of parameters)");
    v.Field("polish_from",
            &polish_from,
            Closed(1, kMaxStarts),
            "-",
            "local polishes after the starts, one from each of the best this many distinct points, sharing the "
            "local budget");
    v.Field("abandon_after",
            &abandon_after,
            Closed(-1, kMaxEvaluations),
            "-",
            "feasibility first: a start whose first this many evaluations all failed (diverged) ends there, and "
            "its budget goes to the polish (0: never; -1: the number of parameters + 2, one more than a local "
            "algorithm's first simplex)");
    v.Field("max_evaluations",
            &max_evaluations,
            Closed(1, kMaxEvaluations),
            "-",
            "evaluation budget of all phases together (a limit of 10 million)");
    v.Field(
        "global_share", &global_share, Rule{0.0, 1.0, true, false}, "-", "fraction of the budget of the global phases");
    v.Field("polish_share",
            &polish_share,
            Rule{0.0, 1.0, false, true},
            "-",
            "without a global algorithm: fraction of the budget kept from the local starts (and the screen) for the "
            "polishes of the best points, which also get what the starts leave (0: only what they leave)");
    v.Field("max_wall_time_s", &max_wall_time_s, Positive(), "s", "wall-time budget (checked before each evaluation)");
    v.Field("seed", &seed, Closed(0, 2147483647), "-", "seed of the random starts and of NLopt's generator");
    v.Field("local_initial_step",
            &local_initial_step,
            Rule{0.0, 1.0, true, false},
            "-",
            "initial step of the local phase, in unit-cube coordinates");
    v.Field("spread_initial_step",
            &spread_initial_step,
            Rule{0.0, 1.0, false, false},
            "-",
            "initial step of the local starts after the first (from spread or screened points, far from the given "
            "gains), in unit-cube coordinates (0: local_initial_step)");
    v.Field("local_xtol", &local_xtol, Positive(), "-", "relative x tolerance of the local phase");
    v.Field("constraint_margin",
            &constraint_margin,
            Closed(0.0, 0.5),
            "-",
            "the algorithms are asked to keep each constrained metric this fraction of its bound inside it (a "
            "local phase following an active bound then steps on its feasible side); feasibility is still judged "
            "on the bound itself");
    v.Text("worst_constraints",
           &worst_constraints,
           "how the algorithms see a tuning job's constraint on the worst of its runs: \"each_polish\" (the "
           "max in the starts, one constraint per run in the polishes), \"worst\" (one constraint, the max) or "
           "\"each\" (one constraint per run: the same feasible set, without the kinks of the max); reports and "
           "feasibility use the worst in every case");
  }
};

/// One evaluation, in call order.
struct EvaluationRecord {
  int index{0};           // 0-based evaluation number
  int phase{0};           // index into OptimizeResult::phases (the screen, the starts in start order, the polishes)
  std::vector<double> x;  // unit-cube point
  PointValue value;
  bool replayed{false};  // answered from the replay record (not evaluated in this run)
  void VisitFields(FieldVisitor& v) {
    v.Field("index", &index, AtLeast(0), "-", "evaluation number");
    v.Field("phase", &phase, AtLeast(0), "-", "phase of the evaluation");
    v.Field("x", &x, Closed(0.0, 1.0), "-", "unit-cube point");
    v.Object("value", &value, "Point value", "objective and constraints");
    v.Flag("replayed", &replayed, "answered from the replay record");
  }
};

struct OptimizeResult {
  std::vector<double> best_x;  // unit cube
  PointValue best;
  int best_index{-1};               // evaluation that produced best_x (-1: a known point, or none)
  bool feasible{false};             // best satisfies every constraint
  int evaluations{0};               // spent: evaluated or replayed (answers from the cache are not)
  int replayed{0};                  // evaluations answered from the replay record
  int cache_hits{0};                // points asked for again, answered without an evaluation
  int start_groups{1};              // groups of processes the starts ran on at once (StartResult::group)
  std::string termination;          // why the search ended
  std::vector<std::string> phases;  // what each phase ran, with its constraint handling
  std::vector<EvaluationRecord> history;
};

/// What one independent start produced: enough to rebuild the whole search from its starts.
struct StartResult {
  std::string phase;                      // what the start ran, and how it ended
  std::vector<EvaluationRecord> records;  // its evaluations in call order (phase = the start's index)
  int cache_hits{0};
  bool stopped{false};  // stopped on request or by the wall-time budget
  bool spent{false};    // it used its whole budget
  std::string stop_reason;
  int code{0};   // NLopt's result code (0: not run)
  int group{0};  // the group of processes that ran it (set by a distributed StartRunner)
  /// The fields (the binary form the MPI ranks exchange).
  void VisitFields(FieldVisitor& v) {
    v.Text("phase", &phase, "what the start ran");
    v.Objects("records", &records, "Evaluation record", "its evaluations");
    v.Field("cache_hits", &cache_hits, AtLeast(0), "-", "points answered from the cache");
    v.Flag("stopped", &stopped, "stopped on request or by the budget");
    v.Flag("spent", &spent, "used its whole budget");
    v.Text("stop_reason", &stop_reason, "why it stopped");
    v.Field("code", &code, AnyFinite(), "-", "NLopt's result code");
    v.Field("group", &group, AtLeast(0), "-", "group of processes that ran it");
  }
};

/// Runs the starts: returns run(s) for s in [0, count), in start order. A distributed runner (MPI)
/// runs a share of them on each group of processes and gathers the results on every process.
using StartRunner = std::function<std::vector<StartResult>(int count, const std::function<StartResult(int)>& run)>;

/// Hooks into a running search; all may be empty.
struct SearchHooks {
  /// Called after each evaluation with the record and the best so far.
  std::function<void(const EvaluationRecord&, const OptimizeResult&)> on_evaluation;
  /// Polled before each evaluation; true stops the search (e.g. SIGINT).
  std::function<bool()> stop_requested;
  /// Evaluations of an earlier, interrupted run of the same problem and options: a point found in
  /// it is answered from it (and counted as an evaluation, as it was in that run).
  const std::vector<EvaluationRecord>* replay{nullptr};
  double elapsed_before_s{0};  // s, wall time already spent (resume), counted against the budget
  /// A search replicated on several processes (MPI ranks): combines this process's decision to
  /// stop (signal, wall time) with every other's, true when any stops, so that all stop at the
  /// same evaluation. Called once before each evaluation that is not replayed; empty: one process.
  std::function<bool(bool)> agree;
  /// Runs the independent starts (see StartRunner); empty: one after the other in this process.
  StartRunner run_starts;
};

/// True for the names Optimize accepts as global / local algorithms.
bool IsGlobalAlgorithm(const std::string& name);
bool IsLocalAlgorithm(const std::string& name);
/// True when the algorithm takes inequality constraints itself (else they go through AUGLAG).
bool SupportsConstraints(const std::string& name);
/// Comma-separated names accepted for the global and local phases (for error messages).
std::string GlobalAlgorithmNames();
std::string LocalAlgorithmNames();

/// Runs the search. Calls `options.Validate()` first (ConfigError, an std::invalid_argument, for bad
/// options) and throws std::invalid_argument for a malformed problem; never throws for a bad point
/// (the problem must return finite values).
OptimizeResult Optimize(const OptimizationProblem& problem, const SearchOptions& options, const SearchHooks& hooks);

/// Is `a` a better result than `b`? Feasible beats infeasible; then lower objective (feasible) or
/// lower violation (infeasible).
bool Better(const PointValue& a, const PointValue& b, double tolerance);

}  // namespace auv::tuner
