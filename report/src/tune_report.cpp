#include "auv/report/tune_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "auv/config_io.hpp"
#include "auv/io/field_io.hpp"
#include "auv/io/hash.hpp"
#include "auv/report/stamp.hpp"

namespace auv::report {
namespace {

using io::Json;
using tuner::Aggregate;
using tuner::AggregateName;
using tuner::ConstraintSpec;
using tuner::GainsEvaluation;
using tuner::ScenarioRun;
using tuner::TuneJob;
using tuner::TuneParameter;
using tuner::TuneResult;

Json RunJson(const ScenarioRun& r) {
  Json j = Json::Object();
  j["scenario"] = Json(r.scenario);
  j["outcome"] = Json(r.invalid_gains ? "invalid_gains" : OutcomeName(r.outcome));
  j["diverged"] = Json(!r.completed());
  if (!r.message.empty()) j["message"] = Json(r.message);
  j["t_end"] = Json(r.t_end);
  j["score"] = Json(r.score);
  j["metrics"] = MetricsJson(r.metrics);
  return j;
}

Json ValueJson(const tuner::PointValue& v) {
  return Json::Object({{"objective", Json(v.objective)}, {"constraints", Json(v.constraints)}});
}

Json SearchJson(const TuneJob& job, const TuneResult& r) {
  // every option of the search (the job's and the defaults it left out), so the report alone
  // reproduces it, then what the search did
  Json s = io::ToJson(job.search);
  s["phases"] = Json(r.search.phases);
  s["termination"] = Json(r.search.termination);
  s["evaluations"] = Json(r.search.evaluations);
  s["replayed_evaluations"] = Json(r.search.replayed);
  s["repeated_points"] = Json(r.search.cache_hits);
  s["threads"] = Json(r.threads);
  s["ranks"] = Json(r.ranks);
  s["start_groups"] = Json(r.search.start_groups);
  s["best_evaluation"] = Json(r.search.best_index);
  s["feasible"] = Json(r.search.feasible);
  return s;
}

// the job's objective with the normalizers its start gains gave
Json ObjectiveJson(const TuneJob& job, const std::vector<double>& normalizers) {
  Json obj = Json::Object();
  obj["aggregate"] = Json(AggregateName(job.objective.aggregate));
  if (job.objective.aggregate == Aggregate::kCvar) obj["cvar_alpha"] = Json(job.objective.cvar_alpha);
  obj["divergence_penalty"] = Json(job.objective.divergence_penalty);
  obj["terms"] = Json::Array();
  std::size_t k = 0;
  for (const auto& [metric, weight] : job.objective.terms) {
    obj["terms"].Push(
        Json::Object({{"metric", Json(metric)}, {"weight", Json(weight)}, {"normalizer", Json(normalizers[k++])}}));
  }
  return obj;
}

// the job as reports name it
Json JobJson(const TuneJob& job) {
  return Json::Object({{"name", Json(job.name)},
                       {"source", Json(job.source)},
                       {"description", Json(job.description)},
                       {"controller", Json(job.controller->name)},
                       {"start_gains", Json(job.gains_path.empty() ? "defaults" : job.gains_path)}});
}

// how each constraint was handled, and whether the result meets it
Json ConstraintsJson(const TuneJob& job, const TuneResult& r) {
  const bool native_all = (job.search.global.empty() || tuner::SupportsConstraints(job.search.global)) &&
                          (job.search.local.empty() || tuner::SupportsConstraints(job.search.local));
  const std::string nlopt_handling = native_all ? "NLopt inequality constraint, native to the algorithms"
                                                : "NLopt inequality constraint (AUGLAG where the algorithm has none)";
  Json cons = Json::Array();
  const GainsEvaluation& tuned = r.evaluations.at(1);
  for (std::size_t k = 0; k < job.constraints.size(); ++k) {
    const ConstraintSpec& c = job.constraints[k];
    const double g = tuned.training_value.constraints.at(k);
    cons.Push(Json::Object({{"metric", Json(c.metric)},
                            {"max", Json(c.max)},
                            {"over", Json(AggregateName(c.over))},
                            {"relative_to_start", Json(c.relative)},
                            {"handling", Json(nlopt_handling)},
                            {"value", Json(c.max * (1.0 + g))},
                            {"satisfied", Json(g <= job.search.constraint_tolerance)}}));
  }
  int diverged = 0;
  for (const ScenarioRun& s : tuned.training) diverged += s.completed() ? 0 : 1;
  cons.Push(Json::Object({{"metric", Json("never_diverge")},
                          {"handling",
                           Json(job.never_diverge_constraint
                                    ? nlopt_handling + " on the diverged fraction"
                                    : std::string("penalty: a diverged run scores P (1 - t/(2T)) in the objective"))},
                          {"value", Json(diverged)},
                          {"satisfied", Json(diverged == 0)}}));
  return cons;
}

Json ParametersJson(const TuneJob& job, const TuneResult& r) {
  Json params = Json::Array();
  for (std::size_t i = 0; i < job.parameters.size(); ++i) {
    const TuneParameter& p = job.parameters[i];
    params.Push(Json::Object(
        {{"name", Json(p.name)},
         {"lower", Json(p.lower)},
         {"upper", Json(p.upper)},
         {"scale", Json(p.log ? "log" : "linear")},
         {"start", Json(p.start)},
         {"tuned", Json(r.best_values[i])},
         {"at_bound", Json(r.best_values[i] <= p.lower * (1 + 1e-9) || r.best_values[i] >= p.upper * (1 - 1e-9))}}));
  }
  return params;
}

// every scenario of a set with the runs of every gains evaluated
Json ScenarioSetJson(const TuneJob& job, const TuneResult& r, bool training) {
  Json arr = Json::Array();
  const auto& scen = training ? job.training : job.validation;
  for (std::size_t i = 0; i < scen.size(); ++i) {
    Json row = Json::Object();
    row["scenario"] = Json(scen[i].scenario.name);
    row["origin"] = Json(scen[i].origin);
    for (const GainsEvaluation& e : r.evaluations) row[e.label] = RunJson((training ? e.training : e.validation)[i]);
    arr.Push(row);
  }
  return arr;
}

// the objective of every evaluation and the best so far, as the search judges it (tuner::Better:
// feasible ones first, then the lower objective; among infeasible ones the lower violation)
Json ConvergenceJson(const TuneJob& job, const TuneResult& r) {
  Json conv = Json::Array();
  const tuner::PointValue* best = nullptr;
  for (const tuner::EvaluationRecord& e : r.search.history) {
    const bool feasible = e.value.Violation() <= job.search.constraint_tolerance;
    if (!best || tuner::Better(e.value, *best, job.search.constraint_tolerance)) best = &e.value;
    conv.Push(Json::Object({{"evaluation", Json(e.index)},
                            {"phase", Json(e.phase)},
                            {"objective", Json(e.value.objective)},
                            {"feasible", Json(feasible)},
                            {"diverged", Json(e.value.failed > 0)},
                            {"best_objective", Json(best->objective)}}));
  }
  return conv;
}

}  // namespace

Json TuneReportJson(const TuneJob& job, const TuneResult& r) {
  Json j = Json::Object();
  StampReport("tune", job.text, r.wall_time_s, &j);
  j["job"] = JobJson(job);
  j["controller"] = Json(job.controller->name);
  j["search"] = SearchJson(job, r);
  j["objective"] = ObjectiveJson(job, r.normalizers);
  j["constraints"] = ConstraintsJson(job, r);
  j["parameters"] = ParametersJson(job, r);
  Json best = Json::Object();
  for (std::size_t i = 0; i < job.parameters.size(); ++i) best[job.parameters[i].name] = Json(r.best_values[i]);
  j["best_parameters"] = best;
  j["tuned_gains"] = GainsJson(*job.controller, *job.GainsWith(r.best_values));
  j["training"] = ScenarioSetJson(job, r, true);
  j["validation"] = ScenarioSetJson(job, r, false);
  Json summary = Json::Object();
  for (const GainsEvaluation& e : r.evaluations) {
    summary[e.label] = Json::Object({{"training", ValueJson(e.training_value)}});
    if (!job.validation.empty()) summary[e.label]["validation"] = ValueJson(e.validation_value);
  }
  j["summary"] = summary;
  j["convergence"] = ConvergenceJson(job, r);
  j["outcome"] = Json(r.interrupted ? "interrupted" : "completed");
  return j;
}

std::string TuneSummaryMarkdown(const TuneJob& job, const TuneResult& r) {
  std::ostringstream md;
  md << "# Tuning job `" << job.name << "` (" << job.controller->name << ")\n\n";
  if (!job.description.empty()) md << job.description << "\n\n";
  md << "Regenerate: `./build/app/auvtune tune " << job.source << "`. Job hash `" << io::Fnv1aHex(job.text) << "`.\n\n";
  md << "- Search: ";
  for (std::size_t i = 0; i < r.search.phases.size(); ++i) md << (i ? "; " : "") << r.search.phases[i];
  md << ".\n- Seed " << job.search.seed << ", " << job.search.starts << " start(s); " << r.search.evaluations
     << " evaluations ("
     << (r.search.best_index >= 0 ? "best at #" + std::to_string(r.search.best_index)
                                  : std::string("none beat the start"))
     << "); termination: " << r.search.termination << ".\n";
  md << "- Objective: " << AggregateName(job.objective.aggregate);
  if (job.objective.aggregate == Aggregate::kCvar) md << " (alpha " << job.objective.cvar_alpha << ")";
  md << " over " << job.training.size() << " training scenario(s) of ";
  std::size_t k = 0;
  for (const auto& [metric, weight] : job.objective.terms) {
    md << (k ? " + " : "") << weight << " " << metric << "/" << FormatSignificant(r.normalizers[k]);
    ++k;
  }
  md << "; a diverged run scores " << job.objective.divergence_penalty << " (1 - t/(2T)).\n";
  for (const ConstraintSpec& c : job.constraints) {
    md << "- Constraint: " << AggregateName(c.over) << " " << c.metric << (c.relative ? " / (its start value)" : "")
       << " <= " << c.max << ".\n";
  }
  md << "\n## Parameters\n\n| parameter | bounds | scale | start | tuned |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < job.parameters.size(); ++i) {
    const TuneParameter& p = job.parameters[i];
    md << "| `" << p.name << "` | [" << FormatSignificant(p.lower) << ", " << FormatSignificant(p.upper) << "] | "
       << (p.log ? "log" : "linear") << " | " << FormatSignificant(p.start) << " | "
       << FormatSignificant(r.best_values[i]) << " |\n";
  }
  std::vector<const MetricInfo*> metrics;
  for (const MetricInfo& m : MetricTable()) {
    if (m.paper) metrics.push_back(&m);
  }
  for (const bool training : {true, false}) {
    const auto& scen = training ? job.training : job.validation;
    if (scen.empty()) continue;
    md << "\n## " << (training ? "Training" : "Validation (held out)") << " scenarios\n\n| scenario | gains |";
    for (const MetricInfo* m : metrics) md << " " << m->name << " (" << m->unit << ") |";
    md << " score | outcome |\n|---|---|";
    for (std::size_t i = 0; i < metrics.size(); ++i) md << "---|";
    md << "---|---|\n";
    for (std::size_t i = 0; i < scen.size(); ++i) {
      for (const GainsEvaluation& e : r.evaluations) {
        const ScenarioRun& s = (training ? e.training : e.validation)[i];
        md << "| " << s.scenario << " | " << e.label;
        for (const MetricInfo* m : metrics)
          md << " | " << FormatFixed(tuner::TuneMetric(s.metrics, m->name, s.t_end), 4);
        md << " | " << FormatFixed(s.score, 4) << " | " << (s.invalid_gains ? "invalid gains" : OutcomeName(s.outcome))
           << " |\n";
      }
    }
    md << "\n| gains | objective (" << AggregateName(job.objective.aggregate) << " score) |\n|---|---|\n";
    for (const GainsEvaluation& e : r.evaluations) {
      md << "| " << e.label << " | " << FormatFixed((training ? e.training_value : e.validation_value).objective, 4)
         << " |\n";
    }
  }
  if (!job.validation.empty()) {
    md << "\nValidation scenarios:\n\n";
    for (const eval::SetScenario& s : job.validation) md << "- `" << s.scenario.name << "`: " << s.origin << "\n";
  }
  return md.str();
}

