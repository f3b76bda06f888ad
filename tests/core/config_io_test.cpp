// Strict JSON configs: the shipped files load, embedded copies match them, bad input is located.

#include "auv/config_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_dir.hpp"
#include "test_util.hpp"

namespace auv {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ConfigIoTest, PaperScenariosLoadWithSpecDefaults) {
  const Scenario t1 = LoadScenario(test::SourcePath("configs/scenarios/table1.json"));
  EXPECT_EQ(t1.name, "table1");
  EXPECT_EQ(t1.current.kind, CurrentParams::Kind::kNone);
  EXPECT_DOUBLE_EQ(t1.sim.duration, 2200.0);
  EXPECT_DOUBLE_EQ(t1.sim.control_period, 0.01);
  EXPECT_DOUBLE_EQ(t1.vehicle.zB, -0.1);
  EXPECT_DOUBLE_EQ(t1.nominal.Resolve(t1.vehicle).m11, 1.2 * 215.0);
  const Scenario t2 = LoadScenario("table2");
  EXPECT_EQ(t2.current.kind, CurrentParams::Kind::kCosine);
  EXPECT_DOUBLE_EQ(t2.current.speed, 0.5);
  EXPECT_DOUBLE_EQ(t2.current.beta_deg, 60.0);
  EXPECT_DOUBLE_EQ(t2.current.omega, 0.01);
  EXPECT_EQ(t2.source, "embedded:configs/scenarios/table2.json");
}

TEST(ConfigIoTest, EmbeddedConfigsAreByteCopiesOfTheFiles) {
  for (const char* rel :
       {"scenarios/table1.json", "scenarios/table2.json", "vehicles/paper.json", "gains/los_pid.default.json"}) {
    EXPECT_EQ(EmbeddedConfig(rel), ReadText(test::SourcePath(std::string("configs/") + rel))) << rel;
  }
}

TEST(ConfigIoTest, ShippedDefaultsEqualTheInCodeDefaults) {
  // the paper vehicle file and the LOS-PID gains file hold exactly the built-in values
  const VehicleParams v = LoadVehicle(test::SourcePath("configs/vehicles/paper.json"));
  const VehicleParams d;
  Scenario a, b;
  a.vehicle = v;
  b.vehicle = d;
  EXPECT_EQ(ScenarioJson(a).Dump(), ScenarioJson(b).Dump());
  // every controller of the registry: its shipped gains file holds exactly its built-in gains
  for (const ControllerType& t : ControllerTypes()) {
    const std::unique_ptr<Gains> shipped = LoadGains(t, test::SourcePath("configs/" + t.default_gains_file));
    EXPECT_EQ(GainsJson(t, *shipped).Dump(), GainsJson(t, *t.default_gains()).Dump()) << t.name;
  }
}

TEST(ConfigIoTest, PaperTrajectoryFromJsonEqualsBuiltIn) {
  const Scenario sc = LoadScenario("table1");
  Reference a, b;
  const Trajectory from_json(sc.trajectory), built_in(TrajectoryParams::Paper());
  for (double t : {0.0, 450.0, 950.0, 2200.0}) {
    from_json.Evaluate(t, &a);
    built_in.Evaluate(t, &b);
    EXPECT_EQ(a.position, b.position);
  }
}

