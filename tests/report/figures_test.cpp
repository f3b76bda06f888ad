// `auvtune plot`: the gnuplot figure set of logs and reports, and the no-gnuplot fallback.

#include "auv/report/figures.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli_util.hpp"

namespace {

namespace fs = std::filesystem;

// a new folder `name` inside the test's own folder
std::string Dir(const std::string& name) {
  const std::string d = auv::test::TestPath(name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool IsPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && fs::file_size(path) > 2000;
}

// two short closed-loop runs logged as CSV: GAPPC (with envelopes) and LOS-PID (without)
std::string ShortLogs() {
  const std::string dir = auv::test::TestPath("logs");
  if (fs::is_directory(dir)) return dir;  // written earlier in this test
  Dir("logs");
  std::ofstream(dir + "/short.json") << R"({"name": "short", "sim": {"duration": 30},
      "metrics": {"e_l_window": [20, 30], "e_b_window": [0, 10]}})";
  for (const char* c : {"gappc", "los_pid"}) {
    const Result r = RunAuvtune("run " + dir + "/short.json -q -c " + c + " --log " + dir + "/" + c + ".csv");
    EXPECT_EQ(r.code, 0) << r.out;
  }
  return dir;
}

TEST(PlotTest, LogsGiveThePapersFiguresAsPngs) {
  if (auv::report::FindGnuplot().empty()) GTEST_SKIP() << "gnuplot is not installed here (CI installs gnuplot-nox)";
  const std::string logs = ShortLogs();
  const std::string out = Dir("figs");
  const Result r = RunAuvtune("plot " + logs + "/gappc.csv " + logs + "/los_pid.csv --name short --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f :
       {"short_trajectory", "short_position_error", "short_inputs_speeds_angles", "short_envelopes_gappc"}) {
    EXPECT_TRUE(IsPng(out + "/" + f + ".png")) << f;
    EXPECT_TRUE(fs::exists(out + "/" + std::string(f) + ".gp")) << f;
  }
  EXPECT_TRUE(fs::exists(out + "/short_gappc.dat"));
  EXPECT_TRUE(fs::exists(out + "/short_los_pid.dat"));
  // LOS-PID has no envelopes, and no staging folder is left behind
  EXPECT_FALSE(fs::exists(out + "/short_envelopes_los_pid.png"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(out)) entries += e.path().filename().string()[0] == '.' ? 100 : 1;
  EXPECT_EQ(entries, 4 + 4 + 3);  // images, scripts, data (two runs + GAPPC envelopes)
}

TEST(PlotTest, SvgTerminalOnRequest) {
  if (auv::report::FindGnuplot().empty()) GTEST_SKIP() << "gnuplot is not installed here (CI installs gnuplot-nox)";
  const std::string out = Dir("svg");
  ASSERT_EQ(RunAuvtune("plot " + ShortLogs() + "/gappc.csv --svg --out " + out).code, 0);
  std::ifstream in(out + "/gappc_trajectory.svg");
  std::string head(200, '\0');
  in.read(head.data(), 200);
  EXPECT_NE(head.find("<svg"), std::string::npos);
  EXPECT_TRUE(IsPng(out + "/gappc_trajectory.png"));
}

TEST(PlotTest, TuneConvergenceAndFitResiduals) {
  if (auv::report::FindGnuplot().empty()) GTEST_SKIP() << "gnuplot is not installed here (CI installs gnuplot-nox)";
  const std::string data = std::string(AUV_TEST_DATA) + "/reports/";
  const std::string out = Dir("reports");
  const Result r = RunAuvtune("plot " + data + "tune_synthetic.json " + data + "fit_synthetic.json --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(IsPng(out + "/tune_synthetic_convergence.png"));
  EXPECT_TRUE(IsPng(out + "/fit_synthetic_residuals.png"));
  std::ifstream dat(out + "/tune_synthetic_convergence.dat");
  std::stringstream ss;
  ss << dat.rdbuf();
  EXPECT_NE(ss.str().find("5 1.25 1.25"), std::string::npos) << ss.str();
}

TEST(PlotTest, WithoutGnuplotWritesDataAndScriptsAndSaysSoOnce) {
  const std::string out = Dir("nognuplot");
  const Result r =
      RunAuvtune("plot " + ShortLogs() + "/gappc.csv --out " + out, "AUVTUNE_GNUPLOT=/nonexistent/gnuplot");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("gnuplot not found"), std::string::npos) << r.out;
  int lines_about_gnuplot = 0;
  std::istringstream ss(r.out);
  for (std::string line; std::getline(ss, line);)
    lines_about_gnuplot += line.find("gnuplot not found") != std::string::npos;
  EXPECT_EQ(lines_about_gnuplot, 1);
  EXPECT_TRUE(fs::exists(out + "/gappc_trajectory.gp"));
  EXPECT_TRUE(fs::exists(out + "/gappc_envelopes_gappc.gp"));
  EXPECT_TRUE(fs::exists(out + "/gappc_gappc.dat"));
  EXPECT_FALSE(fs::exists(out + "/gappc_trajectory.png"));
}

TEST(PlotTest, BadInputsExitTwo) {
  const std::string out = Dir("bad");
  // a run report holds no time series
  std::ofstream(out + "/short.json") << R"({"name": "short", "sim": {"duration": 5},
      "metrics": {"e_l_window": [0, 5], "e_b_window": [0, 5]}})";
  ASSERT_EQ(RunAuvtune("run " + out + "/short.json -q --report " + out + "/run.json").code, 0);
  Result r = RunAuvtune("plot " + out + "/run.json --out " + out + "/figs");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/report"), std::string::npos) << r.out;
  std::ofstream(out + "/broken.json") << "{\"schema_version\": 1}";
  r = RunAuvtune("plot " + out + "/broken.json --out " + out + "/figs");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("required field is missing"), std::string::npos) << r.out;
  r = RunAuvtune("plot " + out + "/nosuch.csv --out " + out + "/figs");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_FALSE(fs::exists(out + "/figs"));
}

