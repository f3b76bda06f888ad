#include "auv/suite_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>

#include "auv/config_io.hpp"
#include "auv/parallel.hpp"

namespace auv {

const RunRecord* TableResult::Find(const std::string& label) const {
  for (const RunRecord& r : runs) {
    if (r.label == label) return &r;
  }
  return nullptr;
}

CompareResult RunSuite(const Suite& suite, const CompareOptions& options) {
  struct Task {
    std::size_t table;
    std::unique_ptr<Controller> controller;
    RunRecord record;
    Log log;
  };
  const auto t0 = std::chrono::steady_clock::now();
  CompareResult out;
  std::vector<Task> tasks;
  // build every controller first: bad gains fail before any work is done
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) {
    const Scenario& sc = suite.scenarios[s].scenario;
    for (const SuiteController& c : suite.controllers) {
      // an entry may carry its own nominal model (the controller's belief; the plant is unchanged)
      Scenario believed = sc;
      if (c.has_nominal) believed.nominal = c.nominal;
      ControllerInstance ci = MakeController(c.name, c.gains_path, believed);
      Task t;
      t.table = s;
      t.controller = std::move(ci.controller);
      t.record.scenario = std::move(believed);
      t.record.controller = ci.type;
      t.record.label = c.label.empty() ? ci.name() : c.label;
      t.record.gains = ci.gains;
      t.record.gains_source = ci.gains_source;
      tasks.push_back(std::move(t));
    }
  }
  const int jobs = std::min(ResolveThreads(options.jobs), static_cast<int>(std::max<std::size_t>(1, tasks.size())));
  out.jobs = jobs;
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  std::vector<std::string> errors(tasks.size());
  ParallelFor(static_cast<int>(tasks.size()), jobs, [&](int i) {
    Task& t = tasks[i];
    try {
      const Scenario& sc = suite.scenarios[t.table].scenario;
      const auto s0 = std::chrono::steady_clock::now();
      SimOptions sim_opt;
      sim_opt.log = options.log_every > 0 ? &t.log : nullptr;
      sim_opt.log_every = std::max(1, options.log_every);
      const RolloutResult r = Simulate(sc, t.controller.get(), sim_opt);
      t.record.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
      t.record.outcome = r.outcome;
      t.record.message = r.message;
      t.record.t_end = r.t_end;
      t.record.metrics = r.metrics;
      t.record.legs = r.legs;
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    const int n = ++done;
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(n, static_cast<int>(tasks.size()));
    }
  });
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error("compare: " + e);
  }
  out.tables.resize(suite.scenarios.size());
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) out.tables[s].scenario = &suite.scenarios[s];
  for (Task& t : tasks) {
    out.tables[t.table].runs.push_back(std::move(t.record));
    out.tables[t.table].logs.push_back(std::move(t.log));
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace auv
