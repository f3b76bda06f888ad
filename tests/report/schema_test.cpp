// Every report the commands write validates against the committed schema (schema/report.schema.json),
// and the validator rejects what the schema forbids.

#include "auv/report/schema.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auv/controller_registry.hpp"
#include "auv/fields.hpp"
#include "auv/io/json.hpp"
#include "auv/io/json_schema.hpp"
#include "auv/simulator.hpp"
#include "test_dir.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

int RunAuvtune(const std::string& args) {
  const std::string cmd = std::string(AUVTUNE_EXE) + " " + args + " >/dev/null 2>&1";
  return WEXITSTATUS(std::system(cmd.c_str()));
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Dir(const std::string& name) {
  const std::string d = auv::test::TestPath(name);  // inside the test's own folder
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// the validator on texts (both parsed by the one reader)
bool ValidateText(const std::string& schema,
                  const std::string& doc,
                  const std::string& name,
                  auv::io::SchemaViolation* v) {
  return auv::io::ValidateJson(auv::io::ParseJson(schema, "schema"), auv::io::ParseJson(doc, name), v);
}

const std::string& CommittedSchema() {
  static const std::string s = Slurp(std::string(AUV_SOURCE_DIR) + "/schema/report.schema.json");
  return s;
}

// validates against the file in the repository, not the compiled-in copy
::testing::AssertionResult Conforms(const std::string& path) {
  const std::string text = Slurp(path);
  if (text.empty()) return ::testing::AssertionFailure() << path << " is empty or missing";
  auv::io::SchemaViolation v;
  if (ValidateText(CommittedSchema(), text, path, &v)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << path << ": " << v.path << ": " << v.value << ": " << v.rule;
}

const char* kShort = R"({"name": "short", "sim": {"duration": 20},
  "metrics": {"e_l_window": [10, 20], "e_b_window": [0, 10]}})";

TEST(ReportSchemaTest, CompiledInSchemaIsTheCommittedFile) {
  EXPECT_EQ(auv::report::ReportSchemaText(), CommittedSchema());
}

TEST(ReportSchemaTest, TheSchemasOutcomesAreTheSimulatorsOutcomes) {
  const json schema = json::parse(CommittedSchema());
  std::vector<std::string> names(auv::kOutcomeNames.begin(), auv::kOutcomeNames.end());
  EXPECT_EQ(schema["$defs"]["outcome"]["enum"].get<std::vector<std::string>>(), names);
}

TEST(ReportSchemaTest, RunReportsOfEveryControllerConform) {
  const std::string d = Dir("run");
  std::ofstream(d + "/short.json") << kShort;
  for (const std::string& c : auv::ControllerNames()) {  // the registry: a new controller is tested too
    const std::string report = d + "/" + c + ".json";
    ASSERT_EQ(RunAuvtune("run " + d + "/short.json -q -c " + c + " --report " + report), 0) << c;
    EXPECT_TRUE(Conforms(report));
    EXPECT_EQ(json::parse(Slurp(report))["report"], "run");
  }
}

TEST(ReportSchemaTest, CompareReportsConform) {
  const std::string d = Dir("compare");
  ASSERT_EQ(RunAuvtune("compare -q --out " + d), 0);
  for (const char* t : {"table1", "table2"}) {
    EXPECT_TRUE(Conforms(d + "/" + t + ".json"));
    const json j = json::parse(Slurp(d + "/" + t + ".json"));
    EXPECT_EQ(j["report"], "compare");
    EXPECT_EQ(j["schema_version"], 1);
    EXPECT_EQ(j["config_hash"].get<std::string>().size(), 16u);
  }
}

TEST(ReportSchemaTest, BenchReportConformsAndKeepsGoogleBenchmarkContext) {
#ifndef AUV_BENCH_EXE
  GTEST_SKIP() << "benchmarks not built (AUVTUNE_BUILD_BENCH=OFF)";
#else
  const std::string d = Dir("bench");
  ASSERT_EQ(RunAuvtune("bench --bench-exe " + std::string(AUV_BENCH_EXE) +
                       " --filter BM_VehicleDerivatives --min-time 0.01 --repetitions 1 --out " + d),
            0);
  EXPECT_TRUE(Conforms(d + "/bench.json"));
  const json j = json::parse(Slurp(d + "/bench.json"));
  EXPECT_EQ(j["report"], "bench");
  EXPECT_TRUE(j["context"].contains("num_cpus"));
  EXPECT_EQ(j["benchmarks"][0]["name"], "BM_VehicleDerivatives");
  EXPECT_NE(Slurp(d + "/bench.md").find("BM_VehicleDerivatives"), std::string::npos);
#endif
}

TEST(ReportSchemaTest, TuneAndFitExamplesConform) {
  EXPECT_TRUE(Conforms(std::string(AUV_TEST_DATA) + "/reports/tune_synthetic.json"));
  EXPECT_TRUE(Conforms(std::string(AUV_TEST_DATA) + "/reports/fit_synthetic.json"));
}

TEST(ReportSchemaTest, CommittedResultsConform) {
  for (const char* f : {"results/baselines/table1.json",
                        "results/baselines/table2.json",
                        "results/table1.json",
                        "results/table2.json",
                        "results/bench/bench.json",
                        "results/identification/fit_clean.json",
                        "results/identification/fit_realistic.json",
                        "results/identification/dcarc_fitted_tuned.report.json",
                        "results/paired.json",
                        "results/missions/paired.json",
                        "results/missions/survey.json",
                        "results/campaigns/paper.json"}) {
    EXPECT_TRUE(Conforms(std::string(AUV_SOURCE_DIR) + "/" + f));
  }
  int tune_reports = 0;
  for (const auto& e : fs::directory_iterator(std::string(AUV_SOURCE_DIR) + "/results/tuned")) {
    const std::string name = e.path().filename().string();
    if (name.size() > 12 && name.compare(name.size() - 12, 12, ".report.json") == 0) {
      EXPECT_TRUE(Conforms(e.path().string()));
      ++tune_reports;
    }
  }
  EXPECT_GE(tune_reports, 6);
}

TEST(ReportSchemaTest, RealTuneReportConformsAndAnEditedOneDoesNot) {
  const std::string d = Dir("tune");
  ASSERT_EQ(RunAuvtune("tune " + std::string(AUV_TEST_DATA) + "/tune/job.json -q --out " + d), 0);
  const std::string report = d + "/short_job.report.json";
  EXPECT_TRUE(Conforms(report));
  json j = json::parse(Slurp(report));
  j["search"].erase("termination");
  std::ofstream(d + "/edited.json") << j.dump();
  EXPECT_FALSE(Conforms(d + "/edited.json"));
}

json Minimal() { return json::parse(Slurp(std::string(AUV_TEST_DATA) + "/reports/fit_synthetic.json")); }

std::string Violation(const json& doc) {
  auv::io::SchemaViolation v;
  if (ValidateText(CommittedSchema(), doc.dump(), "doc", &v)) return "conforms";
  return v.path + " | " + v.rule;
}

TEST(ReportSchemaTest, RejectsMissingHeaderWrongTypesAndUnknownKinds) {
  json j = Minimal();
  j.erase("git_revision");
  EXPECT_EQ(Violation(j), "/git_revision | required field is missing");
  j = Minimal();
  j["wall_time_s"] = "fast";
  EXPECT_EQ(Violation(j), "/wall_time_s | must be of type \"number\"");
  j = Minimal();
  j["report"] = "poem";
  EXPECT_NE(Violation(j).find("/report | must be one of"), std::string::npos);
  j = Minimal();
  j["config_hash"] = "xyz";
  EXPECT_NE(Violation(j).find("/config_hash | must match the pattern"), std::string::npos);
  j = Minimal();
  j.erase("residual_rms");  // the fit section is required for a fit report
  EXPECT_EQ(Violation(j), "/residual_rms | required field is missing");
  j = Minimal();
  j["residual_rms"]["u"] = -1.0;
  EXPECT_EQ(Violation(j), "/residual_rms/u | must be >= 0");
}

TEST(ReportSchemaTest, ValidatorRejectsKeywordsItDoesNotImplement) {
  EXPECT_THROW(ValidateText(R"({"type": "object", "propertyNames": {"pattern": "^a"}})", "{}", "doc", nullptr),
               std::invalid_argument);
  EXPECT_THROW(ValidateText(R"({"$ref": "#/$defs/none"})", "{}", "doc", nullptr), std::invalid_argument);
  EXPECT_THROW(ValidateText("{}", "{", "doc", nullptr), auv::ConfigError);
}

TEST(ReportSchemaTest, ValidatorImplementsCombinators) {
  const std::string s = R"({"oneOf": [{"type": "integer"}, {"type": "number", "minimum": 10}],
    "if": {"type": "integer"}, "then": {"maximum": 100}, "else": {"exclusiveMinimum": 0}})";
  auv::io::SchemaViolation v;
  EXPECT_TRUE(ValidateText(s, "5", "d", &v));
  EXPECT_FALSE(ValidateText(s, "12", "d", &v));   // both oneOf alternatives match
  EXPECT_FALSE(ValidateText(s, "1.5", "d", &v));  // neither
  const std::string c = R"({"if": {"type": "integer"}, "then": {"maximum": 100}, "else": {"exclusiveMinimum": 0}})";
  EXPECT_TRUE(ValidateText(c, "50", "d", &v));
  EXPECT_FALSE(ValidateText(c, "500", "d", &v));  // if integer then maximum 100
  EXPECT_EQ(v.rule, "must be <= 100");
  EXPECT_TRUE(ValidateText(c, "500.5", "d", &v));
  EXPECT_FALSE(ValidateText(c, "-0.5", "d", &v));  // else exclusiveMinimum 0
  EXPECT_EQ(v.rule, "must be > 0");
  const std::string a = R"({"type": "array", "minItems": 2, "items": {"enum": ["a", "b"]}})";
  EXPECT_TRUE(ValidateText(a, R"(["a", "b"])", "d", &v));
  EXPECT_FALSE(ValidateText(a, R"(["a"])", "d", &v));
  EXPECT_FALSE(ValidateText(a, R"(["a", "c"])", "d", &v));
  EXPECT_EQ(v.path, "/1");
  const std::string o = R"({"type": "object", "properties": {"a": {"const": 1}}, "additionalProperties": false})";
  EXPECT_FALSE(ValidateText(o, R"({"a": 1, "b": 2})", "d", &v));
  EXPECT_EQ(v.path, "/b");
  EXPECT_EQ(v.rule, "unknown field");
}

}  // namespace
