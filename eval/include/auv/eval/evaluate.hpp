#pragma once
/// @file evaluate.hpp
/// One evaluation: entries (a controller with its gains) x scenarios, every entry on every
/// scenario, one RunRecord per run, delivered in run order whatever runs them. `compare`, `run`,
/// `tune`, campaigns and `evaluate` are callers of Evaluate(); who simulates the runs (this
/// process's threads, MPI ranks) is its Backend, so the records are the same for any back end,
/// thread count and rank count.
///
/// Run r of E entries is entry r % E on scenario r / E (scenario-major, the entries' order within).

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "auv/controller_registry.hpp"
#include "auv/eval/run_record.hpp"
#include "auv/eval/scenario_set.hpp"
#include "auv/gains.hpp"
#include "auv/scenario.hpp"
#include "auv/simulator.hpp"

namespace auv::eval {

/// A controller with its gains, evaluated on every scenario.
struct Entry {
  std::string label;
  const ControllerType* controller{nullptr};
  std::shared_ptr<const Gains> gains;
  std::string gains_source{"defaults"};  // file the gains came from, or "defaults"
  bool has_nominal{false};               // true: `nominal` replaces each scenario's nominal model
  NominalModel nominal;                  // what the controller believes (the plant is unchanged)
};

/// The scenario as entry `e`'s controller believes it: `s` with the entry's nominal model.
Scenario Believed(const Entry& e, const Scenario& s);

/// Who simulates the runs of an evaluation.
class Backend {
 public:
  virtual ~Backend() = default;
  /// Runs runs [first, first + count): calls `run(i)` for each (on any thread of any process) and
  /// hands each finished record to `deliver`, one call at a time, in any order. Returns whether
  /// this process received the records (a distributed back end may gather them on one process).
  /// The first exception of a run ends the evaluation; it is rethrown once the workers stopped.
  virtual bool Run(long first,
                   long count,
                   int threads,
                   const std::function<RunRecord(long)>& run,
                   const std::function<void(RunRecord&&)>& deliver) = 0;
};

/// This process's threads (ParallelFor): the default back end.
class ThreadBackend final : public Backend {
 public:
  bool Run(long first,
           long count,
           int threads,
           const std::function<RunRecord(long)>& run,
           const std::function<void(RunRecord&&)>& deliver) override;
};

/// What happens when an entry's gains break a cross-field rule of its controller on a scenario.
enum class InvalidGains {
  kThrow,   // the ConfigError ends the evaluation (compare, run, campaigns)
  kRecord,  // a record with invalid_gains set, e_l, e_b and E_2 NaN, not simulated (tune)
};

struct EvaluateOptions {
  int threads{0};             // per process; 0: one per hardware core
  Backend* backend{nullptr};  // nullptr: this process's threads
  long first{0};              // runs before `first` are not run (a resumed campaign)
  InvalidGains invalid_gains{InvalidGains::kThrow};
  bool keep{true};  // return the records (false: a caller that streams them through `sink`)
  /// Each record, in run order, one call at a time (on the process that receives them).
  std::function<void(const RunRecord&)> sink;
  /// After each record handed on: (runs done, runs in all).
  std::function<void(long done, long total)> progress;
  /// The simulation options of run `run` (its log, progress), on the thread that runs it; local
  /// back ends only (what it points to must outlive the evaluation).
  std::function<void(long run, SimOptions* options)> configure;
  /// Called before run `run` is simulated, on the thread that runs it (tests inject faults here).
  std::function<void(long run)> before_run;
};

struct Evaluation {
  std::vector<RunRecord> records;  // runs [first, end) in order (empty unless kept and received)
  bool received{true};             // this process received the records (false: a non-root rank)
  int threads{1};                  // per process
  double wall_time_s{0};
};

/// Simulates run `run` of entries x scenarios (deterministic: it depends on nothing else).
RunRecord RunOne(const std::vector<Entry>& entries,
                 const std::vector<const Scenario*>& scenarios,
                 long run,
                 const EvaluateOptions& options = {});

/// Every entry on every scenario, runs [options.first, entries x scenarios).
Evaluation Evaluate(const std::vector<Entry>& entries,
                    const std::vector<const Scenario*>& scenarios,
                    const EvaluateOptions& options = {});

/// The scenarios of a set, as Evaluate takes them.
std::vector<const Scenario*> ScenariosOf(const std::vector<SetScenario>& set);

/// Hands records on in run order: a record that finishes ahead of an earlier one waits here.
/// Not thread-safe: the caller serialises Add().
class InOrder {
 public:
  InOrder(long first, long total, std::function<void(RunRecord&&)> sink, std::function<void(long, long)> progress);
  /// Takes a finished record; hands on every record that is now next in order.
  void Add(RunRecord&& record);
  /// The first run not yet handed on.
  long next() const { return next_; }

 private:
  long next_, total_;
  std::function<void(RunRecord&&)> sink_;
  std::function<void(long, long)> progress_;
  std::map<long, RunRecord> pending_;  // finished ahead of `next_`
};

}  // namespace auv::eval
