#include "auv/eval/evaluate.hpp"

#include <chrono>
#include <cmath>
#include <mutex>

#include "auv/config_io.hpp"
#include "auv/parallel.hpp"

namespace auv::eval {

Scenario Believed(const Entry& e, const Scenario& s) {
  Scenario b = s;
  if (e.has_nominal) b.nominal = e.nominal;
  return b;
}

bool ThreadBackend::Run(long first,
                        long count,
                        int threads,
                        const std::function<RunRecord(long)>& run,
                        const std::function<void(RunRecord&&)>& deliver) {
  std::mutex mu;
  ParallelFor(static_cast<int>(count), threads, [&](int i) {
    RunRecord r = run(first + i);
    std::lock_guard<std::mutex> lock(mu);
    deliver(std::move(r));
  });
  return true;
}

RunRecord RunOne(const std::vector<Entry>& entries,
                 const std::vector<const Scenario*>& scenarios,
                 long run,
                 const EvaluateOptions& options) {
  const long n_entries = static_cast<long>(entries.size());
  RunRecord r;
  r.run = run;
  r.entry = static_cast<int>(run % n_entries);
  r.scenario_index = static_cast<int>(run / n_entries);
  const Entry& e = entries[static_cast<std::size_t>(r.entry)];
  const Scenario& sc = *scenarios[static_cast<std::size_t>(r.scenario_index)];
  r.scenario = sc.name;
  r.duration = sc.sim.duration;
  if (options.before_run) options.before_run(run);
  std::unique_ptr<Controller> controller;
  try {
    controller = e.controller->make(*e.gains, ContextOf(e.has_nominal ? Believed(e, sc) : sc));
  } catch (const ConfigError& error) {
    if (options.invalid_gains == InvalidGains::kThrow) throw;
    // gains inside a search box can still break a cross-field rule: a finite, recorded failure
    r.invalid_gains = true;
    r.message = error.what();
    r.metrics.e_l = r.metrics.e_b = r.metrics.E_2 = std::nan("");
    return r;
  }
  SimOptions sim;
  if (options.configure) options.configure(run, &sim);
  const auto t0 = std::chrono::steady_clock::now();
  static_cast<RolloutResult&>(r) = Simulate(sc, controller.get(), sim);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Evaluation Evaluate(const std::vector<Entry>& entries,
                    const std::vector<const Scenario*>& scenarios,
                    const EvaluateOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation out;
  const long total = static_cast<long>(entries.size() * scenarios.size());
  const long first = std::min(std::max(0L, options.first), total);
  out.threads = std::min(ResolveThreads(options.threads), static_cast<int>(std::max(1L, total - first)));
  if (options.keep) out.records.reserve(static_cast<std::size_t>(total - first));
  InOrder in_order(
      first,
      total,
      [&](RunRecord&& r) {
        if (options.sink) options.sink(r);
        if (options.keep) out.records.push_back(std::move(r));
      },
      options.progress);
  ThreadBackend threads;
  Backend* backend = options.backend ? options.backend : &threads;
  if (first < total) {
    out.received = backend->Run(
        first,
        total - first,
        out.threads,
        [&](long run) { return RunOne(entries, scenarios, run, options); },
        [&](RunRecord&& r) { in_order.Add(std::move(r)); });
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<const Scenario*> ScenariosOf(const std::vector<SetScenario>& set) {
  std::vector<const Scenario*> out;
  out.reserve(set.size());
  for (const SetScenario& s : set) out.push_back(&s.scenario);
  return out;
}

InOrder::InOrder(long first,
                 long total,
                 std::function<void(RunRecord&&)> sink,
                 std::function<void(long, long)> progress)
    : next_(first), total_(total), sink_(std::move(sink)), progress_(std::move(progress)) {}

void InOrder::Add(RunRecord&& record) {
  const long run = record.run;
  pending_.emplace(run, std::move(record));
  for (auto it = pending_.find(next_); it != pending_.end(); it = pending_.find(next_)) {
    sink_(std::move(it->second));
    pending_.erase(it);
    ++next_;
    if (progress_) progress_(next_, total_);
  }
}

}  // namespace auv::eval
