// `auvtune tune` end to end on a small job (two 80 s scenarios, 24 evaluations): determinism over
// thread counts, checkpoint and resume, interruption, bad jobs, and gains that `run` accepts.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_util.hpp"
#include "test_dir.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kJob = std::string(AUV_TEST_DATA) + "/tune/job.json";

std::string FreshDir(const std::string& name) {
  const std::string d = auv::test::TestPath(name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// the test job with its file names made absolute, to be edited and written elsewhere
json TestJob() {
  const std::string dir = std::string(AUV_TEST_DATA) + "/tune/";
  json job = json::parse(Slurp(kJob));
  job["gains"] = dir + job["gains"].get<std::string>();
  for (json& s : job["training"]["scenarios"]) s = dir + s.get<std::string>();
  job["validation"]["generated"]["base"] = dir + "short_b.json";
  return job;
}

// the parts of a report that must not depend on threads or interruption (not wall time)
json Deterministic(const json& report) {
  return {{"best_parameters", report["best_parameters"]},
          {"convergence", report["convergence"]},
          {"training", report["training"]},
          {"validation", report["validation"]},
          {"summary", report["summary"]},
          {"termination", report["search"]["termination"]},
          {"config_hash", report["config_hash"]}};
}

TEST(TuneCliTest, SameJobGivesBitIdenticalGainsOnOneAndTwoThreads) {
  const std::string d1 = FreshDir("t1"), d2 = FreshDir("t2");
  const Result r1 = RunAuvtune("tune " + kJob + " -q --jobs 1 --out " + d1);
  ASSERT_EQ(r1.code, 0) << r1.out;
  const Result r2 = RunAuvtune("tune " + kJob + " -q --jobs 2 --out " + d2);
  ASSERT_EQ(r2.code, 0) << r2.out;
  EXPECT_EQ(Slurp(d1 + "/short_job.gains.json"), Slurp(d2 + "/short_job.gains.json"));
  const json a = json::parse(Slurp(d1 + "/short_job.report.json"));
  const json b = json::parse(Slurp(d2 + "/short_job.report.json"));
  EXPECT_EQ(Deterministic(a), Deterministic(b));
  EXPECT_EQ(a["search"]["threads"], 1);
  EXPECT_EQ(b["search"]["threads"], 2);
  EXPECT_EQ(Slurp(d1 + "/short_job.md"), Slurp(d2 + "/short_job.md"));
  EXPECT_FALSE(fs::exists(d1 + "/short_job.checkpoint.json"));  // removed once the report holds the history
}

TEST(TuneCliTest, ReportRecordsTheSearchAndTheTunedGainsImproveTheObjective) {
  const std::string d = FreshDir("report");
  const Result r = RunAuvtune("tune " + kJob + " -q --out " + d);
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(Slurp(d + "/short_job.report.json"));
  EXPECT_EQ(j["report"], "tune");
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["search"]["evaluations"], 24);
  EXPECT_EQ(j["convergence"].size(), 24u);
  EXPECT_EQ(j["training"].size(), 2u);
  EXPECT_EQ(j["validation"].size(), 2u);
  // the best-so-far curve never rises, and the tuned gains are no worse than the start on training
  double prev = 1e300;
  for (const json& c : j["convergence"]) {
    EXPECT_LE(c["best_objective"].get<double>(), prev);
    prev = c["best_objective"].get<double>();
  }
  EXPECT_LE(j["summary"]["tuned"]["training"]["objective"].get<double>(),
            j["summary"]["start"]["training"]["objective"].get<double>());
  EXPECT_DOUBLE_EQ(j["summary"]["start"]["training"]["objective"].get<double>(), 2.0);  // normalised start
  for (const json& p : j["parameters"]) {
    EXPECT_GE(p["tuned"].get<double>(), p["lower"].get<double>());
    EXPECT_LE(p["tuned"].get<double>(), p["upper"].get<double>());
  }
  // the tuned gains file is a gains file `run` accepts
  const Result run = RunAuvtune("run " + std::string(AUV_TEST_DATA) + "/tune/short_a.json -q -c gappc --gains " + d +
                                "/short_job.gains.json");
  EXPECT_EQ(run.code, 0) << run.out;
}

TEST(TuneCliTest, InterruptedRunResumesToTheUninterruptedResult) {
  const std::string full = FreshDir("full"), part = FreshDir("part");
  ASSERT_EQ(RunAuvtune("tune " + kJob + " -q --out " + full).code, 0);
  const Result stopped = RunAuvtune("tune " + kJob + " -q --stop-after 9 --out " + part);
  ASSERT_EQ(stopped.code, 130) << stopped.out;
  const std::string ckpt = part + "/short_job.checkpoint.json";
  ASSERT_TRUE(fs::exists(ckpt));
  EXPECT_FALSE(fs::exists(part + "/short_job.gains.json"));  // no final result from a partial run
  // the best-so-far gains can be recovered and used
  const json best = json::parse(Slurp(part + "/short_job.best-so-far.gains.json"));
  EXPECT_EQ(best["controller"], "gappc");
  EXPECT_EQ(json::parse(Slurp(ckpt))["evaluations"].size(), 9u);

  const Result resumed = RunAuvtune("tune " + kJob + " -q --out " + part + " --resume " + ckpt);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(Slurp(full + "/short_job.gains.json"), Slurp(part + "/short_job.gains.json"));
  const json a = json::parse(Slurp(full + "/short_job.report.json"));
  const json b = json::parse(Slurp(part + "/short_job.report.json"));
  EXPECT_EQ(Deterministic(a), Deterministic(b));
  EXPECT_EQ(b["search"]["replayed_evaluations"], 9);
}

// with worst_constraints "each" the search sees a bound on the worst run once per training run:
// its checkpoint records those values (two here), a resumed run replays them to the same result,
// and the report and --score keep the one bound the job states
TEST(TuneCliTest, ABoundOnTheWorstRunSplitForTheSearchResumesAndIsReportedAsStated) {
  json job = TestJob();
  job["constraints"] =
      json::array({{{"metric", "L2_tau23"}, {"max", 1.05}, {"over", "worst"}, {"relative_to_start", true}}});
  job["search"] = {{"local", "LN_COBYLA"}, {"max_evaluations", 24}, {"seed", 3}, {"worst_constraints", "each"}};
  const std::string file = Write("split.json", job.dump());
  const std::string full = FreshDir("split_full"), part = FreshDir("split_part");
  ASSERT_EQ(RunAuvtune("tune " + file + " -q --out " + full).code, 0);
  ASSERT_EQ(RunAuvtune("tune " + file + " -q --stop-after 9 --out " + part).code, 130);
  const std::string ckpt = part + "/short_job.checkpoint.json";
  const json c = json::parse(Slurp(ckpt));
  ASSERT_EQ(c["evaluations"].size(), 9u);
  for (const json& e : c["evaluations"]) EXPECT_EQ(e["constraints"].size(), 2u);
  const Result resumed = RunAuvtune("tune " + file + " -q --out " + part + " --resume " + ckpt);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  const json a = json::parse(Slurp(full + "/short_job.report.json"));
  const json b = json::parse(Slurp(part + "/short_job.report.json"));
  EXPECT_EQ(Deterministic(a), Deterministic(b));
  EXPECT_EQ(a["search"]["worst_constraints"], "each");
  ASSERT_EQ(a["constraints"].size(), 2u);  // the bound as stated, and never_diverge's handling
  EXPECT_EQ(a["constraints"][0]["metric"], "L2_tau23");
  EXPECT_TRUE(a["constraints"][0]["satisfied"]);
  ASSERT_GE(a["search"]["best_evaluation"].get<int>(), 0);  // the search improved on the start
  // --score prints the stated bound, which is the worst run's: the max of the search's two
  json best = json::array();
  for (const json& p : a["parameters"]) best.push_back(a["best_parameters"][p["name"].get<std::string>()]);
  const std::string in = Write("split_points.txt", best.dump() + "\n");
  const Result r = RunShell(std::string(AUVTUNE_EXE) + " tune " + file + " --score --jobs 1 < " + in + " 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  const json at_best = json::parse(Lines(r.out).at(0));
  ASSERT_EQ(at_best["constraints"].size(), 1u);
  EXPECT_EQ(at_best["feasible"], a["convergence"][a["search"]["best_evaluation"].get<int>()]["feasible"]);
}

TEST(TuneCliTest, ResumeRejectsACheckpointOfAnotherJob) {
  const std::string d = FreshDir("other");
  const std::string ckpt =
      Write("other.checkpoint.json", R"({"checkpoint_version": 2, "job": "x", "job_hash": "0000000000000000",
        "elapsed_s": 1, "evaluations": [], "evaluations_checksum": "0"})");
  const Result r = RunAuvtune("tune " + kJob + " -q --out " + d + " --resume " + ckpt);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/job_hash"), std::string::npos) << r.out;
}

TEST(TuneCliTest, AnEditedCheckpointIsRefusedNamingTheFieldAndTheFile) {
  const std::string d = FreshDir("edited");
  ASSERT_EQ(RunAuvtune("tune " + kJob + " -q --stop-after 6 --out " + d).code, 130);
  const std::string ckpt = d + "/short_job.checkpoint.json";
  const json good = json::parse(Slurp(ckpt));
  // an edited objective: the checksum of the evaluations no longer matches
  json edited = good;
  edited["evaluations"][2]["objective"] = -1000.0;
  Result r = RunAuvtune("tune " + kJob + " -q --out " + d + " --resume " + Write("edited.json", edited.dump()));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/evaluations_checksum: does not match the evaluations"), std::string::npos) << r.out;
  // a point outside the search box is refused before anything else is trusted
  json outside = good;
  outside["evaluations"][0]["x"][0] = 1.5;
  r = RunAuvtune("tune " + kJob + " -q --out " + d + " --resume " + Write("outside.json", outside.dump()));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/evaluations/0/x/0: must be finite and in [0, 1]"), std::string::npos) << r.out;
  // a wrong type is a located error, not a library exception
  json typed = good;
  typed["evaluations"][1]["constraints"] = "none";
  r = RunAuvtune("tune " + kJob + " -q --out " + d + " --resume " + Write("typed.json", typed.dump()));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("typed.json: /evaluations/1/constraints: must be an array of numbers"), std::string::npos)
      << r.out;
  // the untouched checkpoint still resumes
  EXPECT_EQ(RunAuvtune("tune " + kJob + " -q --out " + d + " --resume " + ckpt).code, 0);
}

