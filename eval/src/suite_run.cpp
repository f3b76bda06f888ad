#include "auv/eval/suite_run.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "auv/config_io.hpp"

namespace auv::eval {

const LabelledRun* TableResult::Find(const std::string& label) const {
  for (const LabelledRun& r : runs) {
    if (r.label == label) return &r;
  }
  return nullptr;
}

LabelledRun Labelled(RunRecord r, const Entry& e, const Scenario& s) {
  LabelledRun out;
  static_cast<RunRecord&>(out) = std::move(r);
  out.believed = Believed(e, s);
  out.controller = e.controller;
  out.label = e.label.empty() ? e.controller->name : e.label;
  out.gains = e.gains;
  out.gains_source = e.gains_source;
  return out;
}

std::vector<Entry> SuiteEntries(const Suite& suite) {
  std::vector<Entry> entries;
  for (const SuiteController& c : suite.controllers) {
    Entry e;
    e.controller = &FindControllerType(c.name, "--controller");
    std::string source;
    e.gains = LoadGains(*e.controller, c.gains_path, &source);
    e.gains_source = source.empty() ? "defaults" : source;
    e.label = c.label.empty() ? e.controller->name : c.label;
    e.has_nominal = c.has_nominal;
    e.nominal = c.nominal;
    entries.push_back(std::move(e));
  }
  return entries;
}

CompareResult RunSuite(const Suite& suite, const CompareOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Entry> entries = SuiteEntries(suite);
  std::vector<const Scenario*> scenarios;
  for (const SuiteScenario& s : suite.scenarios) scenarios.push_back(&s.scenario);
  // build every controller first: bad gains fail before any work is done
  for (const Scenario* sc : scenarios) {
    for (const Entry& e : entries) MakeController(*e.controller, e.gains, Believed(e, *sc), e.gains_source);
  }
  const std::size_t total = entries.size() * scenarios.size();
  std::vector<Log> logs(total);
  EvaluateOptions eo;
  eo.threads = options.jobs;
  eo.configure = [&](long run, SimOptions* sim) {
    sim->log = options.log_every > 0 ? &logs[static_cast<std::size_t>(run)] : nullptr;
    sim->log_every = std::max(1, options.log_every);
  };
  if (options.progress) {
    eo.progress = [&](long done, long all) { options.progress(static_cast<int>(done), static_cast<int>(all)); };
  }
  Evaluation ev;
  try {
    ev = Evaluate(entries, scenarios, eo);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("compare: ") + e.what());
  }
  CompareResult out;
  out.jobs = ev.threads;
  out.tables.resize(suite.scenarios.size());
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) out.tables[s].scenario = &suite.scenarios[s];
  for (RunRecord& r : ev.records) {
    const std::size_t s = static_cast<std::size_t>(r.scenario_index);
    const Entry& e = entries[static_cast<std::size_t>(r.entry)];
    const std::size_t run = static_cast<std::size_t>(r.run);
    out.tables[s].runs.push_back(Labelled(std::move(r), e, *scenarios[s]));
    out.tables[s].logs.push_back(std::move(logs[run]));
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace auv::eval