namespace {

// the value of one gain set on one set: objective, constraints, feasibility and the diverged runs
Json ScoredJson(const TuneJob& job, const tuner::PointValue& v, const std::vector<ScenarioRun>& runs) {
  Json j = ValueJson(v);
  j["feasible"] = Json(v.Violation() <= job.search.constraint_tolerance);
  Json diverged = Json::Array();
  for (const ScenarioRun& r : runs) {
    if (!r.completed()) diverged.Push(Json(r.scenario));
  }
  j["diverged"] = diverged;
  return j;
}

Json EvaluatedSetJson(const std::vector<eval::SetScenario>& set,
                      const std::vector<GainsEvaluation>& evaluations,
                      bool training) {
  Json arr = Json::Array();
  for (std::size_t i = 0; i < set.size(); ++i) {
    Json row = Json::Object();
    row["scenario"] = Json(set[i].scenario.name);
    row["origin"] = Json(set[i].origin);
    for (const GainsEvaluation& e : evaluations) row[e.label] = RunJson((training ? e.training : e.validation)[i]);
    arr.Push(row);
  }
  return arr;
}

}  // namespace

Json EvaluateReportJson(const TuneJob& job,
                        const std::vector<double>& normalizers,
                        const std::vector<GainsEvaluation>& evaluations,
                        double wall_time_s) {
  std::string resolved = job.text;
  for (const GainsEvaluation& e : evaluations) resolved += e.label + GainsJson(*job.controller, *e.gains).Dump();
  Json j = Json::Object();
  StampReport("evaluate", resolved, wall_time_s, &j);
  j["job"] = JobJson(job);
  j["controller"] = Json(job.controller->name);
  j["objective"] = ObjectiveJson(job, normalizers);
  Json cons = Json::Array();
  for (const ConstraintSpec& c : job.constraints) {
    cons.Push(Json::Object({{"metric", Json(c.metric)},
                            {"max", Json(c.max)},
                            {"over", Json(AggregateName(c.over))},
                            {"relative_to_start", Json(c.relative)}}));
  }
  j["constraints"] = cons;
  Json gains = Json::Array();
  for (const GainsEvaluation& e : evaluations) {
    Json g = Json::Object({{"label", Json(e.label)},
                           {"source", Json(e.source)},
                           {"gains", GainsJson(*job.controller, *e.gains)},
                           {"training", ScoredJson(job, e.training_value, e.training)}});
    if (!job.validation.empty()) g["validation"] = ScoredJson(job, e.validation_value, e.validation);
    gains.Push(g);
  }
  j["gains"] = gains;
  j["training"] = EvaluatedSetJson(job.training, evaluations, true);
  j["validation"] = EvaluatedSetJson(job.validation, evaluations, false);
  return j;
}

