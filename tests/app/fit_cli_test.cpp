// `auvtune excite` and `auvtune fit` as a user runs them: exit codes, bad logs named, reports.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli_util.hpp"

namespace {

std::string Tmp(const std::string& name) { return auv::test::TestPath(name); }

TEST(FitCliTest, ExciteThenFitWritesAVehicleAndAStampedReport) {
  const std::string log = Tmp("clean.csv"), val = Tmp("val.csv"), veh = Tmp("fitted.json"), rep = Tmp("fit.json");
  ASSERT_EQ(RunAuvtune("excite table1 --duration 12 --out " + log).code, 0);
  ASSERT_EQ(RunAuvtune("excite table1 --duration 5 --out " + val).code, 0);
  const Result r =
      RunAuvtune("fit " + log + " --out " + veh + " --report " + rep + " --validate " + val + " --initial-factor 1.2");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(Slurp(rep));
  EXPECT_EQ(j["report"], "fit");
  EXPECT_TRUE(j.contains("config_hash"));
  ASSERT_EQ(j["parameters"].size(), 17u);
  EXPECT_EQ(j["parameters"][16]["name"], "w_minus_b");
  // no --initial: the paper vehicle is the start, and stderr says so
  EXPECT_NE(r.out.find("no --initial given"), std::string::npos) << r.out;
  // the model is judged: a noise-free log of the model's own structure
  EXPECT_EQ(j["model"]["verdict"], "adequate");
  EXPECT_EQ(j["advice"], "");
  EXPECT_EQ(j["parameters"][0]["name"], "m11");
  EXPECT_TRUE(j["parameters"][0].contains("verdict"));
  for (const char* ch : {"theta", "psi", "u", "v", "w", "q", "r"}) {
    EXPECT_TRUE(j["residual_rms"].contains(ch)) << ch;
    EXPECT_TRUE(j["validation"]["prediction_error_rms"].contains(ch)) << ch;
  }
  EXPECT_TRUE(j["solver"].contains("iterations"));
  const auto v = nlohmann::json::parse(Slurp(veh));
  EXPECT_NEAR(v["m11"].get<double>(), 215.0, 2.0);
  // the fitted vehicle is a vehicle file the rest of the tool reads: the DCARC's nominal model
  const std::string sc = Tmp("nominal_fitted.json");
  std::ofstream(sc)
      << R"({"name": "s", "sim": {"duration": 20}, "metrics": {"e_l_window": [10, 20], "e_b_window": [0, 10]},
    "nominal_model": {"vehicle": ")"
      << veh << R"("}})";
  const Result run = RunAuvtune("run " + sc + " -c dcarc -q");
  EXPECT_EQ(run.code, 0) << run.out;
}

