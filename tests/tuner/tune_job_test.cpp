// Tuning jobs: every bad job is rejected by the reader (before any simulation) with the JSON path,
// and the objective's scoring and aggregation follow the documented formulas.

#include "auv/tuner/tune_job.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "auv/config_io.hpp"
#include "auv/fields.hpp"
#include "auv/tuner/tune.hpp"

namespace auv::tuner {
namespace {

using nlohmann::json;

const std::string kDir = std::string(AUV_TEST_DATA) + "/tune";

json GoodJob() {
  std::ifstream in(kDir + "/job.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

TuneJob Parse(const json& j) { return ParseTuneJob(j.dump(), "job.json", kDir); }

// the job must be rejected with an error naming `path` and containing `rule`
void ExpectRejected(const json& j, const std::string& path, const std::string& rule) {
  try {
    Parse(j);
    FAIL() << "accepted a bad job; expected an error at " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "job.json");
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_NE(std::string(e.what()).find(rule), std::string::npos) << e.what();
  }
}

TEST(TuneJobTest, TheTestJobLoadsWithItsDefaults) {
  const TuneJob job = Parse(GoodJob());
  EXPECT_EQ(job.controller->name, "gappc");
  ASSERT_EQ(job.parameters.size(), 3u);
  EXPECT_EQ(job.parameters[0].field, "k1");
  EXPECT_EQ(job.parameters[0].index, 0);
  EXPECT_TRUE(job.parameters[0].log);
  EXPECT_DOUBLE_EQ(job.parameters[0].start, 1.0);  // the paper's k1[0]
  EXPECT_EQ(job.parameters[2].index, -1);
  EXPECT_EQ(job.training.size(), 2u);
  EXPECT_EQ(job.validation.size(), 2u);
  EXPECT_EQ(job.objective.aggregate, Aggregate::kMean);
  EXPECT_EQ(job.search.max_evaluations, 24);
}

TEST(TuneJobTest, GainsWithChangesOnlyTheSearchedComponents) {
  const TuneJob job = Parse(GoodJob());
  const json start = json::parse(GainsJson(*job.controller, *job.start_gains).Dump());
  const json g = json::parse(GainsJson(*job.controller, *job.GainsWith({2.5, 0.3, 1.1})).Dump());
  EXPECT_EQ(g["k1"][0].get<double>(), 2.5);
  EXPECT_EQ(g["k1"][1], start["k1"][1]);
  EXPECT_EQ(g["k_rho"][0].get<double>(), 0.3);
  EXPECT_EQ(g["u_v"].get<double>(), 1.1);
  json rest = g, rest_start = start;
  for (json* x : {&rest, &rest_start}) {
    (*x)["k1"][0] = 0;
    (*x)["k_rho"][0] = 0;
    (*x)["u_v"] = 0;
  }
  EXPECT_EQ(rest, rest_start);
}

TEST(TuneJobTest, GeneratedSetsAreSeededAndDrawInsideTheirRanges) {
  json j = GoodJob();
  j["validation"]["generated"]["count"] = 20;
  const TuneJob a = Parse(j), b = Parse(j);
  for (std::size_t i = 0; i < a.validation.size(); ++i) {
    const CurrentParams& c = a.validation[i].scenario.current;
    EXPECT_GE(c.speed, 0.1);
    EXPECT_LE(c.speed, 0.6);
    EXPECT_GE(c.beta_deg, 0.0);
    EXPECT_LE(c.beta_deg, 360.0);
    EXPECT_EQ(c.speed, b.validation[i].scenario.current.speed);  // same seed, same draws
  }
  j["validation"]["generated"]["seed"] = 6;
  EXPECT_NE(Parse(j).validation[0].scenario.current.speed, a.validation[0].scenario.current.speed);
}

// a Latin hypercube: each of the count equal slices of every range holds exactly one draw
TEST(TuneJobTest, StratifiedDrawsPutOneDrawInEachSliceOfEveryRange) {
  json j = GoodJob();
  j["validation"]["generated"]["count"] = 7;
  j["validation"]["generated"]["nominal_factor"] = {1.0, 1.4};
  j["validation"]["generated"]["initial_jitter_m"] = {0.0, 3.0};
  const TuneJob uniform = Parse(j);
  j["validation"]["generated"]["draws"] = "stratified";
  const TuneJob a = Parse(j), b = Parse(j);
  const int n = 7;
  std::set<int> speed_slices, beta_slices, factor_slices;
  for (std::size_t i = 0; i < a.validation.size(); ++i) {
    const Scenario& s = a.validation[i].scenario;
    speed_slices.insert(static_cast<int>(std::floor((s.current.speed - 0.1) / 0.5 * n)));
    beta_slices.insert(static_cast<int>(std::floor(s.current.beta_deg / 360.0 * n)));
    factor_slices.insert(static_cast<int>(std::floor((s.nominal.factor - 1.0) / 0.4 * n)));
    EXPECT_EQ(s.current.speed, b.validation[i].scenario.current.speed);              // seeded
    EXPECT_EQ(s.initial.position, uniform.validation[i].scenario.initial.position);  // the jitter draws unchanged
  }
  for (const std::set<int>* slices : {&speed_slices, &beta_slices, &factor_slices}) {
    ASSERT_EQ(slices->size(), 7u);
    EXPECT_EQ(*slices->begin(), 0);
    EXPECT_EQ(*slices->rbegin(), n - 1);
  }
  // the ranges' slices are permuted independently: the speed order is not the direction order
  std::vector<std::size_t> by_speed(7), by_beta(7);
  for (std::size_t i = 0; i < 7; ++i) by_speed[i] = by_beta[i] = i;
  std::sort(by_speed.begin(), by_speed.end(), [&](std::size_t x, std::size_t y) {
    return a.validation[x].scenario.current.speed < a.validation[y].scenario.current.speed;
  });
  std::sort(by_beta.begin(), by_beta.end(), [&](std::size_t x, std::size_t y) {
    return a.validation[x].scenario.current.beta_deg < a.validation[y].scenario.current.beta_deg;
  });
  EXPECT_NE(by_speed, by_beta);
  j["validation"]["generated"]["draws"] = "sobol";
  ExpectRejected(j, "/validation/generated/draws", "sobol");
}

TEST(TuneJobTest, RejectsAnUnknownParameterName) {
  json j = GoodJob();
  j["parameters"][1]["name"] = "k_nope";
  ExpectRejected(j, "/parameters/1/name", "is not a field of the gappc gains");
}

TEST(TuneJobTest, RejectsAVectorFieldWithoutAnIndexAndAnIndexOutOfRange) {
  json j = GoodJob();
  j["parameters"][0]["name"] = "k1";
  ExpectRejected(j, "/parameters/0/name", "name one component");
  j["parameters"][0]["name"] = "k1[3]";
  ExpectRejected(j, "/parameters/0/name", "index out of range");
  j["parameters"][0]["name"] = "u_v[0]";
  ExpectRejected(j, "/parameters/0/name", "scalar field");
}

TEST(TuneJobTest, RejectsReversedBoundsAndANonPositiveLogBound) {
  json j = GoodJob();
  j["parameters"][2]["lower"] = 2.0;  // upper is 1.6
  ExpectRejected(j, "/parameters/2/upper", "must be greater than lower");
  j = GoodJob();
  j["parameters"][0]["lower"] = 0.0;
  ExpectRejected(j, "/parameters/0/lower", "log scale");
}

TEST(TuneJobTest, RejectsBoundsThatLeaveTheGainsRules) {
  json j = GoodJob();
  j["parameters"][1]["name"] = "xi_eps";  // xi_eps must lie in (0, 1)
  j["parameters"][1]["upper"] = 2.0;
  ExpectRejected(j, "/parameters", "corner of the search box");
}

TEST(TuneJobTest, RejectsAnEmptyScenarioSet) {
  json j = GoodJob();
  j["training"]["scenarios"] = json::array();
  ExpectRejected(j, "/training", "empty scenario set");
  j["training"] = json::object();
  ExpectRejected(j, "/training", "empty scenario set");
  j.erase("training");
  ExpectRejected(j, "/training", "required field is missing");
}

TEST(TuneJobTest, RejectsAMissingScenarioFileNamingTheEntry) {
  json j = GoodJob();
  j["training"]["scenarios"][1] = "no_such_scenario.json";
  ExpectRejected(j, "/training/scenarios/1", "cannot be loaded");
}

TEST(TuneJobTest, RejectsAnUnknownMetricInTheObjectiveAndTheConstraints) {
  json j = GoodJob();
  j["objective"]["terms"]["e_x"] = 1.0;
  ExpectRejected(j, "/objective/terms/e_x", "unknown metric");
  j = GoodJob();
  j["constraints"] = json::array({{{"metric", "L2_tau4"}, {"max", 35}}});
  ExpectRejected(j, "/constraints/0/metric", "unknown metric");
}

TEST(TuneJobTest, RejectsAnUnknownAlgorithm) {
  json j = GoodJob();
  j["search"]["global"] = "GN_MAGIC";
  ExpectRejected(j, "/search/global", "unknown global algorithm");
  j = GoodJob();
  j["search"]["local"] = "GN_CRS2_LM";
  ExpectRejected(j, "/search/local", "unknown local algorithm");
  j = GoodJob();
  j["search"]["worst_constraints"] = "max";
  ExpectRejected(j, "/search/worst_constraints", "must be \"worst\", \"each\" or \"each_polish\"");
}

TEST(TuneJobTest, RejectsUnknownFieldsWrongTypesAndNonFiniteNumbers) {
  json j = GoodJob();
  j["search"]["max_evals"] = 10;
  ExpectRejected(j, "/search/max_evals", "unknown field");
  j = GoodJob();
  j["search"]["max_evaluations"] = "many";
  ExpectRejected(j, "/search/max_evaluations", "integer");
  j = GoodJob();
  j["objective"]["aggregate"] = "median";
  ExpectRejected(j, "/objective/aggregate", "mean");
  std::string text = GoodJob().dump();
  text.replace(text.find("\"lower\":0.2"), 11, "\"lower\":1e999");
  try {
    ParseTuneJob(text, "job.json", kDir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/parameters/0/lower") << e.what();
  }
}

TEST(TuneJobTest, GeneratorArraysGiveUniqueNamesAndCanSetAnExplicitNominalVehicle) {
  json j = GoodJob();
  j["training"] = {
      {"generated",
       {{{"base", "short_a.json"}, {"count", 1}},
        {{"base", "short_b.json"}, {"count", 2}, {"nominal_vehicle", "../../../configs/vehicles/paper.json"}}}}};
  const TuneJob job = Parse(j);
  ASSERT_EQ(job.training.size(), 3u);
  EXPECT_EQ(job.training[0].scenario.name, "short_a.0g0");
  EXPECT_EQ(job.training[2].scenario.name, "short_b.1g1");
  EXPECT_FALSE(job.training[0].scenario.nominal.explicit_vehicle);
  EXPECT_TRUE(job.training[1].scenario.nominal.explicit_vehicle);
  EXPECT_EQ(job.training[1].scenario.nominal.vehicle.m11, job.training[1].scenario.vehicle.m11);  // the exact plant
  j["training"]["generated"][1]["nominal_factor"] = {1.0, 1.3};
  ExpectRejected(j, "/training/generated/1/nominal_factor", "not both");
  j["training"]["generated"][1].erase("nominal_factor");
  j["training"]["generated"][1]["nominal_vehicle"] = "no_such_vehicle.json";
  ExpectRejected(j, "/training/generated/1/nominal_vehicle", "cannot be loaded");
}

// sensor-noise seeds and plants drawn per scenario, after the other draws (which stay as they were)
TEST(TuneJobTest, GeneratorsCanDrawSensorSeedsAndPlantsWithoutChangingTheOtherDraws) {
  json j = GoodJob();
  const std::string remus = std::string(AUV_SOURCE_DIR) + "/configs/scenarios/remus_helix.json";
  j["training"] = {{"generated", {{"base", remus}, {"count", 6}, {"seed", 3}, {"current_speed", {0.1, 0.4}}}}};
  j["controller"] = "dcarc";
  j["gains"] = std::string(AUV_SOURCE_DIR) + "/configs/gains/remus/dcarc.rescaled.json";
  j["parameters"] = {{{"name", "k1[0]"}, {"lower", 0.1}, {"upper", 2.0}}};
  const TuneJob plain = Parse(j);
  j["training"]["generated"]["sensor_seeds"] = true;
  j["training"]["generated"]["vehicles"] = {std::string(AUV_SOURCE_DIR) + "/configs/vehicles/remus100.json",
                                            std::string(AUV_SOURCE_DIR) + "/configs/vehicles/paper.json"};
  const TuneJob varied = Parse(j);
  std::set<int> seeds;
  std::set<double> masses;
  for (std::size_t k = 0; k < 6; ++k) {
    const Scenario& a = plain.training[k].scenario;
    const Scenario& b = varied.training[k].scenario;
    EXPECT_EQ(a.current.speed, b.current.speed) << k;  // the earlier draws are unchanged
    EXPECT_EQ(a.initial.position, b.initial.position) << k;
    seeds.insert(b.sensors.seed);
    masses.insert(b.vehicle.m11);
  }
  EXPECT_EQ(seeds.size(), 6u);
  EXPECT_EQ(masses.size(), 2u);                                                                     // both plants drawn
  EXPECT_EQ(Parse(j).training[4].scenario.sensors.seed, varied.training[4].scenario.sensors.seed);  // seeded
  // the paper scenario has no sensors to seed; a missing plant file is named
  json bad = GoodJob();
  bad["training"] = {{"generated", {{"base", "short_a.json"}, {"sensor_seeds", true}}}};
  ExpectRejected(bad, "/training/generated/sensor_seeds", "sensors are off");
  bad["training"]["generated"].erase("sensor_seeds");
  bad["training"]["generated"]["vehicles"] = {"none.json"};
  ExpectRejected(bad, "/training/generated/vehicles/0", "cannot be loaded");
}

// scoring: per-scenario weighted normalised sums, and the three aggregates
TEST(TuneObjectiveTest, ScoresAggregateByMeanWorstAndCvar) {
  json j = GoodJob();
  j["objective"]["terms"] = {{"e_b", 2.0}};
  j["objective"]["normalize"] = false;
  TuneJob job = Parse(j);
  std::vector<ScenarioRun> runs(4);
  const double e_b[] = {1.0, 4.0, 2.0, 3.0};
  for (int i = 0; i < 4; ++i) {
    runs[i].scenario = "s" + std::to_string(i);
    runs[i].duration = runs[i].t_end = 80;
    runs[i].metrics.e_b = e_b[i];
  }
  const TuneObjective mean(job, 1, runs);
  std::vector<ScenarioRun> r = runs;
  EXPECT_DOUBLE_EQ(mean.Evaluate(&r).objective, 2.0 * 2.5);
  EXPECT_DOUBLE_EQ(r[1].score, 8.0);
  job.objective.aggregate = Aggregate::kWorst;
  EXPECT_DOUBLE_EQ(TuneObjective(job, 1, runs).Evaluate(&r).objective, 8.0);
  job.objective.aggregate = Aggregate::kCvar;
  job.objective.cvar_alpha = 0.5;  // mean of the worst half: (8 + 6) / 2
  EXPECT_DOUBLE_EQ(TuneObjective(job, 1, runs).Evaluate(&r).objective, 7.0);
}

TEST(TuneObjectiveTest, ADivergedRunScoresAFinitePenaltyWorseThanAnyCompletedRun) {
  json j = GoodJob();
  j["objective"]["divergence_penalty"] = 100.0;
  j["constraints"] = json::array({{{"metric", "L2_tau23"}, {"max", 35}}});
  const TuneJob job = Parse(j);
  std::vector<ScenarioRun> runs(2);
  for (ScenarioRun& r : runs) {
    r.duration = r.t_end = 80;
    r.metrics.e_b = r.metrics.E_2 = 1e6;  // terrible, but completed
  }
  const TuneObjective objective(job, 1, runs);
  std::vector<ScenarioRun> r = runs;
  objective.Evaluate(&r);
  EXPECT_LE(r[0].score, 50.0);  // capped below the penalty of a run that fails at the end
  r[1].outcome = Outcome::kNonFiniteState;
  r[1].t_end = 20;  // failed after a quarter of the run
  const PointValue v = objective.Evaluate(&r);
  EXPECT_DOUBLE_EQ(r[1].score, 100.0 * (1 - 0.5 * 0.25));
  EXPECT_TRUE(std::isfinite(v.objective));
  EXPECT_GT(v.constraints[0], 0.0);  // a diverged set violates every constraint
}

// a bound on the worst run is max_i m_i <= max: with search.worst_constraints "each" the search
// sees it as m_i <= max for each run, the same feasible set, while Evaluate (reports, tune --score)
// keeps the single worst value; a bound on the mean is never split
TEST(TuneObjectiveTest, TheSearchSeesABoundOnTheWorstRunOncePerRunWithTheSameFeasibleSet) {
  json j = GoodJob();
  j["constraints"] = json::array({{{"metric", "L2_tau23"}, {"max", 35.0}, {"over", "worst"}},
                                  {{"metric", "L2_tau23"}, {"max", 50.0}, {"over", "mean"}}});
  j["never_diverge"] = "constraint";
  EXPECT_EQ(Parse(j).search.worst_constraints, "each_polish");  // the default
  EXPECT_EQ(Parse(j).SearchConstraintCount(), 4);
  j["search"]["worst_constraints"] = "each";
  const TuneJob job = Parse(j);
  ASSERT_EQ(job.training.size(), 2u);
  EXPECT_EQ(job.ConstraintCount(), 3);
  EXPECT_EQ(job.SearchConstraintCount(), 4);  // 2 runs + the mean bound + never-diverge
  std::vector<ScenarioRun> runs(2);
  for (ScenarioRun& r : runs) r.duration = r.t_end = 80;
  runs[0].scenario = "a";
  runs[1].scenario = "b";
  const TuneObjective objective(job, 1, runs);
  const double l2[][2] = {{30.0, 42.0}, {42.0, 30.0}, {30.0, 34.0}, {36.0, 36.0}};
  for (const auto& pair : l2) {
    std::vector<ScenarioRun> r = runs;
    r[0].metrics.L2_tau23 = pair[0];
    r[1].metrics.L2_tau23 = pair[1];
    std::vector<ScenarioRun> r2 = r;
    const PointValue stated = objective.Evaluate(&r);
    const PointValue seen = objective.SearchValue(&r2);
    ASSERT_EQ(seen.constraints.size(), 4u);
    EXPECT_DOUBLE_EQ(seen.constraints[0], (pair[0] - 35.0) / 35.0);
    EXPECT_DOUBLE_EQ(seen.constraints[1], (pair[1] - 35.0) / 35.0);
    EXPECT_DOUBLE_EQ(std::max(seen.constraints[0], seen.constraints[1]), stated.constraints[0]);
    EXPECT_DOUBLE_EQ(seen.constraints[2], stated.constraints[1]);  // the mean bound, as stated
    EXPECT_DOUBLE_EQ(seen.constraints[3], stated.constraints[2]);  // never-diverge, last
    EXPECT_EQ(seen.Violation() <= 1e-9, stated.Violation() <= 1e-9) << pair[0] << " " << pair[1];
    EXPECT_EQ(seen.objective, stated.objective);
  }
  // a diverged run breaks every split bound
  std::vector<ScenarioRun> failed = runs;
  failed[1].outcome = Outcome::kNonFiniteState;
  const PointValue v = objective.SearchValue(&failed);
  EXPECT_EQ(v.constraints[0], job.objective.divergence_penalty);
  EXPECT_EQ(v.constraints[1], job.objective.divergence_penalty);
  // "each_polish": the same values (the starts see their max, OptimizationProblem::constraint_groups)
  j["search"]["worst_constraints"] = "each_polish";
  EXPECT_EQ(Parse(j).SearchConstraintCount(), 4);
  // "worst": the search sees the constraints as stated
  j["search"]["worst_constraints"] = "worst";
  const TuneJob whole = Parse(j);
  EXPECT_EQ(whole.SearchConstraintCount(), 3);
  std::vector<ScenarioRun> r = runs, r2 = runs;
  r[0].metrics.L2_tau23 = r2[0].metrics.L2_tau23 = 40.0;
  const TuneObjective objective2(whole, 1, runs);
  EXPECT_EQ(objective2.SearchValue(&r).constraints, objective2.Evaluate(&r2).constraints);
}

// a relative constraint on another set (the held-out validation) compares with the start gains'
// runs on that set, not with the training start runs it does not match
TEST(TuneObjectiveTest, RelativeConstraintsOnAnotherSetUseThatSetsStartRuns) {
  json j = GoodJob();
  j["constraints"] =
      json::array({{{"metric", "L2_tau23"}, {"max", 1.0}, {"over", "worst"}, {"relative_to_start", true}}});
  const TuneJob job = Parse(j);
  std::vector<ScenarioRun> training(2);
  for (ScenarioRun& r : training) {
    r.duration = r.t_end = 80;
    r.metrics.L2_tau23 = 10.0;
  }
  training[0].scenario = "a";
  training[1].scenario = "b";
  const TuneObjective objective(job, 1, training);
  std::vector<ScenarioRun> held_out(3);
  for (std::size_t i = 0; i < held_out.size(); ++i) {
    held_out[i].duration = held_out[i].t_end = 80;
    held_out[i].scenario = "v" + std::to_string(i);
    held_out[i].metrics.L2_tau23 = 20.0;
  }
  std::vector<ScenarioRun> tuned = held_out;
  tuned[1].metrics.L2_tau23 = 25.0;  // 25 % more than the start on v1
  const std::vector<ScenarioRun> start = held_out;
  EXPECT_NEAR(objective.Evaluate(&tuned, &start).constraints[0], 0.25, 1e-12);
  std::vector<ScenarioRun> again = held_out;
  EXPECT_NEAR(objective.Evaluate(&again, &start).constraints[0], 0.0, 1e-12);
  // without its own reference the set matches no training run: the penalty, not a number
  EXPECT_EQ(objective.Evaluate(&tuned).constraints[0], job.objective.divergence_penalty);
}

}  // namespace
}  // namespace auv::tuner
