#include "auv/tuner/tune.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "auv/config_io.hpp"
#include "auv/fields.hpp"
#include "auv/parallel.hpp"

namespace auv::tuner {
namespace {

using io::Json;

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
      const std::size_t k = std::max<std::size_t>(
          1, static_cast<std::size_t>(std::ceil((1.0 - alpha) * static_cast<double>(v.size()) - 1e-12)));
      double s = 0;
      for (std::size_t i = 0; i < k; ++i) s += v[i];
      return s / static_cast<double>(k);
    }
  }
  return 0.0;
}

double Elapsed(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// ---------------------------------------------------------------- parallel simulation

std::vector<ScenarioRun> RunGains(const TuneJob& job,
                                  const Gains& gains,
                                  const std::vector<eval::SetScenario>& set,
                                  int threads,
                                  eval::Backend* backend) {
  eval::Entry entry;
  entry.label = job.controller->name;
  entry.controller = job.controller;
  entry.gains = std::shared_ptr<const Gains>(std::shared_ptr<const Gains>(), &gains);  // not owned
  eval::EvaluateOptions o;
  o.threads = threads;
  o.backend = backend;
  o.invalid_gains = eval::InvalidGains::kRecord;
  eval::Evaluation ev = eval::Evaluate({entry}, eval::ScenariosOf(set), o);
  std::vector<ScenarioRun> runs(ev.records.size());
  for (std::size_t i = 0; i < runs.size(); ++i) static_cast<eval::RunRecord&>(runs[i]) = std::move(ev.records[i]);
  return runs;
}

// ---------------------------------------------------------------- objective

std::vector<double> Normalizers(const TuneJob& job, const std::vector<ScenarioRun>& start_runs) {
  std::vector<double> n;
  for (const auto& term : job.objective.terms) {
    double sum = 0;
    int k = 0;
    if (job.objective.normalize) {
      for (const ScenarioRun& r : start_runs) {
        if (!r.completed()) continue;
        const double v = TuneMetric(r.metrics, term.first, r.t_end);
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

TuneObjective::TuneObjective(const TuneJob& job,
                             int threads,
                             std::vector<ScenarioRun> start_runs,
                             eval::Backend* backend)
    : job_(job),
      threads_(threads),
      backend_(backend),
      start_runs_(std::move(start_runs)),
      normalizers_(Normalizers(job, start_runs_)) {}

double TuneObjective::Score(const ScenarioRun& r) const {
  const double duration = std::max(r.duration, 1e-9);
  const double penalty = job_.objective.divergence_penalty;
  if (!r.completed()) return penalty * (1.0 - 0.5 * std::clamp(r.t_end / duration, 0.0, 1.0));
  double s = 0;
  std::size_t k = 0;
  for (const auto& [metric, weight] : job_.objective.terms) {
    const double v = TuneMetric(r.metrics, metric, r.t_end);
    if (!std::isfinite(v)) return penalty;
    s += weight * v / normalizers_[k++];
  }
  return std::min(s, penalty * 0.5);  // a completed run never scores worse than a diverged one
}

PointValue TuneObjective::Evaluate(std::vector<ScenarioRun>* runs, const std::vector<ScenarioRun>* reference) const {
  return Value(runs, reference, false);
}

PointValue TuneObjective::SearchValue(std::vector<ScenarioRun>* runs) const { return Value(runs, nullptr, true); }

PointValue TuneObjective::Value(std::vector<ScenarioRun>* runs,
                                const std::vector<ScenarioRun>* reference,
                                bool split) const {
  const std::vector<ScenarioRun>& ref_runs = reference != nullptr ? *reference : start_runs_;
  std::vector<double> scores;
  int diverged = 0;
  for (ScenarioRun& r : *runs) {
    r.score = Score(r);
    scores.push_back(r.score);
    diverged += r.completed() ? 0 : 1;
  }
  PointValue v;
  v.objective = Aggregated(scores, job_.objective.aggregate, job_.objective.cvar_alpha);
  v.failed = diverged;
  for (const ConstraintSpec& c : job_.constraints) {
    // a split constraint: (m_i - max) / max for each run i, whose max is the worst run's value
    const bool each = split && job_.SplitForSearch(c);
    if (diverged > 0) {
      v.constraints.insert(v.constraints.end(), each ? runs->size() : 1, job_.objective.divergence_penalty);
      continue;
    }
    std::vector<double> m;
    for (std::size_t i = 0; i < runs->size(); ++i) {
      const ScenarioRun& r = (*runs)[i];
      double x = TuneMetric(r.metrics, c.metric, r.t_end);
      if (c.relative) {
        const bool same_set = runs->size() == ref_runs.size() && ref_runs[i].scenario == r.scenario;
        const double ref = same_set && ref_runs[i].completed()
                               ? TuneMetric(ref_runs[i].metrics, c.metric, ref_runs[i].t_end)
                               : std::nan("");
        x = ref > 0 ? x / ref : std::nan("");
      }
      m.push_back(x);
    }
    const auto bound = [&](double x) {
      return std::isfinite(x) ? (x - c.max) / c.max : job_.objective.divergence_penalty;
    };
    if (each) {
      for (const double x : m) v.constraints.push_back(bound(x));
    } else {
      v.constraints.push_back(bound(Aggregated(m, c.over, job_.objective.cvar_alpha)));
    }
  }
  if (job_.never_diverge_constraint) {
    v.constraints.push_back(static_cast<double>(diverged) / static_cast<double>(runs->size()));
  }
  return v;
}

PointValue TuneObjective::operator()(const std::vector<double>& unit_x) const {
  RunTraining(job_.Values(unit_x));
  return SearchValue(&last_runs_);
}

void TuneObjective::RunTraining(const std::vector<double>& values) const {
  const std::unique_ptr<Gains> gains = job_.GainsWith(values);
  last_runs_ = RunGains(job_, *gains, job_.training, threads_, backend_);
}

PointValue TuneObjective::AtValues(const std::vector<double>& values) const {
  RunTraining(values);
  return Evaluate(&last_runs_);
}

// ---------------------------------------------------------------- the whole job

std::vector<GainsEvaluation> EvaluateGains(const TuneJob& job,
                                           const TuneObjective& objective,
                                           const std::vector<ScenarioRun>& start_runs,
                                           const std::vector<LabelledGains>& gains,
                                           int threads,
                                           eval::Backend* backend) {
  std::vector<LabelledGains> all = {{"start", job.start_gains, job.gains_path.empty() ? "defaults" : job.gains_path}};
  all.insert(all.end(), gains.begin(), gains.end());
  std::vector<GainsEvaluation> out;
  std::vector<ScenarioRun> start_validation;  // the reference of the relative constraints on the validation set
  for (std::size_t k = 0; k < all.size(); ++k) {
    const LabelledGains& g = all[k];
    GainsEvaluation e;
    e.label = g.label;
    e.gains = g.gains;
    e.source = g.source;
    // the start gains' training runs were simulated before (they fixed the normalizers)
    e.training = k == 0 ? start_runs : RunGains(job, *g.gains, job.training, threads, backend);
    e.training_value = objective.Evaluate(&e.training);
    if (!job.validation.empty()) {
      e.validation = RunGains(job, *g.gains, job.validation, threads, backend);
      if (k == 0) start_validation = e.validation;
      e.validation_value = objective.Evaluate(&e.validation, &start_validation);
    }
    out.push_back(std::move(e));
  }
  return out;
}

TuneResult RunTune(const TuneJob& job, const TuneOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  TuneResult out;
  out.threads = ResolveThreads(options.threads);

  // the starting gains fix the normalizers
  eval::Backend* backend = options.backend;
  const std::vector<ScenarioRun> start_runs = RunGains(job, *job.start_gains, job.training, out.threads, backend);
  const TuneObjective objective(job, out.threads, start_runs, backend);
  out.normalizers = objective.normalizers();

  OptimizationProblem problem;
  problem.dimension = static_cast<int>(job.parameters.size());
  problem.constraint_count = job.SearchConstraintCount();
  // the metric constraints are normalised, (metric - max) / max: the margin is a fraction of the
  // bound; the never-diverge constraint (the fraction of runs that diverged, last) has none
  problem.constraint_margins.assign(problem.constraint_count - (job.never_diverge_constraint ? 1 : 0),
                                    job.search.constraint_margin);
  // "each_polish": the starts see each split bound as the max of its parts (the bound as stated)
  if (job.search.worst_constraints == "each_polish") problem.constraint_groups = job.SearchConstraintGroups();
  bool start_inside = true;  // the start's unit point maps back to the start gains exactly
  for (const TuneParameter& p : job.parameters) {
    problem.start.push_back(p.ToUnit(p.start));
    start_inside = start_inside && p.ToValue(problem.start.back()) == p.start;
  }
  problem.evaluate = [&objective](const std::vector<double>& x) { return objective(x); };
  // the start gains were simulated above: the search knows their value without evaluating them again
  std::vector<ScenarioRun> start_copy = start_runs;
  if (start_inside) problem.known.emplace_back(problem.start, objective.SearchValue(&start_copy));
  SearchHooks hooks;
  hooks.on_evaluation = [&](const EvaluationRecord& rec, const OptimizeResult& best) {
    const bool replayed = rec.replayed;
    const int n = rec.index + 1;
    if (n % job.checkpoint_every == 0) {
      WriteCheckpoint(options.checkpoints,
                      job,
                      best,
                      options.elapsed_before_s + Elapsed(t0),
                      "Best so far at evaluation " + std::to_string(n) + ".");
    }
    if (options.on_evaluation) options.on_evaluation(rec, best, replayed ? nullptr : &objective.last_runs());
  };
  hooks.stop_requested = options.stop_requested;
  hooks.replay = options.replay;
  hooks.elapsed_before_s = options.elapsed_before_s;
  hooks.agree = options.agree;
  hooks.run_starts = options.run_starts;
  out.search = Optimize(problem, job.search, hooks);
  out.interrupted = out.search.termination.rfind("stopped on request", 0) == 0;
  // no evaluation at all (stopped before the first): the best values are the start's
  std::vector<double> best_x = out.search.best_x;
  if (out.search.best_index < 0) best_x = problem.start;
  out.best_values = job.Values(best_x);
  out.wall_time_s = options.elapsed_before_s + Elapsed(t0);
  if (out.interrupted) {
    WriteCheckpoint(options.checkpoints,
                    job,
                    out.search,
                    out.wall_time_s,
                    "Best so far (interrupted after " + std::to_string(out.search.evaluations) + " evaluations).");
    return out;
  }
  std::vector<LabelledGains> scored = {
      {"tuned", std::shared_ptr<const Gains>(job.GainsWith(out.best_values)), "tuned"}};
  for (const ReferenceGains& r : job.references) scored.push_back({r.label, r.gains, r.path});
  out.evaluations = EvaluateGains(job, objective, start_runs, scored, out.threads, backend);
  out.wall_time_s = options.elapsed_before_s + Elapsed(t0);
  return out;
}

Json TunedGainsFile(const TuneJob& job, const std::vector<double>& values, const std::string& note) {
  const std::unique_ptr<Gains> g = job.GainsWith(values);
  Json j = GainsJson(*job.controller, *g);
  j["description"] = Json("Tuned by `auvtune tune " + job.source + "` (job " + job.name + "). " + note);
  return j;
}

}  // namespace auv::tuner
