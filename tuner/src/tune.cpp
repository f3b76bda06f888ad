#include "auv/tuner/tune.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "auv/config_io.hpp"
#include "auv/fields.hpp"
#include "auv/plant.hpp"
#include "auv/simulator.hpp"
#include "auv/trajectory.hpp"
#include "auv/tuner/parallel.hpp"
#include "auv/tuner/report.hpp"
#include "auv/tuner/report_stamp.hpp"

namespace auv {

namespace {

using nlohmann::json;

double Aggregated(std::vector<double> v, Aggregate a, double alpha) {
  if (v.empty()) return 0.0;
  switch (a) {
    case Aggregate::kMean: {
      double s = 0;
      for (const double x : v) s += x;
      return s / static_cast<double>(v.size());
    }
    case Aggregate::kWorst:
      return *std::max_element(v.begin(), v.end());
    case Aggregate::kCvar: {
      // mean of the worst ceil((1 - alpha) N) values
      std::sort(v.begin(), v.end(), [](double x, double y) { return x > y; });
      const std::size_t k =
          std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((1.0 - alpha) * static_cast<double>(v.size()) - 1e-12)));
      double s = 0;
      for (std::size_t i = 0; i < k; ++i) s += v[i];
      return s / static_cast<double>(k);
    }
  }
  return 0.0;
}

bool Completed(const ScenarioRun& r) { return r.outcome == Outcome::kCompleted && !r.invalid_gains; }

json Finite(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json RunJson(const ScenarioRun& r) {
  json j;
  j["scenario"] = r.scenario;
  j["outcome"] = r.invalid_gains ? "invalid_gains" : OutcomeName(r.outcome);
  j["diverged"] = !Completed(r);
  if (!r.message.empty()) j["message"] = r.message;
  j["t_end"] = r.t_end;
  j["score"] = Finite(r.score);
  j["metrics"] = json::parse(MetricsToJson(r.metrics));
  return j;
}

json ValueJson(const PointValue& v) {
  json j;
  j["objective"] = Finite(v.objective);
  j["constraints"] = json::array();
  for (const double c : v.constraints) j["constraints"].push_back(Finite(c));
  return j;
}

std::string Sig(double x) {
  if (!std::isfinite(x)) return "-";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.6g", x);
  return buf;
}

}  // namespace

// ---------------------------------------------------------------- parallel simulation

std::vector<ScenarioRun> RunGains(const TuneJob& job, const std::string& gains_json, const std::vector<JobScenario>& set,
                                  int threads) {
  std::vector<ScenarioRun> runs(set.size());
  ParallelFor(static_cast<int>(set.size()), threads, [&](int i) {
    const Scenario& sc = set[i].scenario;
    ScenarioRun& r = runs[i];
    r.scenario = sc.name;
    r.duration = sc.sim.duration;
    ControllerInstance ci;
    try {
      ci = MakeControllerFromText(job.controller, gains_json, "tuned gains", sc);
    } catch (const ConfigError& e) {
      // gains inside the box can still break a cross-field rule: a finite, recorded failure
      r.invalid_gains = true;
      r.message = e.what();
      r.metrics.e_l = r.metrics.e_b = r.metrics.E_2 = std::nan("");
      return;
    }
    const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
    const Trajectory traj(sc.trajectory);
    const RolloutResult res = Simulate(plant, ci.controller.get(), traj, sc.sim, sc.initial.ToState(), sc.metrics, SimOptions{});
    r.outcome = res.outcome;
    r.message = res.message;
    r.t_end = res.t_end;
    r.metrics = res.metrics;
  });
  return runs;
}

// ---------------------------------------------------------------- objective

std::vector<double> Normalizers(const TuneJob& job, const std::vector<ScenarioRun>& start_runs) {
  std::vector<double> n;
  for (const auto& [metric, weight] : job.objective.terms) {
    (void)weight;
    double sum = 0;
    int k = 0;
    if (job.objective.normalize) {
      for (const ScenarioRun& r : start_runs) {
        if (!Completed(r)) continue;
        const double v = TuneMetric(r.metrics, metric, r.t_end);
        if (std::isfinite(v)) {
          sum += v;
          ++k;
        }
      }
    }
    const double mean = k > 0 ? sum / k : 0.0;
    n.push_back(mean > 1e-12 ? mean : 1.0);
  }
  return n;
}

