// The bad-input battery: every subcommand, every reader, every flag. Each case must exit 2 with one
// line naming the file and JSON path (or the flag) and the rule, and must leave a pre-existing
// output file byte-identical and a pre-existing output folder as it was.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_util.hpp"
#include "test_dir.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct BadInput {
  std::string name;                          // test name
  std::string args;                          // {D}: the test folder, {KEEP}: the kept file, {KEEPDIR}: the kept folder
  std::map<std::string, std::string> files;  // written into {D} first ("-> TARGET": a symbolic link to TARGET)
  std::string expect;                        // in the one-line message
  std::string file;                          // the file the message names ("" = a flag; {D} substituted)
};
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::string Substitute(std::string s, const std::string& dir) {
  for (const auto& [key, value] : std::map<std::string, std::string>{
           {"{KEEPDIR}", dir + "/keepdir"}, {"{KEEP}", dir + "/keep.out"}, {"{D}", dir}}) {
    for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) {
      s.replace(at, key.size(), value);
    }
  }
  return s;
}

// `base` with the value at the JSON pointer `path` replaced ("/sim/duration"), or removed (null value + erase)
json With(json base, const std::string& path, const json& value) {
  base[json::json_pointer(path)] = value;
  return base;
}
json Without(json base, const std::string& path) {
  const json::json_pointer p(path);
  base[p.parent_pointer()].erase(p.back());
  return base;
}

const json kScenario = json::parse(R"({"name": "short", "sim": {"duration": 20},
  "metrics": {"e_l_window": [10, 20], "e_b_window": [0, 10]}})");
const std::string kDeep = "{\"description\": " + std::string(100000, '[') + std::string(100000, ']') + "}";

std::string Src(const std::string& rel) { return std::string(AUV_SOURCE_DIR) + "/" + rel; }

// the paper vehicle as an inline vehicle object (every required field)
json PaperVehicle() {
  std::ifstream in(Src("configs/vehicles/paper.json"));
  json v = json::parse(in);
  v.erase("name");
  v.erase("description");
  return v;
}

// a waypoint mission of these waypoints that holds its heading at the end
json Mission(const json& waypoints) { return {{"waypoints", waypoints}, {"end", "hold"}}; }
const json kSquare = {{{"at", {0, 0, 5}}}, {{"at", {100, 0, 5}}}, {{"at", {100, 100, 5}}}, {{"at", {0, 100, 5}}}};

