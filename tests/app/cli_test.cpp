// The real executable: exit codes, one-line errors, untouched outputs, reports that parse.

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
#include "auv/report/figures.hpp"
#include "test_dir.hpp"

namespace {

namespace fs = std::filesystem;

const char* kShort = R"({"name": "short", "sim": {"duration": 20},
  "metrics": {"e_l_window": [10, 20], "e_b_window": [0, 10]}})";

TEST(CliTest, RunPrintsMetricsAndWritesParsableReportAndLog) {
  const std::string sc = Write("short.json", kShort);
  const std::string report = auv::test::TestPath("report.json");
  const std::string log = auv::test::TestPath("log.csv");
  const Result r = RunAuvtune("run " + sc + " --report " + report + " --log " + log + " -q");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("e_l[m]"), std::string::npos);
  const auto j = nlohmann::json::parse(Slurp(report));
  EXPECT_EQ(j["outcome"], "completed");
  EXPECT_EQ(j["controller"], "los_pid");
  EXPECT_EQ(j["scenario"]["name"], "short");
  EXPECT_TRUE(j["metrics"]["E_2"].is_number());
  EXPECT_TRUE(j["gains"]["kp_psi"].is_number());
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);
  std::istringstream csv(Slurp(log));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2,tau3,x_d,y_d,z_d,err_norm", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 2001);
}

TEST(CliTest, EveryBadInputClassExitsTwoWithOneLineAndTouchesNoOutput) {
  struct Case {
    std::string name, text, expect;
  };
  const Case cases[] = {
      {"malformed.json", "{\"name\": ", "malformed JSON"},
      {"wrong_type.json", R"({"name": "x", "sim": {"duration": "2200"}})", "/sim/duration: must be a number"},
      {"unknown.json", R"({"name": "x", "sim": {"duration": 20, "dt": 0.1}})", "/sim/dt: unknown field"},
      {"missing.json", R"({"name": "x"})", "/sim: required field is missing"},
      {"nonfinite.json",
       R"({"name": "x", "sim": {"duration": 20, "max_error": -1e999}})",
       "/sim/max_error: must be finite"},
      {"negative.json",
       R"({"name": "x", "sim": {"duration": -20}})",
       "/sim/duration: must be finite and > 0 (got -20)"},
      {"negstep.json", R"({"name": "x", "sim": {"duration": 20, "control_period": -0.01}})", "/sim/control_period"},
      {"window.json",
       R"({"name": "x", "sim": {"duration": 20}, "metrics": {"e_l_window": [10, 30], "e_b_window": [0, 10]}})",
       "/metrics/e_l_window: window must end within the run"},
  };
  const std::string report = auv::test::TestPath("keep_report.json");
  const std::string log = auv::test::TestPath("keep_log.csv");
  for (const Case& c : cases) {
    std::ofstream(report) << "previous report";
    std::ofstream(log) << "previous log";
    const std::string path = Write(c.name, c.text);
    const Result r = RunAuvtune("run " + path + " --report " + report + " --log " + log);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.out;
    EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.name << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_EQ(Slurp(report), "previous report");
    EXPECT_EQ(Slurp(log), "previous log");
  }
  // bad gains file and unknown controller name
  const std::string gains = Write("bad_gains.json", R"({"controller": "los_pid", "kp_psi": -3})");
  Result r = RunAuvtune("run table1 -g " + gains);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(gains + ": /kp_psi: must be finite and >= 0 (got -3)"), std::string::npos) << r.out;
  r = RunAuvtune("run table1 -c nosuch");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("nosuch"), std::string::npos);
  r = RunAuvtune("run no_such_file.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no_such_file.json"), std::string::npos);
  r = RunAuvtune("run table1 --log-every 0");
  EXPECT_EQ(r.code, 2);
}

