// `auvtune campaign` end to end on a small campaign (3 entries on 10 drawn 80 s scenarios): the
// same rows and summary on one and two threads, a campaign cut short and resumed, and the summary
// against the rows it came from.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "app/cli_util.hpp"
#include "test_dir.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCampaign = std::string(AUV_TEST_DATA) + "/campaign/small.json";

std::string FreshDir(const std::string& name) {
  const std::string d = auv::test::TestPath(name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// the summary without what depends on the machine (wall time, workers, revision)
json Deterministic(json j) {
  for (const char* k : {"wall_time_s", "workers", "git_revision"}) j.erase(k);
  return j;
}

TEST(CampaignCliTest, OneAndTwoThreadsGiveTheSameRowsAndSummary) {
  const std::string d1 = FreshDir("c1"), d2 = FreshDir("c2");
  const Result r1 = RunAuvtune("campaign " + kCampaign + " -q --jobs 1 --out " + d1);
  ASSERT_EQ(r1.code, 0) << r1.out;
  const Result r2 = RunAuvtune("campaign " + kCampaign + " -q --jobs 2 --out " + d2);
  ASSERT_EQ(r2.code, 0) << r2.out;
  const std::string rows = Slurp(d1 + "/small.rows.csv");
  EXPECT_EQ(rows, Slurp(d2 + "/small.rows.csv"));
  ASSERT_EQ(Lines(rows).size(), 2u + 30u);  // campaign line, header, 3 entries x 10 scenarios
  const json a = json::parse(Slurp(d1 + "/small.json"));
  EXPECT_EQ(Deterministic(a), Deterministic(json::parse(Slurp(d2 + "/small.json"))));
  EXPECT_EQ(Slurp(d1 + "/small.md"), Slurp(d2 + "/small.md"));
  EXPECT_EQ(a["report"], "campaign");
  EXPECT_EQ(a["runs"], 30);
  ASSERT_EQ(a["entries"].size(), 3u);
  ASSERT_EQ(a["pairs"].size(), 3u);
}

// the summary's point values are the statistics of the rows: the mean e_b of an entry, recomputed here
TEST(CampaignCliTest, TheSummaryIsTheStatisticsOfTheRows) {
  const std::string d = FreshDir("c_rows");
  ASSERT_EQ(RunAuvtune("campaign " + kCampaign + " -q --out " + d).code, 0);
  const std::vector<std::string> lines = Lines(Slurp(d + "/small.rows.csv"));
  std::vector<std::string> header;
  {
    std::istringstream h(lines[1]);
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  double sum = 0;
  int n = 0;
  for (std::size_t i = 2; i < lines.size(); ++i) {
    std::vector<std::string> cells;
    std::istringstream l(lines[i]);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (cells[col("entry")] != "ppc_paper" || cells[col("outcome")] != "completed") continue;
    sum += std::stod(cells[col("e_b")]);
    ++n;
  }
  ASSERT_GT(n, 0);
  const json j = json::parse(Slurp(d + "/small.json"));
  const json& e = j["entries"][1];
  EXPECT_EQ(e["label"], "ppc_paper");
  EXPECT_EQ(e["metrics"]["e_b"]["n"], n);
  EXPECT_NEAR(e["metrics"]["e_b"]["mean"]["value"].get<double>(), sum / n, 1e-12 * std::abs(sum / n));
  EXPECT_LE(e["metrics"]["e_b"]["mean"]["lo"].get<double>(), sum / n);
  EXPECT_GE(e["metrics"]["e_b"]["mean"]["hi"].get<double>(), sum / n);
}

// a campaign killed after some rows, one of them half written, resumes to the same rows and summary
TEST(CampaignCliTest, ACampaignCutShortResumesToTheSameRowsAndSummary) {
  const std::string full = FreshDir("c_full"), cut = FreshDir("c_cut");
  ASSERT_EQ(RunAuvtune("campaign " + kCampaign + " -q --out " + full).code, 0);
  const std::string rows = Slurp(full + "/small.rows.csv");
  // keep the two preamble lines, 11 rows and half of the 12th
  std::size_t pos = 0;
  for (int k = 0; k < 13; ++k) pos = rows.find('\n', pos) + 1;
  const std::size_t next = rows.find('\n', pos);
  {
    std::ofstream out(cut + "/small.rows.csv", std::ios::binary);
    out << rows.substr(0, pos + (next - pos) / 2);
  }
  const Result r = RunAuvtune("campaign " + kCampaign + " -q --resume --out " + cut);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming after 11 of 30 runs"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(cut + "/small.rows.csv"), rows);
  EXPECT_EQ(Deterministic(json::parse(Slurp(cut + "/small.json"))),
            Deterministic(json::parse(Slurp(full + "/small.json"))));
}

TEST(CampaignCliTest, ARowsFileOfAnotherCampaignIsNotResumed) {
  const std::string d = FreshDir("c_other");
  {
    std::ofstream out(d + "/small.rows.csv");
    out << "# auvtune campaign small 0000000000000000\nrun,scenario\n";
  }
  const Result r = RunAuvtune("campaign " + kCampaign + " -q --resume --out " + d);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is not the rows file of this campaign"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d + "/small.json"));
}

// the rows file is written in place: a link to nothing there is refused, not followed to create a file
TEST(CampaignCliTest, ARowsFileThatIsALinkToNothingIsRefused) {
  const std::string d = FreshDir("c_link");
  fs::create_symlink(d + "/elsewhere.csv", d + "/small.rows.csv");
  const Result r = RunAuvtune("campaign " + kCampaign + " -q --out " + d);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--out: is a symbolic link to nothing"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_symlink(d + "/small.rows.csv"));
  EXPECT_FALSE(fs::exists(fs::symlink_status(d + "/elsewhere.csv")));
  EXPECT_FALSE(fs::exists(d + "/small.json"));
}

}  // namespace

namespace {

// the small campaign with its files referenced by absolute paths, so that a variant can be written
// into a test's own folder
json SmallCampaign() {
  const std::string data = std::string(AUV_TEST_DATA) + "/campaign/";
  json c = json::parse(Slurp(data + "small.json"));
  for (json& e : c["entries"]) {
    if (e.contains("gains")) e["gains"] = data + e["gains"].get<std::string>();
  }
  c["scenarios"]["generated"]["base"] = data + c["scenarios"]["generated"]["base"].get<std::string>();
  return c;
}

// bad campaigns: one line naming the field, exit 2, no output
TEST(CampaignCliTest, BadCampaignsExitTwoNamingTheField) {
  const std::string dir = auv::test::TestPath("bad");
  fs::create_directories(dir);
  const json base = SmallCampaign();
  struct Case {
    const char* name;
    json doc;
    const char* expect;
  };
  json no_scenarios = base;
  no_scenarios["scenarios"] = json::object();
  json missing_gains = base;
  missing_gains["entries"][0]["gains"] = "no/such/gains.json";
  json twice = base;
  twice["entries"][1]["label"] = "gappc_paper";
  json unknown_metric = base;
  unknown_metric["metrics"] = {"e_b", "speed"};
  json unknown_controller = base;
  unknown_controller["entries"][2]["controller"] = "mpc";
  const Case cases[] = {
      {"empty_set", no_scenarios, "/scenarios: is an empty scenario set"},
      {"missing_gains", missing_gains, "/entries/0/gains: cannot be loaded: no/such/gains.json"},
      {"label_twice", twice, "/entries/1/label: is used twice"},
      {"unknown_metric", unknown_metric, "/metrics/1: must be one of"},
      {"unknown_controller", unknown_controller, "/entries/2/controller"},
  };
  for (const Case& c : cases) {
    const std::string file = dir + "/" + c.name + ".json";
    { std::ofstream(file) << c.doc.dump(); }
    const std::string out = dir + "/" + c.name;
    const Result r = RunAuvtune("campaign " + file + " -q --out " + out);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.name << ": " << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

#ifdef AUVTUNE_MPIEXEC
// as root, OpenMPI needs both variables; --oversubscribe allows 3 ranks on 2 cores
#define kMpirun MpirunPrefix(AUVTUNE_MPIEXEC)

TEST(CampaignMpiTest, OneTwoAndThreeRanksGiveTheRowsAndSummaryOfOneProcess) {
  const std::string single = FreshDir("mpi_single");
  ASSERT_EQ(RunAuvtune("campaign " + kCampaign + " -q --jobs 1 --out " + single).code, 0);
  for (int np : {1, 2, 3}) {
    const std::string d = FreshDir("mpi_" + std::to_string(np));
    const Result r = RunShell(kMpirun + std::to_string(np) + " " + AUVTUNE_EXE + " campaign " + kCampaign +
                              " -q --jobs 1 --out " + d);
    ASSERT_EQ(r.code, 0) << np << ": " << r.out;
    EXPECT_EQ(Slurp(d + "/small.rows.csv"), Slurp(single + "/small.rows.csv")) << np;
    EXPECT_EQ(Slurp(d + "/small.md"), Slurp(single + "/small.md")) << np;
    const json j = json::parse(Slurp(d + "/small.json"));
    EXPECT_EQ(Deterministic(j), Deterministic(json::parse(Slurp(single + "/small.json")))) << np;
    EXPECT_EQ(j["workers"], np);
    // one line of output, from rank 0
    EXPECT_EQ(Lines(r.out).size(), 1u) << r.out;
  }
}

TEST(CampaignMpiTest, MoreRanksThanRunsWarnsAndLeavesRanksIdle) {
  json tiny = SmallCampaign();
  tiny["name"] = "tiny";
  tiny["entries"] = json::array({tiny["entries"][0]});
  tiny["scenarios"]["generated"]["count"] = 1;
  const std::string d = FreshDir("mpi_idle");
  const std::string file = d + "/tiny.json";
  { std::ofstream(file) << tiny.dump(); }
  const Result r = RunShell(kMpirun + "3 " + AUVTUNE_EXE + " campaign " + file + " -q --jobs 1 --out " + d);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: 3 ranks for 1 runs: some ranks stay idle"), std::string::npos) << r.out;
  EXPECT_EQ(Lines(Slurp(d + "/tiny.rows.csv")).size(), 3u);
}

TEST(CampaignMpiTest, ABadCampaignIsReportedOnceByRankZero) {
  const std::string d = FreshDir("mpi_bad");
  const Result r = RunShell(kMpirun + "2 " + AUVTUNE_EXE + " campaign " + d + "/none.json -q --out " + d + "/out");
  EXPECT_NE(r.code, 0);
  std::size_t count = 0;
  for (std::size_t p = r.out.find("auvtune: error:"); p != std::string::npos; p = r.out.find("auvtune: error:", p + 1))
    ++count;
  EXPECT_EQ(count, 1u) << r.out;
}

// rows in a rows file (its lines past the two of the preamble)
std::size_t RowCount(const std::string& path) {
  const std::string t = Slurp(path);
  const std::size_t lines = static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
  return lines < 2 ? 0 : lines - 2;
}

// starts `command` (mpirun) in a process group of its own; kills it and its ranks (SIGKILL) once
// `path` holds `rows` rows; returns whether the kill came before the command ended
bool KillWhenRows(const std::string& command, const std::string& path, std::size_t rows) {
  const std::string pidfile = path + ".pid";
  RunShell("setsid sh -c 'echo $$ > " + pidfile + "; exec " + command + "' > /dev/null 2>&1 &");
  for (int i = 0; i < 60000; ++i) {
    if (fs::exists(path) && RowCount(path) >= rows) {
      const std::string pid = Lines(Slurp(pidfile)).at(0);
      const bool alive = RunShell("kill -0 " + pid).code == 0;
      // mpirun and its ranks at once, as a scheduler ends a job (the ranks are mpirun's children)
      std::string ranks;
      for (const std::string& child : Lines(RunShell("pgrep -P " + pid).out)) ranks += " " + child;
      RunShell("kill -9 " + pid + ranks + " ; kill -9 -" + pid);
      // until no process is left in the group, and none holds the rows file open
      for (int k = 0; k < 500 && RunShell("kill -0 -" + pid).code == 0; ++k) RunShell("sleep 0.01");
      for (int k = 0; k < 500 && RunShell("ls -l /proc/*/fd 2>/dev/null | grep -q " + path).code == 0; ++k) {
        RunShell("sleep 0.01");
      }
      fs::remove(pidfile);
      return alive;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(CampaignMpiTest, ACampaignWhoseMpirunIsKilledResumesToTheSameRowsAndSummary) {
  const std::string longer = std::string(AUV_TEST_DATA) + "/campaign/longer.json";
  const std::string full = FreshDir("mpi_full"), cut = FreshDir("mpi_cut");
  ASSERT_EQ(RunAuvtune("campaign " + longer + " -q --jobs 1 --out " + full).code, 0);
  const std::string run = kMpirun + "2 " + AUVTUNE_EXE + " campaign " + longer + " -q --jobs 1 --out " + cut;
  // run 40 waits until the kill, so the kill lands before the end however fast the machine is
  ASSERT_TRUE(KillWhenRows("env AUVTUNE_HOLD_RUN=40 " + run, cut + "/longer.rows.csv", 20))
      << "the campaign ended before the kill";
  const std::size_t kept = RowCount(cut + "/longer.rows.csv");
  EXPECT_GE(kept, 20u);
  EXPECT_LE(kept, 40u);                            // the rows are written in run order: none past the held run
  EXPECT_FALSE(fs::exists(cut + "/longer.json"));  // no summary of a campaign that did not finish
  const Result r = RunShell(run + " --resume");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(Slurp(cut + "/longer.rows.csv"), Slurp(full + "/longer.rows.csv"));
  EXPECT_EQ(Deterministic(json::parse(Slurp(cut + "/longer.json"))),
            Deterministic(json::parse(Slurp(full + "/longer.json"))));
}

// a run that fails (a bad scenario, here injected) on whichever rank reaches it ends the whole job
// with one message and a non-zero exit, without a summary; the rows before it resume
TEST(CampaignMpiTest, ARunFailingOnOneRankEndsTheJobWithOneMessageAndNoSummary) {
  const std::string single = FreshDir("mpi_fault_full"), d = FreshDir("mpi_fault");
  ASSERT_EQ(RunAuvtune("campaign " + kCampaign + " -q --jobs 1 --out " + single).code, 0);
  const std::string run = kMpirun + "2 " + AUVTUNE_EXE + " campaign " + kCampaign + " -q --jobs 1 --out " + d;
  for (int fault : {12, 13}) {  // the failing run lands on rank 0 or on rank 1
    if (fault == 13) {
      fs::remove_all(d);
      fs::create_directory(d);
    }
    const Result r = RunShell("AUVTUNE_FAULT_RUN=" + std::to_string(fault) + " " + run);
    EXPECT_NE(r.code, 0) << r.out;
    std::size_t count = 0;
    for (std::size_t p = r.out.find("auvtune: error:"); p != std::string::npos;
         p = r.out.find("auvtune: error:", p + 1))
      ++count;
    EXPECT_EQ(count, 1u) << r.out;
    EXPECT_NE(r.out.find("run " + std::to_string(fault) + " failed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rank "), std::string::npos) << r.out;  // which rank
    EXPECT_FALSE(fs::exists(d + "/small.json"));
    EXPECT_FALSE(fs::exists(d + "/small.md"));
    EXPECT_LT(RowCount(d + "/small.rows.csv"), 30u);
  }
  // resumed without the fault, the rows are those of an uninterrupted run
  const Result r = RunShell(run + " --resume");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(Slurp(d + "/small.rows.csv"), Slurp(single + "/small.rows.csv"));
}

TEST(CampaignMpiTest, AKilledRankEndsTheJobWithoutASummary) {
  const std::string longer = std::string(AUV_TEST_DATA) + "/campaign/longer.json";
  const std::string d = FreshDir("mpi_rank_killed");
  const std::string rows = d + "/longer.rows.csv";
  const std::string pidfile = d + "/mpirun.pid";
  // run 40 waits until the job ends, so the kill lands before the end however fast the machine is
  RunShell("(sh -c 'echo $$ > " + pidfile + "; exec env AUVTUNE_HOLD_RUN=40 " + kMpirun + "2 " + AUVTUNE_EXE +
           " campaign " + longer + " -q --jobs 1 --out " + d + "' > " + d + "/out.txt 2>&1; echo $? > " + d +
           "/rc.tmp; mv " + d + "/rc.tmp " + d + "/rc) > /dev/null 2>&1 &");
  for (int i = 0; i < 60000 && !(fs::exists(rows) && RowCount(rows) >= 10); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_GE(RowCount(rows), 10u);
  const std::string mpirun = Lines(Slurp(pidfile)).at(0);
  // kill the rank that is not rank 0 (rank 0 holds the rows file open)
  const Result ranks = RunShell("pgrep -P " + mpirun);
  std::string victim;
  for (const std::string& pid : Lines(ranks.out)) {
    if (RunShell("ls -l /proc/" + pid + "/fd 2>/dev/null | grep -q longer.rows.csv").code != 0) victim = pid;
  }
  ASSERT_FALSE(victim.empty()) << ranks.out;
  RunShell("kill -9 " + victim);
  for (int i = 0; i < 3000 && !fs::exists(d + "/rc"); ++i) RunShell("sleep 0.01");
  ASSERT_TRUE(fs::exists(d + "/rc"));
  RunShell("sleep 0.1");
  EXPECT_NE(Lines(Slurp(d + "/rc")).at(0), "0") << Slurp(d + "/out.txt");
  EXPECT_FALSE(fs::exists(d + "/longer.json"));
  EXPECT_LE(RowCount(rows), 40u);
}
#endif

}  // namespace