// a user's suite without published values (the shipped missions): every figure of every table, the
// paired comparison over its scenarios, and tables that a second run rewrites byte for byte (the
// stamps, which differ, are in stamps.json)
TEST(PlotTest, AUsersSuiteWithoutPaperValuesGetsEveryFigureAndAPairedComparison) {
  const std::string out = Dir("missions");
  const std::string suite = std::string(AUV_SOURCE_DIR) + "/configs/suites/missions.json";
  const Result r = RunAuvtune("compare " + suite + " -q --figures --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const bool drawn = !auv::report::FindGnuplot().empty();
  for (const char* table : {"survey", "waypoints"}) {
    for (const char* f :
         {"trajectory", "position_error", "inputs_speeds_angles", "envelopes_gappc", "envelopes_ppc", "metrics"}) {
      const std::string stem = out + "/figures/" + table + "_" + f;
      EXPECT_TRUE(fs::exists(stem + ".gp")) << stem;
      if (drawn) {
        EXPECT_TRUE(IsPng(stem + ".png")) << stem;
      }
    }
  }
  const auto paired = nlohmann::json::parse(Slurp(out + "/paired.json"));
  EXPECT_EQ(paired["report"], "paired");
  ASSERT_EQ(paired["pairs"].size(), 6u);  // 4 labels
  const auto& first = paired["pairs"][0];
  EXPECT_EQ(first["a"], "gappc");
  EXPECT_EQ(first["b"], "ppc");
  const auto& e = first["metrics"]["cross_track_rms"];
  EXPECT_EQ(e["scenarios"], 2);
  EXPECT_EQ(e["a_better"].get<int>() + e["b_better"].get<int>() + e["ties"].get<int>(), 2);
  const std::string table = Slurp(out + "/survey.json");
  EXPECT_EQ(table.find("wall_time_s"), std::string::npos);
  EXPECT_EQ(table.find("git_revision"), std::string::npos);
  EXPECT_NE(Slurp(out + "/stamps.json").find("git_revision"), std::string::npos);
  ASSERT_EQ(RunAuvtune("compare " + suite + " -q --jobs 1 --out " + out).code, 0);
  EXPECT_EQ(Slurp(out + "/survey.json"), table);
}

}  // namespace

namespace {

TEST(PlotTest, NewSubcommandsHaveHelp) {
  for (const char* sub : {"plot", "check", "bench"}) {
    const Result r = RunAuvtune(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

}  // namespace

namespace {

TEST(PlotTest, CompareFiguresCoverEveryTable) {
  if (auv::report::FindGnuplot().empty()) GTEST_SKIP() << "gnuplot is not installed here (CI installs gnuplot-nox)";
  const std::string out = Dir("compare");
  const Result r = RunAuvtune("compare -q --figures --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* table : {"table1", "table2"}) {
    for (const char* f :
         {"trajectory", "position_error", "inputs_speeds_angles", "envelopes_gappc", "envelopes_ppc", "metrics"}) {
      EXPECT_TRUE(IsPng(out + "/figures/" + table + "_" + f + ".png")) << table << " " << f;
    }
    EXPECT_FALSE(fs::exists(out + "/figures/" + std::string(table) + "_envelopes_dcarc.png"));
  }
  // the metric windows of the scenario are shaded: e_b [450, 650] s and e_l [1900, 2200] s
  std::ifstream gp(out + "/figures/table1_position_error.gp");
  std::stringstream ss;
  ss << gp.rdbuf();
  EXPECT_NE(ss.str().find("rect from first 450, graph 0 to first 650"), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("rect from first 1900, graph 0 to first 2200"), std::string::npos) << ss.str();
}

}  // namespace