TEST(CliTest, ReferencedFilesGainsSuitesAndLogsAreCheckedToo) {
  struct Case {
    std::string args, expect;
  };
  const std::string dir = auv::test::TestDir();
  const std::string missing_vehicle =
      Write("missing_vehicle.json", R"({"name": "x", "sim": {"duration": 20}, "vehicle": "nope/missing.json"})");
  const std::string radius = Write("radius.json", R"({"name": "x", "sim": {"duration": 20},
    "trajectory": {"segments": [{"type": "turn", "radius": -5, "duration": 10}]}})");
  const std::string dup = Write("dup.json", R"({"name": "x", "sim": {"duration": 20, "duration": 30}})");
  const std::string gains_type = Write("gains_type.json", R"({"controller": "gappc", "k2": [900, "a", 0.45]})");
  const std::string gains_len = Write("gains_len.json", R"({"controller": "ppc", "l1": [0.1, 0.2]})");
  const std::string suite = Write("bad_suite.json", R"({"name": "s", "controllers": [{"name": "gappc"}],
    "scenarios": [{"table": "t", "scenario": "short.json",
      "claims": [{"text": "c", "controller": "dcarc", "metric": "e_l", "rank": "lowest", "among": ["gappc"]}]}]})");
  Write("short.json", kShort);
  const std::string suite_table = Write("bad_table.json", R"({"name": "s", "controllers": [{"name": "gappc"}],
    "scenarios": [{"table": "..", "scenario": "short.json"}]})");
  const std::string csv = Write("bad.csv", "t,x\n0,1\n0.01,abc\n");
  const Case cases[] = {
      {"run " + missing_vehicle, missing_vehicle + ": /vehicle: cannot open the referenced file"},
      {"run " + radius, radius + ": /trajectory/segments/0/radius: must be finite and >= 0.1 (got -5)"},
      {"run " + dup, dup + ": /sim/duration: duplicate key"},
      {"run table1 -c gappc -g " + gains_type, gains_type + ": /k2/1: must be a number (got \"a\")"},
      {"run table1 -c ppc -g " + gains_len, gains_len + ": /l1: must be an array of 3 numbers"},
      {"run table1 -c ppc -g " + dir + "/no_gains.json", "no_gains.json: cannot open file"},
      {"compare " + suite + " --out " + dir + "/never",
       suite + ": /scenarios/0/claims/0/controller: must name a controller label of this suite"},
      {"compare " + suite_table + " --out " + dir + "/never", suite_table + ": /scenarios/0/table: must match"},
      {"plot " + csv, csv + ": line 3, column 2: every cell must be a number (got \"abc\")"},
      {"run table1 --report " + dir + "/no/such/folder/r.json", "--report: the output folder"},
  };
  for (const Case& c : cases) {
    const Result r = RunAuvtune(c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir + "/never"));  // a bad suite creates no output folder
}

TEST(CliTest, DivergedRunIsAnOutcomeWithExitThree) {
  // a 1 m error bound cannot hold from a 15 m initial offset: reported, not crashed
  const std::string sc = Write("diverge.json", R"({"name": "d", "sim": {"duration": 20, "max_error": 1},
    "metrics": {"e_l_window": [10, 20], "e_b_window": [0, 10]}})");
  const std::string report = auv::test::TestPath("diverged.json");
  const Result r = RunAuvtune("run " + sc + " -q --report " + report);
  EXPECT_EQ(r.code, 3) << r.out;
  const auto j = nlohmann::json::parse(Slurp(report));
  EXPECT_EQ(j["outcome"], "diverged_error_bound");
  EXPECT_TRUE(j["diverged"].get<bool>());
}

TEST(CliTest, CompareRegeneratesBothTablesAsParsableFiles) {
  const std::string out = auv::test::TestPath("compare_out");
  fs::remove_all(out);
  const Result r = RunAuvtune("compare --out " + out + " -q");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* table : {"table1", "table2"}) {
    const auto j = nlohmann::json::parse(Slurp(out + "/" + table + ".json"));
    EXPECT_EQ(j["table"], table);
    ASSERT_EQ(j["runs"].size(), 4u);
    for (const auto& run : j["runs"]) {
      EXPECT_EQ(run["outcome"], "completed") << run["controller"];
      for (const char* m : {"e_l", "e_b", "E_2", "L2_tau1", "L2_tau23"})
        EXPECT_TRUE(run["metrics"][m].is_number()) << m;
    }
    EXPECT_EQ(j["claims"].size(), 5u);
    for (const auto& c : j["claims"]) EXPECT_EQ(c["holds_on_paper"], true) << c["text"];
    EXPECT_FALSE(j["improvements"].empty());
    for (const auto& imp : j["improvements"]) {
      // the paper's printed percentages agree with its own table to the printed precision
      EXPECT_NEAR(imp["paper_table_percent"].get<double>(), imp["paper_printed_percent"].get<double>(), 0.05);
    }
    const std::string md = Slurp(out + "/" + table + ".md");
    for (const char* row : {"| GAPPC |", "| PPC |", "| DCARC |", "| LOS-PID |"})
      EXPECT_NE(md.find(row), std::string::npos);
  }
  // the Markdown holds no timings, so a second run reproduces it byte for byte
  const std::string first = Slurp(out + "/table2.md");
  ASSERT_EQ(RunAuvtune("compare --out " + out + " -q --jobs 1").code, 0);
  EXPECT_EQ(Slurp(out + "/table2.md"), first);
}