TuneObjective::TuneObjective(const TuneJob& job, int threads, std::vector<ScenarioRun> start_runs)
    : job_(job), threads_(threads), start_runs_(std::move(start_runs)), normalizers_(Normalizers(job, start_runs_)) {}

double TuneObjective::Score(const ScenarioRun& r) const {
  const double duration = std::max(r.duration, 1e-9);
  const double penalty = job_.objective.divergence_penalty;
  if (!Completed(r)) return penalty * (1.0 - 0.5 * std::clamp(r.t_end / duration, 0.0, 1.0));
  double s = 0;
  for (std::size_t k = 0; k < job_.objective.terms.size(); ++k) {
    const auto& [metric, weight] = job_.objective.terms[k];
    const double v = TuneMetric(r.metrics, metric, r.t_end);
    if (!std::isfinite(v)) return penalty;
    s += weight * v / normalizers_[k];
  }
  return std::min(s, penalty * 0.5);  // a completed run never scores worse than a diverged one
}

PointValue TuneObjective::Evaluate(std::vector<ScenarioRun>* runs) const {
  std::vector<double> scores;
  int diverged = 0;
  for (ScenarioRun& r : *runs) {
    r.score = Score(r);
    scores.push_back(r.score);
    diverged += Completed(r) ? 0 : 1;
  }
  PointValue v;
  v.objective = Aggregated(scores, job_.objective.aggregate, job_.objective.cvar_alpha);
  for (const ConstraintSpec& c : job_.constraints) {
    if (diverged > 0) {
      v.constraints.push_back(job_.objective.divergence_penalty);
      continue;
    }
    std::vector<double> m;
    for (std::size_t i = 0; i < runs->size(); ++i) {
      const ScenarioRun& r = (*runs)[i];
      double x = TuneMetric(r.metrics, c.metric, r.t_end);
      if (c.relative) {
        const bool same_set = runs->size() == start_runs_.size() && start_runs_[i].scenario == r.scenario;
        const double ref = same_set && Completed(start_runs_[i])
                               ? TuneMetric(start_runs_[i].metrics, c.metric, start_runs_[i].t_end)
                               : std::nan("");
        x = ref > 0 ? x / ref : std::nan("");
      }
      m.push_back(x);
    }
    const double agg = Aggregated(m, c.over, job_.objective.cvar_alpha);
    v.constraints.push_back(std::isfinite(agg) ? (agg - c.max) / c.max : job_.objective.divergence_penalty);
  }
  if (job_.never_diverge_constraint) v.constraints.push_back(static_cast<double>(diverged) / static_cast<double>(runs->size()));
  return v;
}

PointValue TuneObjective::operator()(const std::vector<double>& unit_x) const {
  last_runs_ = RunGains(job_, job_.GainsWith(job_.Values(unit_x)), job_.training, threads_);
  return Evaluate(&last_runs_);
}

// ---------------------------------------------------------------- the whole job