ConfigError ParseError(const std::string& text) {
  try {
    ParseScenario(text, "bad.json", ".");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for: " << text;
  return ConfigError("", "", "", "");
}

TEST(ConfigIoTest, BadInputNamesFilePathValueAndRule) {
  const std::string ok_sim = R"("sim": {"duration": 100})";
  struct Case {
    std::string text, path, rule_part;
  };
  const Case cases[] = {
      {R"({"name": "x", "sim": {"duration": -5}})", "/sim/duration", "> 0"},
      {R"({"name": "x", "sim": {"duration": "long"}})", "/sim/duration", "must be a number"},
      {R"({"name": "x", "sim": {}})", "/sim/duration", "required field is missing"},
      {R"({"name": "x", "sim": {"duration": 100, "durration": 5}})", "/sim/durration", "unknown field"},
      {R"({"name": "x", )" + ok_sim + R"(, "colour": 1})", "/colour", "unknown field"},
      {R"({)" + ok_sim + R"(})", "/name", "required field is missing"},
      {R"({"name": "x", "sim": {"duration": 100, "control_period": 0}})", "/sim/control_period", "> 0"},
      {R"({"name": "x", "sim": {"duration": 100, "substeps": 1.5}})", "/sim/substeps", "integer"},
      {R"({"name": "x", "sim": {"duration": 1e999}})", "/sim/duration", "finite"},
      {R"({"name": "x", )" + ok_sim + R"(, "metrics": {"e_b_window": [650, 450]}})", "/metrics/e_b_window", "lo < hi"},
      {R"({"name": "x", )" + ok_sim + R"(})", "/metrics/e_l_window", "within the run"},
      {R"({"name": "x", )" + ok_sim + R"(, "current": {"kind": "tidal"}})", "/current/kind", "one of"},
      {R"({"name": "x", )" + ok_sim + R"(, "vehicle": {"m11": 1}})", "/vehicle/m22", "missing"},
      {R"({"name": "x", )" + ok_sim +
           R"(, "trajectory": {"segments": [{"type": "helix", "vertical_rate": 3, "duration": 10}]}})",
       "/trajectory/segments/0/vertical_rate",
       "speed"},
      {R"({"name": "x", )" + ok_sim + R"(, "initial_state": {"position": [1, 2]}})",
       "/initial_state/position",
       "array of 3"},
  };
  for (const Case& c : cases) {
    const ConfigError e = ParseError(c.text);
    EXPECT_EQ(e.file(), "bad.json") << c.text;
    EXPECT_EQ(e.path(), c.path) << c.text << " -> " << e.what();
    EXPECT_NE(std::string(e.what()).find(c.rule_part), std::string::npos) << c.text << " -> " << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json: " + c.path), std::string::npos) << e.what();
  }
}

TEST(ConfigIoTest, TrajectoryListsBeyondTheirLimitsAreRefusedBeforeTheyAreRead) {
  auto scenario = [](const std::string& list, int n, const std::string& element) {
    std::string t = R"({"name": "x", "sim": {"duration": 3000}, "trajectory": {)";
    t += (list == "waypoints" ? R"("end": "stop", ")" : "\"") + list + "\": [";
    for (int i = 0; i < n; ++i) t += (i ? "," : "") + element;
    return t + "]}}";
  };
  const std::string segment = R"({"type": "straight", "duration": 1})";
  const ConfigError segments = ParseError(scenario("segments", 10001, segment));
  EXPECT_EQ(segments.path(), "/trajectory/segments");
  EXPECT_EQ(segments.value(), "10001 elements");
  EXPECT_EQ(segments.rule(), "must be an array of at most 10000 Trajectory segment (`trajectory/segments/N`) objects");
  EXPECT_EQ(ParseScenario(scenario("segments", 10000, segment), "ok.json", ".").trajectory.segments.size(), 10000u);
  // 200,000 waypoints: refused by the length of the list, not after converting every waypoint
  const ConfigError waypoints = ParseError(scenario("waypoints", 200000, R"({"at": [0, 0, 5]})"));
  EXPECT_EQ(waypoints.path(), "/trajectory/waypoints");
  EXPECT_EQ(waypoints.value(), "200000 elements");
  EXPECT_NE(waypoints.rule().find("at most 10000 Waypoint"), std::string::npos) << waypoints.what();
  // a trajectory built in code is held to the same limit by Validate()
  auv::TrajectoryParams p = auv::TrajectoryParams::Paper();
  p.segments.resize(auv::TrajectoryParams::kMaxSegments + 1, p.segments.front());
  EXPECT_THROW(p.Validate(), ConfigError);
}

TEST(ConfigIoTest, MalformedJsonIsReportedWithPosition) {
  const ConfigError e = ParseError("{\"name\": \"x\",, }");
  EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos);
  const ConfigError n = ParseError(R"({"name": "x", "sim": {"duration": NaN}})");
  EXPECT_NE(std::string(n.what()).find("malformed JSON"), std::string::npos);
}

TEST(ConfigIoTest, GainsFileForAnotherControllerIsRejected) {
  const std::string path = auv::test::TestPath("wrong_gains.json");
  std::ofstream(path) << R"({"controller": "gappc"})";
  try {
    MakeController("los_pid", path, LoadScenario("table1"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/controller");
  }
}

TEST(ConfigIoTest, FieldReferenceCoversEveryStruct) {
  const std::string doc = FieldReferenceMarkdown();
  for (const char* f : {"`m22`", "`beta_deg`", "`vertical_rate`", "`control_period`", "`e_b_window`", "`kp_psi`"}) {
    EXPECT_NE(doc.find(f), std::string::npos) << f;
  }
}

}  // namespace
}  // namespace auv

namespace auv {
namespace {}  // namespace
}  // namespace auv