TEST(TuneCliTest, StopAfterZeroStopsBeforeTheFirstEvaluation) {
  const std::string d = FreshDir("zero");
  const Result r = RunAuvtune("tune " + kJob + " -q --stop-after 0 --out " + d);
  EXPECT_EQ(r.code, 130) << r.out;
  EXPECT_EQ(json::parse(Slurp(d + "/short_job.checkpoint.json"))["evaluations"].size(), 0u);
}

TEST(TuneCliTest, WithoutALocalPhaseTheGlobalPhasesSpendTheWholeBudget) {
  json job = TestJob();
  job["search"]["local"] = "";
  job["search"]["global_share"] = 0.5;  // ignored: there is no local phase to give the rest to
  const std::string d = FreshDir("nolocal");
  const Result r = RunAuvtune("tune " + Write("nolocal.json", job.dump()) + " -q --out " + d);
  ASSERT_EQ(r.code, 0) << r.out;
  const json rep = json::parse(Slurp(d + "/short_job.report.json"));
  EXPECT_EQ(rep["search"]["evaluations"], 24);
  const std::string termination = rep["search"]["termination"];
  EXPECT_EQ(termination.find("converged"), std::string::npos) << termination;  // the budget ended it
  EXPECT_NE(termination.find("24 of 24 evaluations"), std::string::npos) << termination;
  // every phase says what it spent
  for (const json& p : rep["search"]["phases"]) {
    EXPECT_NE(p.get<std::string>().find(" of "), std::string::npos) << p;
  }
}