// the long identification commands show progress on stderr like the others, and -q silences it
TEST(FitCliTest, ExciteAndFitShowProgressOnRequestAndNoneWithQuiet) {
  const std::string log = Tmp("p.csv");
  Result r = RunAuvtune("excite table1 --duration 12 --progress --out " + log);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("excite/table1 100 %"), std::string::npos) << r.out;
  r = RunAuvtune("excite table1 --duration 12 -q --out " + log);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find('%'), std::string::npos) << r.out;
  r = RunAuvtune("fit " + log + " --progress --initial-factor 1.2 --out " + Tmp("v.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("fit: iteration 1 of at most 100, cost"), std::string::npos) << r.out;
  r = RunAuvtune("fit " + log + " -q --initial-factor 1.2 --out " + Tmp("v.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("fit: iteration"), std::string::npos) << r.out;
}

TEST(FitCliTest, AFailedFitWritesAValidReportOfUnestimatedParametersAndNoVehicle) {
  // a log no model can follow (one input of 1e300 N): Ceres stops with FAILURE
  std::string log = "t,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2,tau3\n";
  for (int k = 0; k < 500; ++k) {
    log += std::to_string(0.01 * k) + ",0,0,0,0,0,1,0,0,0,0," + (k == 3 ? std::string("1e300") : "300") + ",0,0\n";
  }
  const std::string csv = Write("broken.csv", log), veh = Tmp("vehicle.json"), rep = Tmp("fit.json");
  const Result r = RunAuvtune("fit " + csv + " --out " + veh + " --report " + rep + " --initial-factor 1.2");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("fit failed"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("CHOLMOD"), std::string::npos) << r.out;  // the libraries stay silent
  EXPECT_EQ(r.out.find("WARNING"), std::string::npos) << r.out;
  EXPECT_FALSE(std::ifstream(veh).good());  // no vehicle file to use by mistake
  const auto j = nlohmann::json::parse(Slurp(rep));
  EXPECT_EQ(j["solver"]["termination"], "FAILURE");
  for (const auto& p : j["parameters"])
    EXPECT_EQ(p["verdict"], p["fixed"].get<bool>() ? "fixed" : "not estimated") << p;
  for (const auto& [ch, v] : j["residual_rms"].items()) EXPECT_TRUE(v.is_null()) << ch;
  // the report conforms to the tool's own schema: `check` reads it
  EXPECT_EQ(RunAuvtune("check " + rep + " --baseline " + rep).code, 0);
}

TEST(FitCliTest, LogWithoutAColumnExitsTwoNamingIt) {
  const std::string bad = Tmp("nocol.csv");
  std::ofstream(bad) << "t,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2\n0,0,0,0,0,0,1,0,0,0,0,1,0\n";
  const Result r = RunAuvtune("fit " + bad + " --out " + Tmp("v.json"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("column tau3"), std::string::npos) << r.out;
}

TEST(FitCliTest, NaNRowExitsTwoNamingRowAndColumn) {
  const std::string bad = Tmp("nan.csv");
  std::ofstream out(bad);
  out << "t,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2,tau3\n";
  for (int i = 0; i < 5; ++i) out << 0.01 * i << ",0,0,0,0,0," << (i == 2 ? "nan" : "1") << ",0,0,0,0,1,0,0\n";
  out.close();
  const Result r = RunAuvtune("fit " + bad + " --out " + Tmp("v.json"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("row 3, column u"), std::string::npos) << r.out;
}

TEST(FitCliTest, UnknownFitConfigFieldExitsTwo) {
  const std::string cfg = Tmp("cfg.json");
  std::ofstream(cfg) << R"({"window": 1.0})";
  const Result r = RunAuvtune("fit x.csv --out " + Tmp("v.json") + " --config " + cfg);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("unknown field"), std::string::npos) << r.out;
}

}  // namespace

namespace {

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(FitCliTest, CompareShowsTheDcarcOnTwoNominalModelsSideBySide) {
  // the DCARC believing the exact plant (a perfect fit) beside the DCARC believing 1.2 x the plant
  const std::string dir = auv::test::TestDir();
  WriteFile(dir + "/fitcli_short.json", R"({"name": "short", "sim": {"duration": 20},
    "metrics": {"e_l_window": [10, 20], "e_b_window": [0, 10]}})");
  const std::string suite = dir + "/fitcli_suite.json";
  const std::string vehicle = std::string(AUV_SOURCE_DIR) + "/configs/vehicles/paper.json";
  WriteFile(suite,
            R"({"name": "ident", "controllers": [
      {"name": "dcarc"},
      {"name": "dcarc", "label": "dcarc_fitted", "nominal_model": {"vehicle": ")" +
                vehicle + R"("}}],
    "scenarios": [{"table": "t", "scenario": "fitcli_short.json"}]})");
  const std::string out = dir + "/fitcli_compare";
  const Result r = RunAuvtune("compare " + suite + " --out " + out + " -q");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string md = Slurp(out + "/t.md");
  EXPECT_NE(md.find("| DCARC |"), std::string::npos) << md;
  EXPECT_NE(md.find("| DCARC (fitted) |"), std::string::npos) << md;
  const auto j = nlohmann::json::parse(Slurp(out + "/t.json"));
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][1]["label"], "dcarc_fitted");
  EXPECT_EQ(j["runs"][1]["controller"], "dcarc");
  EXPECT_NE(j["runs"][0]["metrics"]["E_2"], j["runs"][1]["metrics"]["E_2"]);
}

TEST(FitCliTest, SuiteEntriesNeedDistinctLabels) {
  const std::string dir = auv::test::TestDir();
  WriteFile(dir + "/fitcli_short2.json", R"({"name": "short", "sim": {"duration": 20},
    "metrics": {"e_l_window": [10, 20], "e_b_window": [0, 10]}})");
  const std::string suite = dir + "/fitcli_dup.json";
  WriteFile(suite, R"({"name": "ident", "controllers": [{"name": "dcarc"},
      {"name": "dcarc", "nominal_model": {"factor": 1.0}}],
    "scenarios": [{"table": "t", "scenario": "fitcli_short2.json"}]})");
  const Result r = RunAuvtune("compare " + suite + " --out " + dir + "/fitcli_never -q");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/controllers/1/name"), std::string::npos) << r.out;
}

}  // namespace