void ScenarioCases(std::vector<BadInput>* out) {
  struct P {
    const char* name;
    json doc;
    const char* expect;
  };
  const P cases[] = {
      {"sim_duration_string", With(kScenario, "/sim/duration", "20"), "/sim/duration: must be a number"},
      {"sim_duration_negative", With(kScenario, "/sim/duration", -20), "/sim/duration: must be finite and > 0"},
      {"sim_period_zero", With(kScenario, "/sim/control_period", 0), "/sim/control_period: must be finite and > 0"},
      {"sim_substeps_zero", With(kScenario, "/sim/substeps", 0), "/sim/substeps: must be an integer in [1, 1000]"},
      {"sim_substeps_fraction", With(kScenario, "/sim/substeps", 1.5), "/sim/substeps: must be an integer"},
      {"sim_pitch_limit",
       With(kScenario, "/sim/max_pitch_deg", 95),
       "/sim/max_pitch_deg: must be finite and in (0, 90)"},
      {"sim_unknown_field", With(kScenario, "/sim/dt", 0.1), "/sim/dt: unknown field"},
      {"sim_missing", Without(kScenario, "/sim"), "/sim: required field is missing"},
      {"sim_not_whole_periods", With(kScenario, "/sim/duration", 20.005), "whole number of control periods"},
      {"sim_too_many_periods",
       With(With(kScenario, "/sim/duration", 1e12), "/metrics/e_l_window", {0, 1}),
       "limit of a run, 1e9 control periods"},
      {"name_missing", Without(kScenario, "/name"), "/name: required field is missing"},
      {"name_empty", With(kScenario, "/name", ""), "/name: must be a non-empty string"},
      {"unknown_top_field", With(kScenario, "/colour", "red"), "/colour: unknown field"},
      {"window_reversed",
       With(kScenario, "/metrics/e_b_window", {10, 0}),
       "/metrics/e_b_window: window must satisfy lo < hi"},
      {"window_after_run",
       With(kScenario, "/metrics/e_l_window", {10, 30}),
       "/metrics/e_l_window: window must end within"},
      {"window_three_numbers",
       With(kScenario, "/metrics/e_l_window", {1, 2, 3}),
       "/metrics/e_l_window: must be an array of 2"},
      {"settle_band_zero", With(kScenario, "/metrics/settle_band", 0), "/metrics/settle_band: must be finite and > 0"},
      {"current_kind_number", With(kScenario, "/current", {{"kind", 2}}), "/current/kind: must be one of"},
      {"current_speed_negative",
       With(kScenario, "/current", {{"speed", -1}}),
       "/current/speed: must be finite and >= 0"},
      {"current_beta_range",
       With(kScenario, "/current", {{"beta_deg", 400}}),
       "/current/beta_deg: must be finite and in"},
      {"current_variant", With(kScenario, "/current", {{"variant", "C"}}), "/current/variant: must be one of"},
      {"trajectory_speed_string",
       With(kScenario, "/trajectory", {{"speed", "fast"}}),
       "/trajectory/speed: must be a number"},
      {"trajectory_no_segments",
       With(kScenario, "/trajectory", {{"segments", json::array()}}),
       "/trajectory/segments: must hold at least one segment"},
      {"segment_type_missing",
       With(kScenario, "/trajectory", {{"segments", {{{"duration", 10}}}}}),
       "/trajectory/segments/0/type: required field is missing"},
      {"segment_type_unknown",
       With(kScenario, "/trajectory", {{"segments", {{{"type", "loop"}, {"duration", 10}}}}}),
       "/trajectory/segments/0/type: must be one of"},
      {"segment_radius",
       With(kScenario, "/trajectory", {{"segments", {{{"type", "turn"}, {"radius", -5}, {"duration", 10}}}}}),
       "/trajectory/segments/0/radius: must be finite and >= 0.1"},
      {"segment_straight_angle",
       With(kScenario, "/trajectory", {{"segments", {{{"type", "straight"}, {"angle_deg", 90}, {"duration", 10}}}}}),
       "/trajectory/segments/0/angle_deg: a straight segment has no turn angle"},
      {"segment_blend_too_long",
       With(kScenario,
            "/trajectory",
            {{"segments",
              {{{"type", "straight"}, {"duration", 10}}, {{"type", "turn"}, {"duration", 5}, {"blend", 8}}}}}),
       "/trajectory/segments/1/blend: must be <= the segment duration"},
      {"segment_vertical_rate",
       With(kScenario, "/trajectory", {{"segments", {{{"type", "straight"}, {"duration", 10}, {"vertical_rate", 2}}}}}),
       "/trajectory/segments/0/vertical_rate: |vertical_rate| must be < speed"},
      {"initial_position_short",
       With(kScenario, "/initial_state", {{"position", {1, 2}}}),
       "/initial_state/position: must be an array of 3 numbers"},
      {"initial_pitch",
       With(kScenario, "/initial_state", {{"theta_deg", 90}}),
       "/initial_state/theta_deg: must be finite and in"},
      {"nominal_factor_negative",
       With(kScenario, "/nominal_model", {{"factor", -1}}),
       "/nominal_model/factor: must be finite and > 0"},
      {"nominal_both",
       With(kScenario, "/nominal_model", {{"factor", 1.2}, {"vehicle", "../vehicles/paper.json"}}),
       "/nominal_model/vehicle: give either factor or vehicle, not both"},
      {"vehicle_missing_file",
       With(kScenario, "/vehicle", "nope/missing.json"),
       "/vehicle: cannot open the referenced file"},
      {"vehicle_inline_incomplete",
       With(kScenario, "/vehicle", {{"m11", 215}}),
       "/vehicle/m22: required field is missing"},
      {"vehicle_wrong_type", With(kScenario, "/vehicle", 3), "/vehicle: must be a vehicle object or the path"},
      // the real-vehicle parts: actuators, sensors, the extended model's mass matrix
      {"actuators_thrust_range",
       With(kScenario, "/actuators", {{"enabled", true}, {"thrust_min", 10}, {"thrust_max", 5}}),
       "/actuators/thrust_max: must be > thrust_min = 10"},
      {"actuators_fin_limit_zero",
       With(kScenario, "/actuators", {{"enabled", true}, {"fin_max_deg", 0}}),
       "/actuators/fin_max_deg: must be finite and in (0, 90)"},
      {"actuators_rate_limit_zero",
       With(kScenario, "/actuators", {{"enabled", true}, {"fin_rate_max_deg", 0}}),
       "/actuators/fin_rate_max_deg: must be finite and > 0"},
      {"actuators_negative_servo_lag",
       With(kScenario, "/actuators", {{"enabled", true}, {"fin_time_constant", -0.1}}),
       "/actuators/fin_time_constant: must be finite and >= 0"},
      {"actuators_negative_thrust_lag",
       With(kScenario, "/actuators", {{"enabled", true}, {"thrust_time_constant", -1}}),
       "/actuators/thrust_time_constant: must be finite and >= 0"},
      {"sensors_fractional_latency",
       With(kScenario, "/sensors", {{"enabled", true}, {"latency_steps", 1.5}}),
       "/sensors/latency_steps: must be an integer"},
      {"sensors_negative_sigma",
       With(kScenario, "/sensors", {{"enabled", true}, {"velocity", {{"sigma", -0.1}}}}),
       "/sensors/velocity/sigma: must be finite and >= 0"},
      {"sensors_negative_fix_period",
       With(kScenario, "/sensors", {{"enabled", true}, {"position_fix_period", -1}}),
       "/sensors/position_fix_period: must be finite and >= 0"},
      // waypoint missions and their metric windows
      {"mission_one_waypoint",
       With(kScenario, "/trajectory", Mission({{{"at", {0, 0, 5}}}})),
       "/trajectory/waypoints: a mission needs at least two waypoints"},
      {"mission_repeated_waypoint",
       With(kScenario, "/trajectory", Mission({{{"at", {0, 0, 5}}}, {{"at", {0, 0, 8}}}})),
       "/trajectory/waypoints/1/at: repeats waypoint 0 in north and east"},
      {"mission_turn_radius_does_not_fit",
       With(With(kScenario, "/trajectory", Mission(kSquare)), "/trajectory/turn_radius", 80),
       "/trajectory/waypoints/1/at: turn_radius 80 m does not fit"},
      {"mission_path_angle",
       With(kScenario, "/trajectory", Mission({{{"at", {0, 0, 5}}}, {{"at", {20, 0, 25}}}})),
       "/trajectory/waypoints/1/at: leg leg1 climbs or dives steeper than max_path_angle_deg = 20"},
      // numbers the geometry computes are shown to 6 significant digits, not 17
      {"mission_fillets_need_short_numbers",
       With(
           With(kScenario, "/trajectory", Mission({{{"at", {0, 0, 5}}}, {{"at", {70, 70, 5}}}, {{"at", {140, 0, 5}}}})),
           "/trajectory/turn_radius",
           80),
       "need 100.345 m of this leg (lower turn_radius or turn_transition, or move the waypoint) (got 98.9949 m from "
       "waypoint 0)"},
      {"mission_path_angle_short_number",
       With(kScenario, "/trajectory", Mission({{{"at", {0, 0, 5}}}, {{"at", {30, 10, 17}}}})),
       "(got 20.7804 deg path angle)"},
      {"segment_blend_longer_than_turn_short_number",
       With(kScenario,
            "/trajectory",
            {{"segments",
              {{{"type", "straight"}, {"duration", 10}},
               {{"type", "turn"}, {"radius", 7}, {"angle_deg", 50}, {"blend", 9}}}}}),
       "/trajectory/segments/1/blend: must be <= the segment duration 4.07243 (got 9)"},
      {"mission_leg_name_twice",
       With(kScenario,
            "/trajectory",
            Mission({{{"at", {0, 0, 5}}}, {{"at", {100, 0, 5}}, {"leg", "a"}}, {{"at", {200, 0, 5}}, {"leg", "a"}}})),
       "/trajectory/waypoints/2/leg: leg names must be unique"},
      {"mission_no_end",
       With(kScenario, "/trajectory", Without(Mission(kSquare), "/end")),
       "/trajectory/end: a waypoint mission must say how it ends: hold | loiter | stop"},
      {"mission_and_segments",
       With(kScenario, "/trajectory", With(Mission(kSquare), "/segments", {{{"type", "straight"}, {"duration", 10}}})),
       "/trajectory/segments: give either segments or a waypoint mission"},
      {"mission_survey_without_lines",
       With(kScenario, "/trajectory", {{"survey", {{"corner", {0, 0, 5}}}}, {"end", "hold"}}),
       "/trajectory/survey/lines: required field is missing"},
      {"segments_stop_end",
       With(kScenario, "/trajectory/end", "stop"),
       "/trajectory/end: segments end by continuing their last segment"},
      {"metrics_unknown_leg",
       With(With(kScenario, "/trajectory", Mission(kSquare)), "/metrics/track_legs", {"leg1", "north"}),
       "/metrics/track_legs/1: names no leg; the legs are: leg1, leg2, leg3, end"},
      {"metrics_track_window_reversed",
       With(kScenario, "/metrics/track_window", {10, 5}),
       "/metrics/track_window: window must satisfy lo < hi"},
      {"vehicle_mass_matrix_not_positive_definite",
       With(With(kScenario, "/vehicle", PaperVehicle()), "/vehicle/Yrdot", 500.0),
       "/vehicle/Yrdot: makes the sway-yaw block of the mass matrix not positive definite"},
  };
  for (const P& c : cases) {
    out->push_back({"scenario_" + std::string(c.name),
                    "run {D}/s.json --report {KEEP} --log {D}/log.csv",
                    {{"s.json", c.doc.dump()}},
                    c.expect,
                    "{D}/s.json"});
  }
  out->push_back({"scenario_malformed",
                  "run {D}/s.json --report {KEEP}",
                  {{"s.json", "{\"name\": "}},
                  "malformed JSON",
                  "{D}/s.json"});
  out->push_back({"scenario_duplicate_key",
                  "run {D}/s.json --report {KEEP}",
                  {{"s.json", R"({"name": "x", "sim": {"duration": 20, "duration": 30}})"}},
                  "/sim/duration: duplicate key",
                  "{D}/s.json"});
  out->push_back({"scenario_overflow",
                  "run {D}/s.json --report {KEEP}",
                  {{"s.json", R"({"name": "x", "sim": {"duration": 20, "max_error": -1e999}})"}},
                  "/sim/max_error: must be finite (the number overflows a double)",
                  "{D}/s.json"});
  out->push_back({"scenario_deep_nesting",
                  "run {D}/s.json --report {KEEP}",
                  {{"s.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/s.json"});
  out->push_back({"scenario_is_a_folder", "run {D} --report {KEEP}", {}, "is a folder", "{D}"});
  out->push_back({"scenario_missing", "run {D}/no_such.json --report {KEEP}", {}, "no such file", "{D}/no_such.json"});
  // a vehicle file referenced by a scenario
  json vehicle = json::parse(Slurp(Src("configs/vehicles/paper.json")));
  struct V {
    const char* name;
    json doc;
    const char* expect;
  };
  const V vehicles[] = {
      {"m22_below_m11", With(vehicle, "/m22", 100), "/m22: must be > m11"},
      {"weight_negative", With(vehicle, "/W", -1), "/W: must be finite and > 0"},
      {"unknown_field", With(vehicle, "/mass", 30), "/mass: unknown field"},
      {"missing_field", Without(vehicle, "/Xu"), "/Xu: required field is missing"},
      {"pitch_munk", With(vehicle, "/pitch_munk", "other"), "/pitch_munk: must be one of"},
  };
  for (const V& v : vehicles) {
    out->push_back({"vehicle_" + std::string(v.name),
                    "run {D}/s.json --report {KEEP}",
                    {{"s.json", With(kScenario, "/vehicle", "v.json").dump()}, {"v.json", v.doc.dump()}},
                    v.expect,
                    "{D}/v.json"});
  }
  out->push_back({"vehicle_deep_nesting",
                  "run {D}/s.json --report {KEEP}",
                  {{"s.json", With(kScenario, "/vehicle", "v.json").dump()}, {"v.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/v.json"});
}

void GainsCases(std::vector<BadInput>* out) {
  struct G {
    const char* name;
    const char* controller;
    const char* text;
    const char* expect;
  };
  const G cases[] = {
      {"gappc_vector_type", "gappc", R"({"controller": "gappc", "k2": [900, "a", 0.45]})", "/k2/1: must be a number"},
      {"gappc_vector_length",
       "gappc",
       R"({"controller": "gappc", "k1": [1, 1]})",
       "/k1: must be an array of 3 numbers"},
      {"gappc_rule", "gappc", R"({"controller": "gappc", "k0_rho1": 1})", "/k0_rho1: must be finite and > 1"},
      {"gappc_choice",
       "gappc",
       R"({"controller": "gappc", "virtual_vehicle": "two_step"})",
       "/virtual_vehicle: must be one of"},
      {"gappc_flag",
       "gappc",
       R"({"controller": "gappc", "event_trigger": 1})",
       "/event_trigger: must be true or false"},
      {"gappc_xi_eps", "gappc", R"({"controller": "gappc", "xi_eps": 1})", "/xi_eps: must be finite and in (0, 1)"},
      {"ppc_rho1_inf",
       "ppc",
       R"({"controller": "ppc", "rho1_inf": [0.1, 0, 0.1]})",
       "/rho1_inf/1: must be finite and > 0"},
      {"ppc_unknown_field", "ppc", R"({"controller": "ppc", "k_rho": [1, 1, 1]})", "/k_rho: unknown field"},
      {"dcarc_box", "dcarc", R"({"controller": "dcarc", "box_lo": 1.5})", "/box_lo: must be finite and in [0, 1]"},
      {"dcarc_regressor", "dcarc", R"({"controller": "dcarc", "regressor": "fancy"})", "/regressor: must be one of"},
      {"los_pid_negative", "los_pid", R"({"controller": "los_pid", "kp_psi": -3})", "/kp_psi: must be finite and >= 0"},
      {"los_pid_speed_order", "los_pid", R"({"controller": "los_pid", "u_min": 3})", "/u_min: must be < u_max"},
      {"wrong_controller",
       "gappc",
       R"({"controller": "ppc"})",
       "/controller: gains are for controller \"ppc\", not \"gappc\""},
      {"controller_missing", "gappc", R"({"k1": [1, 1, 1]})", "/controller: required field is missing"},
      {"not_an_object", "gappc", R"([1, 2])", "must be a JSON object"},
      {"malformed", "gappc", R"({"controller": "gappc",)", "malformed JSON"},
  };
  for (const G& c : cases) {
    out->push_back({"gains_" + std::string(c.name),
                    std::string("run table1 -q -c ") + c.controller + " -g {D}/g.json --report {KEEP}",
                    {{"g.json", c.text}},
                    c.expect,
                    "{D}/g.json"});
  }
  out->push_back({"gains_deep_nesting",
                  "run table1 -q -c gappc -g {D}/g.json --report {KEEP}",
                  {{"g.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/g.json"});
  out->push_back({"gains_names_no_controller",
                  "run table1 -q -g {D}/g.json --report {KEEP}",
                  {{"g.json", R"({"controller": "pid9"})"}},
                  "/controller: must be one of",
                  "{D}/g.json"});
  out->push_back({"gains_missing_file",
                  "run table1 -q -c ppc -g {D}/none.json --report {KEEP}",
                  {},
                  "cannot open",
                  "{D}/none.json"});
}

void SuiteCases(std::vector<BadInput>* out) {
  const json suite = json::parse(R"({"name": "s", "controllers": [{"name": "gappc"}, {"name": "ppc"}],
    "scenarios": [{"table": "t", "scenario": "short.json"}]})");
  struct S {
    const char* name;
    json doc;
    const char* expect;
  };
  const S cases[] = {
      {"unknown_controller", With(suite, "/controllers/1/name", "pid"), "/controllers/1/name: must be one of"},
      {"repeated_label",
       With(suite, "/controllers/1", {{"name", "gappc"}}),
       "/controllers/1/name: controller listed twice"},
      {"label_characters", With(suite, "/controllers/1/label", "a b"), "/controllers/1/label: must match"},
      {"no_controllers", With(suite, "/controllers", json::array()), "/controllers: must be a non-empty array"},
      {"scenarios_missing", Without(suite, "/scenarios"), "/scenarios: required field is missing"},
      {"table_name", With(suite, "/scenarios/0/table", ".."), "/scenarios/0/table: must match"},
      {"table_twice",
       With(suite, "/scenarios/1", {{"table", "t"}, {"scenario", "short.json"}}),
       "/scenarios/1/table: table name used twice"},
      {"scenario_missing_file",
       With(suite, "/scenarios/0/scenario", "nope.json"),
       "/scenarios/0/scenario: cannot open"},
      {"gains_missing_file", With(suite, "/controllers/0/gains", "nope.json"), "/controllers/0/gains: cannot open"},
      {"paper_unknown_label",
       With(suite, "/scenarios/0/paper", {{"dcarc", {{"e_l", 1}}}}),
       "/scenarios/0/paper/dcarc: must name a controller label"},
      {"paper_missing_metric",
       With(suite, "/scenarios/0/paper", {{"gappc", {{"e_l", 1}}}}),
       "/scenarios/0/paper/gappc/e_b: required field is missing"},
      {"improvement_metric",
       With(suite,
            "/scenarios/0/improvements",
            {{{"controller", "gappc"}, {"baseline", "ppc"}, {"metric", "speed"}, {"paper_percent", 1}}}),
       "/scenarios/0/improvements/0/metric: must be one of"},
      {"claim_among",
       With(suite,
            "/scenarios/0/claims",
            {{{"text", "c"}, {"controller", "gappc"}, {"metric", "e_l"}, {"rank", "lowest"}, {"among", {"ppc"}}}}),
       "/scenarios/0/claims/0/among: must include the claim's controller"},
      {"claim_rank",
       With(suite,
            "/scenarios/0/claims",
            {{{"text", "c"}, {"controller", "gappc"}, {"metric", "e_l"}, {"rank", "best"}, {"among", {"gappc"}}}}),
       "/scenarios/0/claims/0/rank: must be \"lowest\" or \"highest\""},
  };
  for (const S& c : cases) {
    out->push_back({"suite_" + std::string(c.name),
                    "compare {D}/suite.json -q --out {KEEPDIR}",
                    {{"suite.json", c.doc.dump()}, {"short.json", kScenario.dump()}},
                    c.expect,
                    "{D}/suite.json"});
  }
  out->push_back({"suite_deep_nesting",
                  "compare {D}/suite.json -q --out {KEEPDIR}",
                  {{"suite.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/suite.json"});
  out->push_back({"compare_out_is_a_file", "compare -q --out {KEEP}", {}, "--out: is a file, not a folder", ""});
  out->push_back(
      {"compare_jobs_negative", "compare -q --jobs -1 --out {KEEPDIR}", {}, "--jobs: must be an integer >= 0", ""});
}

// the test tuning job, with its references made absolute
json TuneJob() {
  const std::string dir = std::string(AUV_TEST_DATA) + "/tune/";
  json job = json::parse(Slurp(dir + "job.json"));
  job["gains"] = dir + job["gains"].get<std::string>();
  for (json& s : job["training"]["scenarios"]) s = dir + s.get<std::string>();
  job["validation"]["generated"]["base"] = dir + "short_b.json";
  return job;
}

void TuneCases(std::vector<BadInput>* out) {
  const json job = TuneJob();
  struct T {
    const char* name;
    json doc;
    const char* expect;
  };
  const T cases[] = {
      {"parameter_unknown",
       With(job, "/parameters/0/name", "k9"),
       "/parameters/0/name: is not a field of the gappc gains"},
      {"parameter_vector_without_index", With(job, "/parameters/0/name", "k1"), "/parameters/0/name: is a vector"},
      {"parameter_index_range", With(job, "/parameters/0/name", "k1[3]"), "/parameters/0/name: index out of range"},
      {"parameter_scalar_index", With(job, "/parameters/2/name", "u_v[0]"), "/parameters/2/name: is a scalar field"},
      {"parameter_twice", With(job, "/parameters/1/name", "k1[0]"), "/parameters/1/name: is listed twice"},
      {"parameter_not_numeric",
       With(job, "/parameters/2/name", "event_trigger"),
       "/parameters/2/name: is not a numeric field"},
      {"bounds_reversed", With(job, "/parameters/2/upper", 0.5), "/parameters/2/upper: must be greater than lower"},
      {"log_bound_zero", With(job, "/parameters/0/lower", 0), "/parameters/0/lower: must be > 0 on a log scale"},
      {"bound_missing", Without(job, "/parameters/0/lower"), "/parameters/0/lower: required field is missing"},
      {"corner_invalid", With(job, "/parameters/2/lower", -1.0), "/parameters: the gains at this corner"},
      {"no_parameters", With(job, "/parameters", json::array()), "/parameters: must be a non-empty array"},
      {"objective_unknown_metric",
       With(job, "/objective/terms", {{"speed", 1}}),
       "/objective/terms/speed: unknown metric"},
      {"objective_negative_weight",
       With(job, "/objective/terms", {{"e_l", -1}}),
       "/objective/terms/e_l: must be finite and >= 0"},
      {"objective_empty",
       With(job, "/objective/terms", json::object()),
       "/objective/terms: must be an object of names"},
      {"objective_aggregate", With(job, "/objective/aggregate", "median"), "/objective/aggregate: must be one of"},
      {"objective_cvar_alpha",
       With(job, "/objective/cvar_alpha", 1),
       "/objective/cvar_alpha: must be finite and in [0, 1)"},
      {"constraint_metric",
       With(job, "/constraints", {{{"metric", "x"}, {"max", 1}}}),
       "/constraints/0/metric: unknown metric"},
      {"constraint_max",
       With(job, "/constraints", {{{"metric", "e_l"}, {"max", 0}}}),
       "/constraints/0/max: must be finite and > 0"},
      {"never_diverge", With(job, "/never_diverge", "sometimes"), "/never_diverge: must be one of"},
      {"search_global", With(job, "/search/global", "GN_WRONG"), "/search/global: unknown global algorithm"},
      {"search_none",
       With(With(job, "/search/global", ""), "/search/local", ""),
       "/search/global: give a global or a local"},
      {"search_budget_zero",
       With(job, "/search/max_evaluations", 0),
       "/search/max_evaluations: must be an integer in [1, 10000000]"},
      {"search_budget_limit",
       With(job, "/search/max_evaluations", 20000000),
       "/search/max_evaluations: must be an integer in"},
      {"search_share", With(job, "/search/global_share", 0), "/search/global_share: must be finite and in (0, 1]"},
      {"search_starts", With(job, "/search/starts", 5000), "/search/starts: must be an integer in [1, 1000]"},
      {"search_unknown", With(job, "/search/max_evals", 10), "/search/max_evals: unknown field"},
      {"search_start_points",
       With(job, "/search/start_points", "sobol"),
       "/search/start_points: must be \"random\" or \"lds\""},
      {"search_abandon", With(job, "/search/abandon_after", -2), "/search/abandon_after: must be an integer in [-1, "},
      {"training_empty", With(job, "/training", json::object()), "/training: is an empty scenario set"},
      {"training_missing_file",
       With(job, "/training/scenarios/1", "nope.json"),
       "/training/scenarios/1: cannot be loaded"},
      {"generator_count_zero",
       With(job, "/validation/generated/count", 0),
       "/validation/generated/count: must be an integer in [1, 100000]"},
      {"generator_count_limit",
       With(job, "/validation/generated/count", 1000000),
       "/validation/generated/count: must be an integer in"},
      {"generator_range_reversed",
       With(job, "/validation/generated/current_speed", {0.6, 0.1}),
       "/validation/generated/current_speed: must be [lo, hi] with lo <= hi"},
      {"generator_both_nominals",
       With(With(job, "/validation/generated/nominal_factor", {1, 1.2}),
            "/validation/generated/nominal_vehicle",
            Src("configs/vehicles/paper.json")),
       "/validation/generated/nominal_factor: give either nominal_factor or nominal_vehicle"},
      {"generator_kind",
       With(job, "/validation/generated/current_kind", "tidal"),
       "/validation/generated/current_kind: must be one of"},
      {"checkpoint_every_zero",
       With(job, "/checkpoint_every", 0),
       "/checkpoint_every: must be an integer in [1, 1000000]"},
      {"name_with_slash", With(job, "/name", "a/b"), "/name: must be a non-empty file stem"},
      {"controller_unknown", With(job, "/controller", "pid9"), "/controller: must be one of"},
      {"reference_missing_file",
       With(job, "/references", {{{"label", "x"}, {"gains", "nope.json"}}}),
       "/references/0/gains: cannot be loaded"},
      {"start_gains_missing", With(job, "/gains", "nope.json"), "/gains: cannot be loaded"},
  };
  for (const T& c : cases) {
    out->push_back({"tune_" + std::string(c.name),
                    "tune {D}/job.json -q --out {KEEPDIR}",
                    {{"job.json", c.doc.dump()}},
                    c.expect,
                    "{D}/job.json"});
  }
  out->push_back({"tune_deep_nesting",
                  "tune {D}/job.json -q --out {KEEPDIR}",
                  {{"job.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/job.json"});
  out->push_back({"tune_out_is_a_file",
                  "tune {D}/job.json -q --out {KEEP}",
                  {{"job.json", job.dump()}},
                  "--out: is a file, not a folder",
                  ""});
  out->push_back({"tune_jobs_negative",
                  "tune {D}/job.json -q --jobs -2 --out {KEEPDIR}",
                  {{"job.json", job.dump()}},
                  "--jobs: must be an integer >= 0",
                  ""});
  out->push_back({"tune_stop_after_negative",
                  "tune {D}/job.json -q --stop-after -5 --out {KEEPDIR}",
                  {{"job.json", job.dump()}},
                  "--stop-after: must be an integer >= 0",
                  ""});
  out->push_back({"tune_resume_folder",
                  "tune {D}/job.json -q --resume {D} --out {KEEPDIR}",
                  {{"job.json", job.dump()}},
                  "--resume: is a folder",
                  ""});
}

void CheckpointCases(std::vector<BadInput>* out) {
  // a checkpoint of another job, and edited checkpoints of the right job (written by a test of its own,
  // here by hand: the job hash is checked first, so these cases reach the later checks only with the
  // right hash, which TuneCliTest covers; the field table is checked before either)
  const std::string job = TuneJob().dump();
  struct C {
    const char* name;
    const char* text;
    const char* expect;
  };
  const C cases[] = {
      {"version_old",
       R"({"checkpoint_version": 1, "job": "x", "job_hash": "0", "elapsed_s": 1, "evaluations": [],
        "evaluations_checksum": "0"})",
       "/checkpoint_version: must be an integer in [2, 2]"},
      {"type_error",
       R"({"checkpoint_version": 2, "job": "x", "job_hash": 7, "elapsed_s": 1, "evaluations": [],
        "evaluations_checksum": "0"})",
       "/job_hash: must be a string"},
      {"point_outside_box",
       R"({"checkpoint_version": 2, "job": "x", "job_hash": "0", "elapsed_s": 1,
        "evaluations": [{"x": [0.5, 1.5, 0.2], "objective": 1, "constraints": []}], "evaluations_checksum": "0"})",
       "/evaluations/0/x/1: must be finite and in [0, 1]"},
      {"missing_checksum",
       R"({"checkpoint_version": 2, "job": "x", "job_hash": "0", "elapsed_s": 1, "evaluations": []})",
       "/evaluations_checksum: required field is missing"},
      {"another_job",
       R"({"checkpoint_version": 2, "job": "x", "job_hash": "0", "elapsed_s": 1, "evaluations": [],
        "evaluations_checksum": "0"})",
       "/job_hash: belongs to another job"},
      {"not_json", "checkpoint", "malformed JSON"},
  };
  for (const C& c : cases) {
    out->push_back({"checkpoint_" + std::string(c.name),
                    "tune {D}/job.json -q --resume {D}/c.json --out {KEEPDIR}",
                    {{"job.json", job}, {"c.json", c.text}},
                    c.expect,
                    "{D}/c.json"});
  }
  out->push_back({"checkpoint_deep_nesting",
                  "tune {D}/job.json -q --resume {D}/c.json --out {KEEPDIR}",
                  {{"job.json", job}, {"c.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/c.json"});
}

void ExciteAndFitCases(std::vector<BadInput>* out) {
  struct E {
    const char* name;
    const char* text;
    const char* expect;
  };
  const E excite[] = {
      {"unknown_field", R"({"manoeuvre": {"length": 10}})", "/manoeuvre/length: unknown field"},
      {"tau_order", R"({"manoeuvre": {"tau1_min": 500, "tau1_max": 100}})", "/manoeuvre/tau1_max: must be >= tau1_min"},
      {"noise_negative", R"({"noise": {"velocity_sigma": -0.1}})", "/noise/velocity_sigma: must be finite and >= 0"},
      {"outlier_fraction",
       R"({"noise": {"outlier_fraction": 2}})",
       "/noise/outlier_fraction: must be finite and in [0, 1]"},
      {"seed_negative", R"({"noise": {"seed": -1}})", "/noise/seed: must be an integer in [0, 2147483647]"},
      {"duration_not_periods",
       R"({"manoeuvre": {"duration": 0.001}})",
       "/manoeuvre/duration: must be >= control_period"},
      {"top_level_unknown", R"({"steps": 3})", "/steps: unknown field"},
  };
  for (const E& c : excite) {
    out->push_back({"excite_" + std::string(c.name),
                    "excite table1 --config {D}/e.json --out {KEEP}",
                    {{"e.json", c.text}},
                    c.expect,
                    "{D}/e.json"});
  }
  out->push_back({"excite_deep_nesting",
                  "excite table1 --config {D}/e.json --out {KEEP}",
                  {{"e.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/e.json"});
  for (const auto& [name, flags, expect] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"duration_nan", "--duration nan", "--duration: must be finite and > 0"},
           {"duration_zero", "--duration 0", "--duration: must be finite and > 0"},
           {"duration_short", "--duration 0.001", "--duration: must be >= control_period"},
           {"seed_negative", "--seed -5", "--seed: must be an integer in [0, 2147483647]"},
           {"truth_is_out", "--truth {KEEP}", "--truth: is also the output of --out"},
           {"out_missing_folder", "--truth {D}/no/such/x.csv", "--truth: the output folder"}}) {
    out->push_back({"excite_flag_" + name, "excite table1 --out {KEEP} " + flags, {}, expect, ""});
  }
  const std::string log = "t,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2,tau3\n";
  std::string good = log;
  for (int k = 0; k < 400; ++k) good += std::to_string(0.01 * k) + ",0,0,0,0,0,1,0,0,0,0,300,0,0\n";
  const E fit[] = {
      {"window_zero", R"({"window_s": 0})", "/window_s: must be finite and > 0"},
      {"anchor", R"({"anchor": "fixed"})", "/anchor: must be one of"},
      {"fixed_unknown", R"({"fixed": ["m99"]})", "/fixed/0: must be one of"},
      {"fixed_m22_alone", R"({"fixed": ["m22"]})", "/fixed: m22 and m33 can be fixed only together with m11"},
      {"threads_zero", R"({"threads": 0})", "/threads: must be an integer in [1, 64]"},
      {"iterations_fraction", R"({"max_iterations": 2.5})", "/max_iterations: must be an integer"},
      {"model_unknown", R"({"model": "full"})", "/model: must be one of"},
      {"fixed_extended_term_of_paper_model", R"({"fixed": ["Yuv"]})", "fitted only with model \"extended\""},
      {"time_constant_zero",
       R"({"fit_actuators": true, "initial_time_constant_s": 0})",
       "/initial_time_constant_s: must be finite and > 0"},
  };
  for (const E& c : fit) {
    out->push_back({"fit_" + std::string(c.name),
                    "fit {D}/log.csv --config {D}/f.json --out {KEEP}",
                    {{"f.json", c.text}, {"log.csv", good}},
                    c.expect,
                    "{D}/f.json"});
  }
  // the log is the bad input: it lacks the commanded input the options ask to fit
  out->push_back({"fit_actuators_without_commands",
                  "fit {D}/log.csv --config {D}/f.json --out {KEEP}",
                  {{"f.json", R"({"fit_actuators": true})"}, {"log.csv", good}},
                  "fit_actuators needs the commanded input",
                  "{D}/log.csv"});
  out->push_back({"fit_config_deep_nesting",
                  "fit {D}/log.csv --config {D}/f.json --out {KEEP}",
                  {{"f.json", kDeep}, {"log.csv", good}},
                  "nesting deeper than 256",
                  "{D}/f.json"});
  const E logs[] = {
      {"duplicate_column", "t,x,x\n0,1,2\n", "line 1, column 3: duplicate column name"},
      {"missing_column", "t,x\n0,1\n0.01,1\n0.02,1\n", "required column is missing"},
      {"bad_cell", "t,x\n0,1\n0.01,abc\n", "line 3, column 2: every cell must be a number"},
      {"short_row", "t,x\n0,1\n0.01\n", "line 3: every row must have as many cells"},
      {"header_only", "t,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2,tau3\n", "too short to fit"},
      {"invisible_character", "t,x\t\n0,1\n", "a column name must not hold a tab"},
      {"empty", "", "a log needs a header row"},
      {"partial_commands",
       "t,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2,tau3,tau_cmd1\n0,0,0,0,0,0,1,0,0,0,0,300,0,0,300\n",
       "column tau_cmd2: the commanded input needs all three columns"},
  };
  for (const E& c : logs) {
    out->push_back(
        {"log_" + std::string(c.name), "fit {D}/bad.csv --out {KEEP}", {{"bad.csv", c.text}}, c.expect, "{D}/bad.csv"});
  }
  std::string uneven =
      log + "0,0,0,0,0,0,1,0,0,0,0,300,0,0\n0.01,0,0,0,0,0,1,0,0,0,0,300,0,0\n0.03,0,0,0,0,0,1,0,0,0,0,300,0,0\n";
  out->push_back({"log_uneven_time",
                  "fit {D}/bad.csv --out {KEEP}",
                  {{"bad.csv", uneven}},
                  "samples must be uniform",
                  "{D}/bad.csv"});
  for (const auto& [name, flags, expect] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"initial_factor_zero", "--initial-factor 0", "--initial-factor: must be finite and > 0"},
           {"threads_large", "--threads 99", "--threads: must be an integer in [1, 64]"},
           {"out_is_the_log", "--report {D}/log.csv", "--report: is also an input (a log)"},
           {"report_is_out", "--report {KEEP}", "--report: is also the output of --out"}}) {
    out->push_back({"fit_flag_" + name, "fit {D}/log.csv --out {KEEP} " + flags, {{"log.csv", good}}, expect, ""});
  }
}

void CheckAndPlotCases(std::vector<BadInput>* out) {
  const std::string base = Src("results/baselines/table1.json");
  const json report = json::parse(Slurp(base));
  struct K {
    const char* name;
    json doc;
    const char* expect;
  };
  const K cases[] = {
      {"schema_violation", With(report, "/runs/0/metrics/e_b", "small"), "/runs/0/metrics/e_b: must be of type"},
      {"version", With(report, "/schema_version", 2), "/schema_version: unknown schema version"},
      {"other_table", With(report, "/table", "table2"), "/table: must be the baseline's \"table1\""},
      {"run_twice",
       [&] {
         json r = report;
         r["runs"].push_back(r["runs"][0]);
         return r;
       }(),
       "/runs/4/label: a run of this table is listed twice"},
      {"negative_metric", With(report, "/runs/0/metrics/e_l", -1.0), "/runs/0/metrics/e_l: must be >= 0"},
  };
  for (const K& c : cases) {
    out->push_back({"check_" + std::string(c.name),
                    "check {D}/r.json --baseline " + base,
                    {{"r.json", c.doc.dump()}},
                    c.expect,
                    "{D}/r.json"});
  }
  out->push_back({"check_kind",
                  "check " + Src("results/identification/fit_clean.json") + " --baseline " + base,
                  {},
                  "/report: must be of the baseline's kind",
                  Src("results/identification/fit_clean.json")});
  out->push_back({"check_malformed",
                  "check {D}/r.json --baseline " + base,
                  {{"r.json", "{\"schema_version\": 1,"}},
                  "malformed JSON",
                  "{D}/r.json"});
  out->push_back({"check_deep_nesting",
                  "check {D}/r.json --baseline " + base,
                  {{"r.json", kDeep}},
                  "nesting deeper than 256",
                  "{D}/r.json"});
  struct T {
    const char* name;
    const char* text;
    const char* expect;
  };
  const T tolerances[] = {
      {"unknown_metric", R"({"metrics": {"e_lll": {"relative": 0.1}}})", "/metrics/e_lll: names no metric"},
      {"negative", R"({"default": {"relative": -1}})", "/default/relative: must be finite and >= 0"},
      {"unknown_field", R"({"defaults": {}})", "/defaults: unknown field"},
      {"version", R"({"schema_version": 3})", "/schema_version: must be an integer in [1, 1]"},
      {"deep_nesting", kDeep.c_str(), "nesting deeper than 256"},
  };
  for (const T& c : tolerances) {
    out->push_back({"tolerance_" + std::string(c.name),
                    "check " + base + " --baseline " + base + " --tolerance {D}/t.json",
                    {{"t.json", c.text}},
                    c.expect,
                    "{D}/t.json"});
  }
  out->push_back({"plot_bad_csv",
                  "plot {D}/bad.csv --out {KEEPDIR}",
                  {{"bad.csv", "t,x\n0,1\n0.01,abc\n"}},
                  "line 3, column 2: every cell must be a number",
                  "{D}/bad.csv"});
  out->push_back({"plot_missing_input", "plot {D}/none.csv --out {KEEPDIR}", {}, "cannot open", "{D}/none.csv"});
  out->push_back({"plot_unknown_column",
                  "plot {D}/log.csv --columns nosuch --out {D}/fig.png",
                  {{"log.csv", "t,x\n0,1\n0.01,2\n"}},
                  "nosuch",
                  "{D}/log.csv"});
  out->push_back({"plot_run_report",
                  "plot " + Src("tests/data/reports/tune_synthetic.json") + " {D}/r.json --out {KEEPDIR}",
                  {{"r.json", With(report, "/report", "run").dump()}},
                  "/",
                  "{D}/r.json"});
  out->push_back({"plot_out_is_a_file",
                  "plot " + Src("tests/data/reports/tune_synthetic.json") + " --out {KEEP}",
                  {},
                  "--out: is a file, not a folder",
                  ""});
}

// outputs that are not files to replace, outputs over inputs, explicitly empty values, options
// that would be silently ignored: refused before anything is read or written
void OutputAndFlagValueCases(std::vector<BadInput>* out) {
  // a symbolic link to nothing is neither replaced by a file nor followed to create one
  out->push_back({"run_report_dangling_symlink",
                  "run table1 --report {D}/r.json --log {KEEP}",
                  {{"r.json", "-> /nonexistent/x.json"}},
                  "--report: is a symbolic link to nothing",
                  ""});
  out->push_back({"run_log_looping_symlink",
                  "run table1 --log {D}/loop.csv --report {KEEP}",
                  {{"loop.csv", "-> loop.csv"}},
                  "--log: is a symbolic link to nothing",
                  ""});
  out->push_back({"excite_out_dangling_symlink",
                  "excite --out {D}/log.csv --truth {KEEP}",
                  {{"log.csv", "-> {D}/no/such/log.csv"}},
                  "--out: is a symbolic link to nothing",
                  ""});
  // an output over its own input
  out->push_back({"rescale_out_is_its_input",
                  "rescale {KEEP} --to table1 --out {KEEP}",
                  {},
                  "--out: is also an input (GAINS)",
                  ""});
  // a flag's case: {D}/log.csv is a small log
  auto flag = [out](const std::string& name, const std::string& args, const std::string& expect) {
    out->push_back({name, args, {{"log.csv", "t,x\n0,1\n0.01,2\n"}}, expect, ""});
  };
  // an explicitly empty value is not "not given": every command's outputs, and names (the inputs
  // do not exist: without the check nothing would run either, and the message would not name the flag)
  flag("run_report_empty", "run {D}/none.json --report '' --log {KEEP}", "--report: must not be empty");
  flag("run_log_empty", "run {D}/none.json --log '' --report {KEEP}", "--log: must not be empty");
  flag("run_plot_empty", "run {D}/none.json --plot '' --report {KEEP}", "--plot: must not be empty");
  flag("run_controller_empty", "run {D}/none.json -c '' --report {KEEP}", "--controller: must not be empty");
  flag("run_scenario_empty", "run '' --report {KEEP}", "scenario: must not be empty");
  flag("compare_out_empty", "compare {D}/none.json -q --out ''", "--out: must not be empty");
  flag("tune_out_empty", "tune {D}/none.json -q --out ''", "--out: must not be empty");
  flag("tune_checkpoint_empty",
       "tune {D}/none.json -q --checkpoint '' --out {KEEPDIR}",
       "--checkpoint: must not be empty");
  flag("tune_resume_empty", "tune {D}/none.json -q --resume '' --out {KEEPDIR}", "--resume: must not be empty");
  flag("fit_out_empty", "fit {D}/none.csv --out ''", "--out: must not be empty");
  flag("fit_report_empty", "fit {D}/none.csv --out {KEEP} --report ''", "--report: must not be empty");
  flag("excite_out_empty", "excite {D}/none.json --out '' --truth {KEEP}", "--out: must not be empty");
  flag("excite_truth_empty", "excite {D}/none.json --out {KEEP} --truth ''", "--truth: must not be empty");
  flag("rescale_out_empty", "rescale {D}/none.json --to table1 --out ''", "--out: must not be empty");
  flag("plot_out_empty", "plot {D}/none.csv --out ''", "--out: must not be empty");
  flag("plot_name_empty", "plot {D}/none.csv --out {KEEPDIR} --name ''", "--name: must not be empty");
  flag("check_tolerance_empty",
       "check {D}/none.json --baseline {D}/none.json --tolerance ''",
       "--tolerance: must not be empty");
  flag("bench_out_empty", "bench --bench-exe {D}/none --out ''", "--out: must not be empty");
  flag("campaign_out_empty", "campaign {D}/none.json --out ''", "--out: must not be empty");
  flag("evaluate_report_empty",
       "evaluate {D}/none.json --job {D}/none.json --report '' --md {KEEP}",
       "--report: must not be empty");
  flag("evaluate_md_empty",
       "evaluate {D}/none.json --job {D}/none.json --md '' --report {KEEP}",
       "--md: must not be empty");
  flag("evaluate_rows_empty",
       "evaluate {D}/none.json --scenarios {D}/none.json --rows '' --report {KEEP}",
       "--rows: must not be empty");
  // plot: an image name is never made a folder; the stem names files inside --out
  flag("plot_out_pdf", "plot {D}/log.csv --out {D}/x.pdf", "--out: names a file plot cannot draw");
  flag("plot_out_pdf_figure_set",
       "plot {D}/log.csv {D}/log.csv --out {D}/x.PDF",
       "--out: names a file plot cannot draw");
  flag("plot_name_escapes_out",
       "plot {D}/log.csv {D}/log.csv --out {KEEPDIR} --name ../x",
       "--name: must be a non-empty file stem without slashes");
  // values that would be taken for "not given", and options without effect in the mode chosen
  flag("excite_seed_minus_one",
       "excite {D}/none.json --out {KEEP} --seed -1",
       "--seed: must be an integer in [0, 2147483647]");
  flag("campaign_jobs_negative", "campaign {D}/none.json --jobs -1 --out {KEEPDIR}", "--jobs: must be an integer >= 0");
  flag("tune_score_with_resume",
       "tune {D}/none.json --score --resume {KEEP} < /dev/null",
       "--resume: has no effect with --score");
  flag("tune_score_with_out",
       "tune {D}/none.json --score --out {KEEPDIR} < /dev/null",
       "--out: has no effect with --score");
  flag("tune_score_with_stop_after",
       "tune {D}/none.json --score --stop-after 3 < /dev/null",
       "--stop-after: has no effect with --score");
  // a number beyond a double, in a gains file and on the standard input of `tune --score`: the
  // reader's rule, never the JSON library's exception text (already so; kept so)
  out->push_back({"gains_number_overflows",
                  "run table1 -g {D}/g.json --report {KEEP}",
                  {{"g.json", R"({"controller": "gappc", "k0_rho1": 1e999})"}},
                  "/k0_rho1: must be finite (the number overflows a double) (got 1e999)",
                  "{D}/g.json"});
  out->push_back({"tune_score_stdin_number_overflows",
                  "tune {D}/job.json --score < {D}/values.txt",
                  {{"job.json", TuneJob().dump()}, {"values.txt", "[1e999, 1, 1]\n"}},
                  "/0: must be finite (the number overflows a double) (got 1e999)",
                  "stdin line 1"});
}

void FlagCases(std::vector<BadInput>* out) {
  for (const auto& [name, args, expect] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"run_log_every_zero", "run table1 --log-every 0 --report {KEEP}", "--log-every: must be an integer >= 1"},
           {"run_log_every_text", "run table1 --log-every abc --report {KEEP}", "--log-every"},
           {"run_controller_unknown", "run table1 -c nosuch --report {KEEP}", "--controller: must be one of"},
           {"run_report_missing_folder",
            "run table1 --report {D}/no/such/r.json --log {KEEP}",
            "--report: the output folder"},
           {"run_report_is_a_folder", "run table1 --report {D} --log {KEEP}", "--report: is a folder"},
           {"run_same_output_twice",
            "run table1 --log {KEEP} --report {KEEP}",
            "--report: is also the output of --log"},
           {"run_plot_extension",
            "run table1 --plot {D}/fig.txt --report {KEEP}",
            "--plot: must name a .png or .svg file"},
           {"run_unknown_flag", "run table1 --frobnicate --report {KEEP}", "--frobnicate"},
           {"unknown_subcommand", "frobnicate {KEEP}", "unknown subcommand \"frobnicate\""},
           {"bench_repetitions_zero",
            "bench --repetitions 0 --out {KEEPDIR}",
            "--repetitions: must be an integer >= 1"},
           {"bench_min_time_nan", "bench --min-time nan --out {KEEPDIR}", "--min-time: must be finite and >= 0"},
           {"bench_missing_program", "bench --bench-exe {D}/none --out {KEEPDIR}", "--bench-exe"}}) {
    out->push_back({name, args, {}, expect, ""});
  }
}