// a user's suite (no published values): the table has no paper columns, and with actuators in the
// plant it gives each actuator's saturated fraction
TEST(CliTest, AUsersSuiteGetsATableWithoutPaperColumnsAndWithSaturation) {
  const std::string src = AUV_SOURCE_DIR;
  const std::string suite = Write("user_suite.json",
                                  R"({"name": "user", "description": "two gain sets on the REMUS helix",
    "controllers": [{"name": "dcarc", "label": "dcarc_a", "gains": ")" +
                                      src + R"(/configs/gains/remus/dcarc.rescaled.json"},
                    {"name": "los_pid", "gains": ")" +
                                      src + R"(/configs/gains/remus/los_pid.rescaled.json"}],
    "scenarios": [{"table": "helix", "title": "REMUS helix", "scenario": ")" +
                                      src + R"(/configs/scenarios/remus_helix.json"}]})");
  const std::string out = auv::test::TestPath("user_suite_out");
  const Result r = RunAuvtune("compare " + suite + " --out " + out + " -q");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string md = Slurp(out + "/helix.md");
  EXPECT_EQ(md.find(" paper |"), std::string::npos) << md;
  EXPECT_NE(md.find("| controller | e_l | e_b | E_2 | L2_tau1 | L2_tau23 | sat_thrust | sat_pitch_fin | sat_yaw_fin |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| DCARC (a) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| LOS-PID |"), std::string::npos) << md;
}

// the numbers of a whitespace-separated data column, `col` counted from 1, # lines skipped
std::vector<double> DataColumn(const std::string& text, int col) {
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string cell;
    for (int k = 0; k < col && row >> cell; ++k) {
    }
    out.push_back(std::stod(cell));
  }
  return out;
}

TEST(CliTest, RunAndPlotDrawOneLogThroughGnuplotIntoTheNamedImage) {
  const std::string sc = Write("plot_short.json", kShort);
  const std::string log = auv::test::TestPath("plot_log.csv");
  const std::string fig = auv::test::TestPath("run_fig.png");
  ASSERT_EQ(RunAuvtune("run " + sc + " -c gappc -q --log " + log + " --plot " + fig).code, 0);
  // data and script beside the image; 5 default panels with 8 curves, depth drawn pointing down
  const std::string gp = Slurp(auv::test::TestPath("run_fig.gp"));
  ASSERT_FALSE(gp.empty());
  EXPECT_TRUE(fs::exists(auv::test::TestPath("run_fig.dat")));
  std::size_t curves = 0;
  for (std::size_t p = gp.find("with lines"); p != std::string::npos; p = gp.find("with lines", p + 1)) ++curves;
  EXPECT_EQ(curves, 8u) << gp;
  EXPECT_NE(gp.find("set yrange [*:*] reverse"), std::string::npos) << gp;
  if (!auv::report::FindGnuplot().empty()) {
    EXPECT_TRUE(fs::is_regular_file(fig));
    EXPECT_EQ(Slurp(fig).substr(1, 3), "PNG");
  }
  // --columns panels into an SVG, by the extension; the data keeps every peak of the columns
  const std::string custom = auv::test::TestPath("custom.svg");
  Result r = RunAuvtune("plot " + log + " --columns \"rho1_1,y1_1;xi1_2\" -o " + custom);
  ASSERT_EQ(r.code, 0) << r.out;
  if (!auv::report::FindGnuplot().empty()) {
    EXPECT_NE(Slurp(custom).find("<svg"), std::string::npos);
  }
  const std::string dat = Slurp(auv::test::TestPath("custom.dat"));
  std::istringstream lines(Slurp(log));
  std::string header;
  std::getline(lines, header);
  int xi_col = 0, k = 0;
  for (std::size_t a = 0; a <= header.size(); ++k) {
    const std::size_t b = std::min(header.find(',', a), header.size());
    if (header.substr(a, b - a) == "xi1_2") xi_col = k;
    a = b + 1;
  }
  double lo = 1e300, hi = -1e300;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream row(line);
    std::string cell;
    for (int c = 0; c <= xi_col && std::getline(row, cell, ','); ++c) {
    }
    lo = std::min(lo, std::stod(cell));
    hi = std::max(hi, std::stod(cell));
  }
  const std::vector<double> drawn = DataColumn(dat, 4);  // t rho1_1 y1_1 xi1_2
  ASSERT_FALSE(drawn.empty());
  // the data files hold 9 significant digits
  EXPECT_NEAR(*std::min_element(drawn.begin(), drawn.end()), lo, 1e-8 * std::abs(lo));
  EXPECT_NEAR(*std::max_element(drawn.begin(), drawn.end()), hi, 1e-8 * std::abs(hi));
  EXPECT_LT(drawn.size(), 2001u);  // thinned
  // an image name names a file, never a folder
  const std::string x_png = auv::test::TestPath("x.png");
  ASSERT_EQ(RunAuvtune("plot " + log + " --out " + x_png).code, 0);
  EXPECT_FALSE(fs::is_directory(x_png));
  r = RunAuvtune("plot " + log + " --columns nosuch -o " + custom);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("nosuch"), std::string::npos);
}