TuneResult RunTune(const TuneJob& job, const TuneOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  TuneResult out;
  out.threads = ResolveThreads(options.threads);

  // the starting gains fix the normalizers
  const std::vector<ScenarioRun> start_runs = RunGains(job, job.start_gains_json, job.training, out.threads);
  const TuneObjective objective(job, out.threads, start_runs);
  out.normalizers = objective.normalizers();

  OptimizationProblem problem;
  problem.dimension = static_cast<int>(job.parameters.size());
  problem.constraint_count = job.ConstraintCount();
  for (const TuneParameter& p : job.parameters) problem.start.push_back(p.ToUnit(p.start));
  problem.evaluate = [&objective](const std::vector<double>& x) { return objective(x); };
  SearchHooks hooks;
  if (options.on_evaluation) {
    hooks.on_evaluation = [&](const EvaluationRecord& rec, const OptimizeResult& best) {
      const bool replayed = rec.index < best.replayed;
      options.on_evaluation(rec, best, replayed ? nullptr : &objective.last_runs());
    };
  }
  hooks.stop_requested = options.stop_requested;
  hooks.replay = options.replay;
  hooks.elapsed_before_s = options.elapsed_before_s;
  out.search = Optimize(problem, job.search, hooks);
  out.interrupted = out.search.termination.rfind("stopped on request", 0) == 0;
  out.best_values = job.Values(out.search.best_x);
  if (out.interrupted) {
    out.wall_time_s = options.elapsed_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

  // start, tuned and reference gains on both sets
  std::vector<std::pair<std::string, std::string>> gains = {{"start", job.start_gains_json},
                                                            {"tuned", job.GainsWith(out.best_values)}};
  for (const ReferenceGains& r : job.references) {
    gains.emplace_back(r.label, MakeController(job.controller, r.path, job.training.front().scenario).gains_json);
  }
  for (const auto& [label, g] : gains) {
    GainsEvaluation e;
    e.label = label;
    e.gains_json = g;
    // the start gains' training runs were simulated above (they fixed the normalizers)
    e.training = label == "start" ? start_runs : RunGains(job, g, job.training, out.threads);
    e.training_value = objective.Evaluate(&e.training);
    if (!job.validation.empty()) {
      e.validation = RunGains(job, g, job.validation, out.threads);
      e.validation_value = objective.Evaluate(&e.validation);
    }
    out.evaluations.push_back(std::move(e));
  }
  out.wall_time_s = options.elapsed_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// ---------------------------------------------------------------- outputs

std::string TunedGainsJson(const TuneJob& job, const std::vector<double>& values, const std::string& note) {
  json g = json::parse(job.GainsWith(values));
  g["description"] = "Tuned by `auvtune tune " + job.source + "` (job " + job.name + "). " + note;
  return g.dump(2) + "\n";
}

std::string TuneReportJson(const TuneJob& job, const TuneResult& r) {
  json j;
  StampReport("tune", job.text, r.wall_time_s, &j);
  j["job"] = {{"name", job.name}, {"source", job.source}, {"description", job.description}, {"controller", job.controller},
              {"start_gains", job.gains_path.empty() ? "defaults" : job.gains_path}};
  j["controller"] = job.controller;
  json search;
  search["global"] = job.search.global;
  search["local"] = job.search.local;
  search["starts"] = job.search.starts;
  search["seed"] = job.search.seed;
  search["max_evaluations"] = job.search.max_evaluations;
  search["global_share"] = job.search.global_share;
  search["max_wall_time_s"] = job.search.max_wall_time_s;
  search["phases"] = r.search.phases;
  search["termination"] = r.search.termination;
  search["evaluations"] = r.search.evaluations;
  search["replayed_evaluations"] = r.search.replayed;
  search["threads"] = r.threads;
  search["best_evaluation"] = r.search.best_index;
  search["feasible"] = r.search.feasible;
  j["search"] = search;
  json obj;
  obj["aggregate"] = AggregateName(job.objective.aggregate);
  if (job.objective.aggregate == Aggregate::kCvar) obj["cvar_alpha"] = job.objective.cvar_alpha;
  obj["divergence_penalty"] = job.objective.divergence_penalty;
  obj["terms"] = json::array();
  for (std::size_t k = 0; k < job.objective.terms.size(); ++k) {
    obj["terms"].push_back({{"metric", job.objective.terms[k].first},
                            {"weight", job.objective.terms[k].second},
                            {"normalizer", r.normalizers[k]}});
  }
  j["objective"] = obj;
  // how each constraint was handled, and whether the result meets it
  const bool native_all = (job.search.global.empty() || SupportsConstraints(job.search.global)) &&
                          (job.search.local.empty() || SupportsConstraints(job.search.local));
  const std::string nlopt_handling = native_all ? "NLopt inequality constraint, native to the algorithms"
                                                : "NLopt inequality constraint (AUGLAG where the algorithm has none)";
  json cons = json::array();
  const GainsEvaluation& tuned = r.evaluations.at(1);
  for (std::size_t k = 0; k < job.constraints.size(); ++k) {
    const ConstraintSpec& c = job.constraints[k];
    const double g = tuned.training_value.constraints.at(k);
    cons.push_back({{"metric", c.metric},
                    {"max", c.max},
                    {"over", AggregateName(c.over)},
                    {"relative_to_start", c.relative},
                    {"handling", nlopt_handling},
                    {"value", Finite(c.max * (1.0 + g))},
                    {"satisfied", g <= job.search.constraint_tolerance}});
  }
  int diverged = 0;
  for (const ScenarioRun& s : tuned.training) diverged += Completed(s) ? 0 : 1;
  cons.push_back({{"metric", "never_diverge"},
                  {"handling", job.never_diverge_constraint ? nlopt_handling + " on the diverged fraction"
                                                            : "penalty: a diverged run scores P (1 - t/(2T)) in the objective"},
                  {"value", diverged},
                  {"satisfied", diverged == 0}});
  j["constraints"] = cons;
  json params = json::array();
  for (std::size_t i = 0; i < job.parameters.size(); ++i) {
    const TuneParameter& p = job.parameters[i];
    params.push_back({{"name", p.name},
                      {"lower", p.lower},
                      {"upper", p.upper},
                      {"scale", p.log ? "log" : "linear"},
                      {"start", p.start},
                      {"tuned", r.best_values[i]},
                      {"at_bound", r.best_values[i] <= p.lower * (1 + 1e-9) || r.best_values[i] >= p.upper * (1 - 1e-9)}});
  }
  j["parameters"] = params;
  json best = json::object();
  for (std::size_t i = 0; i < job.parameters.size(); ++i) best[job.parameters[i].name] = r.best_values[i];
  j["best_parameters"] = best;
  j["tuned_gains"] = json::parse(job.GainsWith(r.best_values));
  for (const char* set : {"training", "validation"}) {
    json arr = json::array();
    const bool training = std::string(set) == "training";
    const auto& scen = training ? job.training : job.validation;
    for (std::size_t i = 0; i < scen.size(); ++i) {
      json row;
      row["scenario"] = scen[i].scenario.name;
      row["origin"] = scen[i].origin;
      for (const GainsEvaluation& e : r.evaluations) row[e.label] = RunJson((training ? e.training : e.validation)[i]);
      arr.push_back(row);
    }
    j[set] = arr;
  }
  json summary = json::object();
  for (const GainsEvaluation& e : r.evaluations) {
    summary[e.label] = {{"training", ValueJson(e.training_value)}};
    if (!job.validation.empty()) summary[e.label]["validation"] = ValueJson(e.validation_value);
  }
  j["summary"] = summary;
  json conv = json::array();
  double best_so_far = HUGE_VAL;
  bool best_feasible = false;
  for (const EvaluationRecord& e : r.search.history) {
    const bool feasible = e.value.Violation() <= job.search.constraint_tolerance;
    if ((feasible && (!best_feasible || e.value.objective < best_so_far)) ||
        (!feasible && !best_feasible && e.value.objective < best_so_far)) {
      best_so_far = e.value.objective;
      best_feasible = best_feasible || feasible;
    }
    conv.push_back({{"evaluation", e.index},
                    {"phase", e.phase},
                    {"objective", Finite(e.value.objective)},
                    {"feasible", feasible},
                    {"best_objective", Finite(best_so_far)}});
  }
  j["convergence"] = conv;
  j["outcome"] = r.interrupted ? "interrupted" : "completed";
  return j.dump(2) + "\n";
}

std::string TuneSummaryMarkdown(const TuneJob& job, const TuneResult& r) {
  std::ostringstream md;
  md << "# Tuning job `" << job.name << "` (" << job.controller << ")\n\n";
  if (!job.description.empty()) md << job.description << "\n\n";
  md << "Regenerate: `./build/tuner/auvtune tune " << job.source << "`. Job hash `" << Fnv1aHex(job.text) << "`.\n\n";
  md << "- Search: ";
  for (std::size_t i = 0; i < r.search.phases.size(); ++i) md << (i ? "; " : "") << r.search.phases[i];
  md << ".\n- Seed " << job.search.seed << ", " << job.search.starts << " start(s); " << r.search.evaluations
     << " evaluations (best at #" << r.search.best_index << "); termination: " << r.search.termination << ".\n";
  md << "- Objective: " << AggregateName(job.objective.aggregate);
  if (job.objective.aggregate == Aggregate::kCvar) md << " (alpha " << job.objective.cvar_alpha << ")";
  md << " over " << job.training.size() << " training scenario(s) of ";
  for (std::size_t k = 0; k < job.objective.terms.size(); ++k) {
    md << (k ? " + " : "") << job.objective.terms[k].second << " " << job.objective.terms[k].first << "/"
       << Sig(r.normalizers[k]);
  }
  md << "; a diverged run scores " << job.objective.divergence_penalty << " (1 - t/(2T)).\n";
  for (const ConstraintSpec& c : job.constraints) {
    md << "- Constraint: " << AggregateName(c.over) << " " << c.metric << (c.relative ? " / (its start value)" : "")
       << " <= " << c.max << ".\n";
  }
  md << "\n## Parameters\n\n| parameter | bounds | scale | start | tuned |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < job.parameters.size(); ++i) {
    const TuneParameter& p = job.parameters[i];
    md << "| `" << p.name << "` | [" << Sig(p.lower) << ", " << Sig(p.upper) << "] | " << (p.log ? "log" : "linear")
       << " | " << Sig(p.start) << " | " << Sig(r.best_values[i]) << " |\n";
  }
  const char* metrics[] = {"e_l", "e_b", "E_2", "L2_tau1", "L2_tau23"};
  for (const bool training : {true, false}) {
    const auto& scen = training ? job.training : job.validation;
    if (scen.empty()) continue;
    md << "\n## " << (training ? "Training" : "Validation (held out)") << " scenarios\n\n";
    md << "| scenario | gains | e_l (m) | e_b (m) | E_2 (m) | L2τ1 (N) | L2τ23 (N m) | score | outcome |\n";
    md << "|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < scen.size(); ++i) {
      for (const GainsEvaluation& e : r.evaluations) {
        const ScenarioRun& s = (training ? e.training : e.validation)[i];
        md << "| " << s.scenario << " | " << e.label;
        for (const char* m : metrics) md << " | " << FixedOrDash(TuneMetric(s.metrics, m, s.t_end), 4);
        md << " | " << FixedOrDash(s.score, 4) << " | " << (s.invalid_gains ? "invalid gains" : OutcomeName(s.outcome)) << " |\n";
      }
    }
    md << "\n| gains | objective (" << AggregateName(job.objective.aggregate) << " score) |\n|---|---|\n";
    for (const GainsEvaluation& e : r.evaluations) {
      md << "| " << e.label << " | " << FixedOrDash((training ? e.training_value : e.validation_value).objective, 4) << " |\n";
    }
  }
  if (!job.validation.empty()) {
    md << "\nValidation scenarios:\n\n";
    for (const JobScenario& s : job.validation) md << "- `" << s.scenario.name << "`: " << s.origin << "\n";
  }
  return md.str();
}