std::vector<BadInput> Cases() {
  std::vector<BadInput> out;
  ScenarioCases(&out);
  GainsCases(&out);
  SuiteCases(&out);
  TuneCases(&out);
  CheckpointCases(&out);
  ExciteAndFitCases(&out);
  CheckAndPlotCases(&out);
  FlagCases(&out);
  OutputAndFlagValueCases(&out);
  return out;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsTwoWithOneLineNamingTheInputAndTouchesNoOutput) {
  const BadInput& c = GetParam();
  const std::string dir = auv::test::TestDir();
  for (const auto& [name, text] : c.files) {
    if (text.rfind("-> ", 0) == 0) {
      fs::create_symlink(Substitute(text.substr(3), dir), dir + "/" + name);
    } else {
      std::ofstream(dir + "/" + name) << text;
    }
  }
  std::ofstream(dir + "/keep.out") << "previous output";
  fs::create_directories(dir + "/keepdir");
  std::ofstream(dir + "/keepdir/previous.txt") << "previous";
  const Result r = RunAuvtune(Substitute(c.args, dir));
  EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find(Substitute(c.expect, dir)), std::string::npos) << r.out;
  if (!c.file.empty()) {
    EXPECT_NE(r.out.find(Substitute(c.file, dir) + ": "), std::string::npos) << r.out;
  }
  EXPECT_EQ(Slurp(dir + "/keep.out"), "previous output");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir + "/keepdir"))
    entries += e.path().filename() == "previous.txt" ? 1 : 100;
  EXPECT_EQ(entries, 1) << "an output folder was written";
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
  for (const auto& [name, text] : c.files) {
    if (text.rfind("-> ", 0) == 0) {
      EXPECT_TRUE(fs::is_symlink(dir + "/" + name)) << name << " was replaced";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Battery,
                         BadInputTest,
                         ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BadInput>& p) { return p.param.name; });

TEST(BadInputBatteryTest, CoversEverySubcommandWithOverAHundredCases) {
  const std::vector<BadInput> cases = Cases();
  EXPECT_GE(cases.size(), 100u);
  for (const char* sub : {"run ",
                          "compare ",
                          "tune ",
                          "excite ",
                          "fit ",
                          "check ",
                          "plot ",
                          "bench ",
                          "rescale ",
                          "campaign ",
                          "evaluate "}) {
    int n = 0;
    for (const BadInput& c : cases) n += c.args.rfind(sub, 0) == 0 ? 1 : 0;
    EXPECT_GT(n, 0) << sub;
  }
}

}  // namespace