TEST(CliTest, ConfigsReadmeHoldsTheGeneratedFieldReference) {
  // every config, job, tolerance and checkpoint field, documented from the field tables
  const std::string readme = Slurp(std::string(AUV_SOURCE_DIR) + "/configs/README.md");
  const std::string open = "<!-- fields -->\n", close = "<!-- /fields -->";
  const auto a = readme.find(open), b = readme.find(close);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const Result r = RunAuvtune("fields");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(readme.substr(a + open.size(), b - a - open.size()), r.out)
      << "regenerate the tables with: scripts/regen-field-docs.sh build/app/auvtune";
  for (const char* table : {"### Tuning jobs",
                            "### Excitation configs",
                            "### Fit configs",
                            "### Tolerance files",
                            "### Tuning checkpoints",
                            "### Metrics",
                            "### Log columns"}) {
    EXPECT_NE(r.out.find(table), std::string::npos) << table;
  }
}

TEST(CliTest, AnInterruptedRunRemovesItsTemporaryFilesAndKeepsTheOldOutput) {
  // a 20,000 s run logging every step, stopped by SIGTERM (and SIGINT) while its log streams out
  const std::string sc = Write("long.json", R"({"name": "long", "sim": {"duration": 20000},
    "metrics": {"e_l_window": [0, 10], "e_b_window": [0, 10]}})");
  for (const char* sig : {"TERM", "INT"}) {
    const std::string log = auv::test::TestPath(std::string("log_") + sig + ".csv");
    std::ofstream(log) << "previous log";
    const Result r = RunShell(std::string(AUVTUNE_EXE) + " run " + sc + " -q --log " + log +
                              " & pid=$!; sleep 1; kill -" + sig + " $pid; wait $pid; echo status=$?");
    EXPECT_NE(r.out.find(std::string("status=") + (std::string(sig) == "TERM" ? "143" : "130")), std::string::npos)
        << r.out;
    EXPECT_EQ(Slurp(log), "previous log");
    for (const auto& e : fs::directory_iterator(auv::test::TestDir())) {
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
    }
  }
}

TEST(CliTest, OutputsOntoDevicesSymlinksAndStandardOutputAreWrittenNotReplaced) {
  // /dev/null stays the device; a symlink stays a link and its target gets the report; - is stdout
  Result r = RunAuvtune("run " + Write("short.json", kShort) + " -q --report /dev/null --log /dev/null");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(fs::status("/dev/null").type(), fs::file_type::character);
  const std::string target = auv::test::TestPath("target.json"), link = auv::test::TestPath("link.json");
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  ASSERT_EQ(RunAuvtune("run " + auv::test::TestPath("short.json") + " -q --report " + link).code, 0);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(nlohmann::json::parse(Slurp(target))["report"], "run");
  r = RunAuvtune("run " + auv::test::TestPath("short.json") + " -q --report -");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"report\": \"run\""), std::string::npos);
}

TEST(CliTest, EverySubcommandHasHelp) {
  for (const char* sub : {"", "run", "compare", "plot", "fields"}) {
    const Result r = RunAuvtune(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

}  // namespace