std::string CheckpointJson(const TuneJob& job, const OptimizeResult& partial, double elapsed_s) {
  json j;
  j["checkpoint_version"] = 1;
  j["job"] = job.name;
  j["job_hash"] = Fnv1aHex(job.text);
  j["elapsed_s"] = elapsed_s;
  j["evaluations"] = json::array();
  for (const EvaluationRecord& e : partial.history) {
    j["evaluations"].push_back({{"x", e.x}, {"objective", e.value.objective}, {"constraints", e.value.constraints}});
  }
  if (partial.best_index >= 0) {
    j["best_evaluation"] = partial.best_index;
    j["best_objective"] = partial.best.objective;
    j["best_parameters"] = json::object();
    const std::vector<double> v = job.Values(partial.best_x);
    for (std::size_t i = 0; i < v.size(); ++i) j["best_parameters"][job.parameters[i].name] = v[i];
    j["best_gains"] = json::parse(job.GainsWith(v));
  }
  return j.dump(1) + "\n";
}

std::vector<EvaluationRecord> ReadCheckpoint(const std::string& path, const TuneJob& job, double* elapsed_s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "", "cannot open the checkpoint");
  std::ostringstream ss;
  ss << in.rdbuf();
  CheckJsonText(ss.str(), path);
  const json j = json::parse(ss.str());
  auto fail = [&](const std::string& at, const std::string& rule) { return ConfigError(path, at, "", rule); };
  if (!j.is_object() || j.value("checkpoint_version", 0) != 1) throw fail("/checkpoint_version", "must be 1");
  if (j.value("job_hash", "") != Fnv1aHex(job.text)) {
    throw fail("/job_hash", "belongs to another job or an edited job file (" + j.value("job", std::string("?")) +
                                "); resume needs the same job");
  }
  *elapsed_s = j.value("elapsed_s", 0.0);
  std::vector<EvaluationRecord> out;
  const json& evs = j.at("evaluations");
  for (std::size_t i = 0; i < evs.size(); ++i) {
    const json& e = evs[i];
    const std::string at = "/evaluations/" + std::to_string(i);
    EvaluationRecord r;
    r.index = static_cast<int>(i);
    if (!e.contains("x") || !e["x"].is_array() || e["x"].size() != job.parameters.size()) {
      throw fail(at + "/x", "must have one coordinate per parameter");
    }
    r.x = e["x"].get<std::vector<double>>();
    if (!e.contains("objective") || !e["objective"].is_number()) throw fail(at + "/objective", "must be a number");
    r.value.objective = e["objective"].get<double>();
    r.value.constraints = e.at("constraints").get<std::vector<double>>();
    if (static_cast<int>(r.value.constraints.size()) != job.ConstraintCount()) {
      throw fail(at + "/constraints", "has the wrong number of constraints");
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace auv