std::string EvaluateMarkdown(const TuneJob& job, const std::vector<GainsEvaluation>& evaluations) {
  std::ostringstream md;
  md << "# Gains on the training and held-out sets of `" << job.source << "`\n\n";
  md << "Scored as `tune` scores its tuned gains (the job's normalizers from its start gains, its constraints and "
        "divergence penalty); objective: lower is better; constraint: the largest of the job's, met at <= 0.\n\n";
  md << "| gains | training | constraint | held out | constraint | diverged (held out) |\n";
  md << "|---|---:|---:|---:|---:|---|\n";
  const auto largest = [](const tuner::PointValue& v) {
    double m = 0;
    for (std::size_t i = 0; i < v.constraints.size(); ++i)
      m = i == 0 ? v.constraints[i] : std::max(m, v.constraints[i]);
    return m;
  };
  for (const GainsEvaluation& e : evaluations) {
    const std::string name = e.label == "start" ? "start (the job's gains)" : e.label;
    md << "| " << name << " | " << FormatSignificant(e.training_value.objective, 4) << " | "
       << FormatSignificant(largest(e.training_value), 3) << " | ";
    if (job.validation.empty()) {
      md << "- | - | - |\n";
      continue;
    }
    std::string diverged;
    for (const ScenarioRun& r : e.validation) {
      if (!r.completed()) diverged += (diverged.empty() ? "" : ", ") + r.scenario;
    }
    md << FormatSignificant(e.validation_value.objective, 4) << " | "
       << FormatSignificant(largest(e.validation_value), 3) << " | " << (diverged.empty() ? "none" : diverged) << " of "
       << e.validation.size() << " |\n";
  }
  return md.str();
}

}  // namespace auv::report