// the report's search object holds every search option, the defaults the job left out included:
// given back to the job as its search, it reproduces the search to the bit
TEST(TuneCliTest, TheReportsSearchOptionsReproduceTheSearch) {
  json job = TestJob();
  const std::string d1 = FreshDir("options1"), d2 = FreshDir("options2");
  ASSERT_EQ(RunAuvtune("tune " + Write("options1.json", job.dump()) + " -q --out " + d1).code, 0);
  const json a = json::parse(Slurp(d1 + "/short_job.report.json"));
  json options = a["search"];
  for (const char* k : {"phases",
                        "termination",
                        "evaluations",
                        "replayed_evaluations",
                        "repeated_points",
                        "threads",
                        "ranks",
                        "start_groups",
                        "best_evaluation",
                        "feasible"}) {
    ASSERT_TRUE(options.contains(k)) << k;
    options.erase(k);
  }
  for (const char* k : {"screen",
                        "polish_share",
                        "constraint_margin",
                        "spread_initial_step",
                        "local_initial_step",
                        "worst_constraints"}) {
    EXPECT_TRUE(options.contains(k)) << k;
  }
  EXPECT_GT(options.size(), job["search"].size());  // the defaults the job left out are there too
  job["search"] = options;
  ASSERT_EQ(RunAuvtune("tune " + Write("options2.json", job.dump()) + " -q --out " + d2).code, 0);
  const json b = json::parse(Slurp(d2 + "/short_job.report.json"));
  json da = Deterministic(a), db = Deterministic(b);
  EXPECT_NE(da["config_hash"], db["config_hash"]);  // the job's text differs; the search does not
  da.erase("config_hash");
  db.erase("config_hash");
  EXPECT_EQ(da, db);
  EXPECT_EQ(a["search"], b["search"]);
}

TEST(TuneCliTest, BadJobExitsTwoWithThePathAndWritesNothing) {
  const std::string d = FreshDir("bad");
  json job = TestJob();
  ASSERT_EQ(RunAuvtune("tune " + Write("good_job.json", job.dump()) + " -q --stop-after 1 --out " + d).code, 130);
  fs::remove_all(d);
  fs::create_directories(d);
  job["search"]["global"] = "GN_WRONG";
  const Result r = RunAuvtune("tune " + Write("bad_job.json", job.dump()) + " -q --out " + d);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("bad_job.json: /search/global"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("GN_WRONG"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_empty(d));
}

}  // namespace

namespace {

TEST(CompareCliTest, SuiteCanListOneControllerTwiceUnderDifferentLabels) {
  const std::string dir = std::string(AUV_TEST_DATA) + "/tune/";
  const std::string gains = std::string(AUV_SOURCE_DIR) + "/configs/gains/gappc.paper.json";
  json suite = {
      {"name", "labels"},
      {"controllers", {{{"name", "gappc"}, {"gains", gains}}, {{"name", "gappc"}, {"label", "gappc_defaults"}}}},
      {"scenarios", {{{"table", "short"}, {"scenario", dir + "short_a.json"}}}}};
  const std::string out = FreshDir("labels");
  const Result r = RunAuvtune("compare " + Write("labels.json", suite.dump()) + " -q --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const json t = json::parse(Slurp(out + "/short.json"));
  ASSERT_EQ(t["runs"].size(), 2u);
  EXPECT_EQ(t["runs"][0]["label"], "gappc");
  EXPECT_EQ(t["runs"][1]["label"], "gappc_defaults");
  EXPECT_EQ(t["runs"][1]["controller"], "gappc");
  EXPECT_NE(Slurp(out + "/short.md").find("| GAPPC (defaults) |"), std::string::npos);

  suite["controllers"][1].erase("label");  // now both are "gappc"
  const Result dup = RunAuvtune("compare " + Write("labels_dup.json", suite.dump()) + " -q --out " + out);
  EXPECT_EQ(dup.code, 2) << dup.out;
  EXPECT_NE(dup.out.find("/controllers/1/name"), std::string::npos) << dup.out;
}

// `tune --score` is the search's own objective: the tuned values score to the report's best, to
// the bit, and the start values to the start's objective (the normalized terms at 1 each)
TEST(TuneCliTest, ScoreGivesTheSearchsOwnObjectiveAtParameterValues) {
  const std::string d = FreshDir("score");
  ASSERT_EQ(RunAuvtune("tune " + kJob + " -q --jobs 1 --out " + d).code, 0);
  const json rep = json::parse(Slurp(d + "/short_job.report.json"));
  json best = json::array(), start = json::array();
  for (const json& p : rep["parameters"]) {
    best.push_back(rep["best_parameters"][p["name"].get<std::string>()]);
    start.push_back(p["start"]);
  }
  const std::string in = d + "/points.txt";
  { std::ofstream(in) << best.dump() << "\n\n" << start.dump() << "\n"; }
  const Result r = RunShell(std::string(AUVTUNE_EXE) + " tune " + kJob + " --score --jobs 1 < " + in + " 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;  // the blank line is skipped
  const json at_best = json::parse(lines[0]), at_start = json::parse(lines[1]);
  const int best_index = rep["search"]["best_evaluation"];
  EXPECT_EQ(at_best["objective"].get<double>(), rep["convergence"][best_index]["objective"].get<double>());
  EXPECT_EQ(at_best["feasible"], rep["convergence"][best_index]["feasible"]);
  EXPECT_NEAR(at_start["objective"].get<double>(), 2.0, 1e-12);  // E_2 and e_b, each normalized by its start value
  EXPECT_EQ(at_start["failed"], 0);

  // a value outside its bounds: exit 2, naming the line, the index and the rule
  { std::ofstream(in) << "[9, 0.1, 1]\n"; }
  const Result bad = RunShell(std::string(AUVTUNE_EXE) + " tune " + kJob + " --score < " + in + " 2>&1");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("stdin line 1: /0: k1[0] must be a number in [0.2, 5] (got 9)"), std::string::npos) << bad.out;
}

}  // namespace

#ifdef AUVTUNE_MPIEXEC
namespace {

#define kMpirun MpirunPrefix(AUVTUNE_MPIEXEC)

// the starts run on groups of ranks, and the scenarios of each evaluation are shared out in a
// group: the gains and the report (but its rank counts and wall times) are those of one process on
// one thread
TEST(TuneMpiTest, OneTwoAndThreeRanksGiveTheGainsAndReportOfOneProcess) {
  const std::string single = FreshDir("mpi_t1");
  ASSERT_EQ(RunAuvtune("tune " + kJob + " -q --jobs 1 --out " + single).code, 0);
  const json a = json::parse(Slurp(single + "/short_job.report.json"));
  for (int np : {1, 2, 3}) {
    const std::string d = FreshDir("mpi_t" + std::to_string(np) + "r");
    const Result r =
        RunShell(kMpirun + std::to_string(np) + " " + AUVTUNE_EXE + " tune " + kJob + " -q --jobs 1 --out " + d);
    ASSERT_EQ(r.code, 0) << np << ": " << r.out;
    EXPECT_EQ(Slurp(d + "/short_job.gains.json"), Slurp(single + "/short_job.gains.json")) << np;
    const json b = json::parse(Slurp(d + "/short_job.report.json"));
    EXPECT_EQ(Deterministic(b), Deterministic(a)) << np;
    EXPECT_EQ(b["search"]["ranks"], np);
    // the job's two starts ran at once, on two groups of ranks, from two ranks on
    EXPECT_EQ(b["search"]["start_groups"], std::min(np, 2));
    EXPECT_EQ(Slurp(d + "/short_job.md"), Slurp(single + "/short_job.md")) << np;
  }
}

// a checkpoint written by one process resumes on two ranks, and one written on three ranks in one
// process, to the uninterrupted result
TEST(TuneMpiTest, ResumeWorksWithAnyRankCount) {
  const std::string full = FreshDir("mpi_full");
  ASSERT_EQ(RunAuvtune("tune " + kJob + " -q --jobs 1 --out " + full).code, 0);
  const std::string a = FreshDir("mpi_a"), b = FreshDir("mpi_b");
  ASSERT_EQ(RunAuvtune("tune " + kJob + " -q --jobs 1 --stop-after 9 --out " + a).code, 130);
  Result r = RunShell(kMpirun + "2 " + AUVTUNE_EXE + " tune " + kJob + " -q --jobs 1 --out " + a + " --resume " + a +
                      "/short_job.checkpoint.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(Slurp(a + "/short_job.gains.json"), Slurp(full + "/short_job.gains.json"));
  r = RunShell(kMpirun + "3 " + AUVTUNE_EXE + " tune " + kJob + " -q --jobs 1 --stop-after 7 --out " + b);
  ASSERT_NE(r.code, 0) << r.out;  // interrupted (130 on every rank)
  ASSERT_TRUE(fs::exists(b + "/short_job.checkpoint.json")) << r.out;
  r = RunAuvtune("tune " + kJob + " -q --jobs 1 --out " + b + " --resume " + b + "/short_job.checkpoint.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(Slurp(b + "/short_job.gains.json"), Slurp(full + "/short_job.gains.json"));
}

}  // namespace
#endif
