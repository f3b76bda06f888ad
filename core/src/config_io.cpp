#include "auv/config_io.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "auv/io/field_io.hpp"
#include "auv/io/files.hpp"
#include "auv/log.hpp"
#include "embedded_configs.hpp"

namespace auv {
namespace {

using io::Json;
using io::JsonView;
using io::Location;
using io::ObjectReader;
namespace fs = std::filesystem;

constexpr const char* kEmbeddedPrefix = "embedded:configs/";

// ---------------------------------------------------------------- sources: disk or embedded

struct Source {
  std::string display;   // shown in messages
  std::string base_dir;  // folder for relative references (embedded ones keep the prefix)
  std::string text;

  Json Parse() const { return io::ParseJson(text, display); }
  Location Root() const { return {display, ""}; }
};

const char* FindEmbedded(const std::string& rel) {
  for (std::size_t i = 0; i < internal::kEmbeddedConfigCount; ++i) {
    if (rel == internal::kEmbeddedConfigs[i].path) return internal::kEmbeddedConfigs[i].content;
  }
  return nullptr;
}

bool IsEmbedded(const std::string& p) { return p.rfind(kEmbeddedPrefix, 0) == 0; }
std::string WithoutPrefix(const std::string& p) { return p.substr(std::string(kEmbeddedPrefix).size()); }

Source ReadDisk(const std::string& path) {
  return Source{path, fs::path(path).parent_path().string(), io::ReadTextFile(path, "the config file")};
}

Source ReadEmbedded(const std::string& rel_in) {
  const std::string rel = fs::path(rel_in).lexically_normal().generic_string();
  const char* text = FindEmbedded(rel);
  if (!text) throw ConfigError(kEmbeddedPrefix + rel, "", "", "no such embedded config");
  return Source{kEmbeddedPrefix + rel, kEmbeddedPrefix + fs::path(rel).parent_path().generic_string(), text};
}

// the path under which a reference of `base` is read: relative to its folder, in the same store
std::string ResolvedPath(const Source& base, const std::string& ref) {
  if (IsEmbedded(base.base_dir)) {
    return kEmbeddedPrefix + (fs::path(WithoutPrefix(base.base_dir)) / ref).lexically_normal().generic_string();
  }
  const fs::path p = fs::path(ref).is_absolute() ? fs::path(ref) : fs::path(base.base_dir) / ref;
  return p.lexically_normal().string();
}

// reads `ref` (found at `at` in `from`); a missing target is reported at the reference
Source ReadReference(const Source& from, const Location& at, const std::string& ref) {
  const std::string path = ResolvedPath(from, ref);
  if (IsEmbedded(path)) {
    if (!FindEmbedded(WithoutPrefix(path))) throw at.Error("\"" + ref + "\"", "no embedded config " + path);
    return ReadEmbedded(WithoutPrefix(path));
  }
  std::error_code ec;  // (a name too long for the file system is just a file that cannot be opened)
  if (!fs::is_regular_file(path, ec)) throw at.Error("\"" + ref + "\"", "cannot open the referenced file " + path);
  return ReadDisk(path);
}

// a file given on the command line: on disk, or (when no such file exists) an embedded config
Source ReadFileOrEmbedded(const std::string& path) {
  if (IsEmbedded(path)) return ReadEmbedded(WithoutPrefix(path));
  std::error_code ec;
  if (fs::exists(path, ec)) return ReadDisk(path);
  if (FindEmbedded(fs::path(path).lexically_normal().generic_string())) return ReadEmbedded(path);
  throw ConfigError(path, "", "", "cannot open file (no such file, and no embedded config of that name)");
}

// "name" or a path: disk first, then embedded (folder/name.json)
Source ReadNamed(const std::string& name_or_path, const std::string& folder) {
  std::error_code ec;
  if (fs::exists(name_or_path, ec)) return ReadDisk(name_or_path);
  const std::string rel = IsEmbedded(name_or_path) ? WithoutPrefix(name_or_path) : name_or_path;
  if (FindEmbedded(rel)) return ReadEmbedded(rel);
  if (FindEmbedded(folder + "/" + rel + ".json")) return ReadEmbedded(folder + "/" + rel + ".json");
  std::string names;
  for (std::size_t i = 0; i < internal::kEmbeddedConfigCount; ++i) {
    const std::string p = internal::kEmbeddedConfigs[i].path;
    if (p.rfind(folder + "/", 0) == 0) names += (names.empty() ? "" : ", ") + fs::path(p).stem().string();
  }
  throw ConfigError(name_or_path,
                    "",
                    "",
                    "no such file, and no embedded " + folder + " entry of that name (embedded: " + names + ")");
}

// a name that becomes part of a file name
bool IsFileStem(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

// ---------------------------------------------------------------- scenario parts

VehicleParams ReadVehicleObject(JsonView obj, const Location& where) {
  VehicleParams p;
  ObjectReader r(obj, where, true);
  r.TakeString("name", "");
  r.TakeString("description", "");
  p.VisitFields(r);
  r.Finish();
  try {
    p.Validate();
  } catch (const ConfigError& e) {
    throw e.Within(where.file, where.path);
  }
  return p;
}

// a vehicle given inline (object) or as a path to a vehicle file (string)
VehicleParams ReadVehicleRef(JsonView v, const Source& src, const Location& at) {
  if (v.is_string()) {
    const Source ref = ReadReference(src, at, v.string());
    const Json j = ref.Parse();
    return ReadVehicleObject(j, ref.Root());
  }
  if (v.is_object()) return ReadVehicleObject(v, at);
  throw at.Error(v.Shown(), "must be a vehicle object or the path of a vehicle file");
}

// {"factor": f} or {"vehicle": inline vehicle or the path of a vehicle file, e.g. a fitted one}
NominalModel ReadNominalModel(JsonView v, const Source& src, const Location& at) {
  NominalModel nm;
  ObjectReader r(v, at);
  r.Field("factor", &nm.factor, Positive(), "-", "");
  if (const JsonView vv = r.Take("vehicle"); vv.exists()) {
    if (v.member("factor").exists()) throw r.Error("vehicle", vv.Shown(), "give either factor or vehicle, not both");
    nm.explicit_vehicle = true;
    nm.vehicle = ReadVehicleRef(vv, src, at.At("vehicle"));
  }
  r.Finish();
  return nm;
}

Scenario ParseScenarioSource(const Source& src) {
  const Json doc = src.Parse();
  Scenario sc;
  sc.source = src.display;
  ObjectReader r(doc, src.Root());
  sc.name = r.TakeString("name", "", Presence::kRequired);
  if (sc.name.empty()) throw r.Error("name", "\"\"", "must be a non-empty string");
  sc.description = r.TakeString("description", "");
  if (const JsonView v = r.Take("vehicle"); v.exists()) sc.vehicle = ReadVehicleRef(v, src, src.Root().At("vehicle"));
  if (const JsonView v = r.Take("nominal_model"); v.exists()) {
    sc.nominal = ReadNominalModel(v, src, src.Root().At("nominal_model"));
  }
  if (const JsonView v = r.Take("current"); v.exists()) io::ReadStruct(v, src.Root().At("current"), &sc.current);
  if (const JsonView v = r.Take("trajectory"); v.exists()) {
    // a waypoint mission replaces the paper's segments (giving both is an error of Validate)
    if (v.member("waypoints").exists() || v.member("survey").exists()) sc.trajectory.segments.clear();
    io::ReadStruct(v, src.Root().At("trajectory"), &sc.trajectory);
    try {
      Trajectory check(sc.trajectory);  // blends longer than their segment, and mission geometry, are found here
    } catch (const ConfigError& e) {
      throw e.Within(src.display, "/trajectory");
    }
  }
  if (const JsonView v = r.Take("initial_state"); v.exists()) {
    io::ReadStruct(v, src.Root().At("initial_state"), &sc.initial);
  }
  io::ReadStruct(r.Take("sim", Presence::kRequired), src.Root().At("sim"), &sc.sim);
  if (const JsonView v = r.Take("metrics"); v.exists()) io::ReadStruct(v, src.Root().At("metrics"), &sc.metrics);
  if (const JsonView v = r.Take("actuators"); v.exists()) {
    io::ReadStruct(v, src.Root().At("actuators"), &sc.actuators);
    try {
      sc.actuators.Validate();
    } catch (const ConfigError& e) {
      throw e.Within(src.display, "/actuators");
    }
  }
  if (const JsonView v = r.Take("sensors"); v.exists()) {
    io::ReadStruct(v, src.Root().At("sensors"), &sc.sensors);
    try {
      sc.sensors.Validate(sc.sim.control_period);
    } catch (const ConfigError& e) {
      throw e.Within(src.display, "/sensors");
    }
  }
  r.Finish();
  try {
    sc.Validate();
  } catch (const ConfigError& e) {
    throw e.Within(src.display, "");
  }
  return sc;
}

// ---------------------------------------------------------------- gains

std::unique_ptr<Gains> ReadGains(const ControllerType& type, const Source& src) {
  const Json doc = src.Parse();
  ObjectReader r(doc, src.Root());
  const std::string named = r.TakeString("controller", "", Presence::kRequired);
  if (named != type.name) {
    throw r.Error(
        "controller", "\"" + named + "\"", "gains are for controller \"" + named + "\", not \"" + type.name + "\"");
  }
  r.TakeString("description", "");
  std::unique_ptr<Gains> gains = type.default_gains();
  gains->VisitFields(r);
  r.Finish();
  try {
    gains->Validate();
  } catch (const ConfigError& e) {
    throw e.Within(src.display, "");
  }
  return gains;
}

// ---------------------------------------------------------------- suites

// {"name", "label", "gains", "nominal_model"}: one controller entry of a suite
SuiteController ReadSuiteController(JsonView v, const Source& src, const Location& at) {
  ObjectReader r(v, at);
  SuiteController c;
  c.name = r.TakeString("name", "", Presence::kRequired);
  FindControllerType(c.name, at.path + "/name");  // the message names the suite below
  c.label = r.TakeString("label", c.name);
  if (!IsFileStem(c.label)) {
    throw r.Error("label", "\"" + c.label + "\"", "must match [A-Za-z0-9_-]+ (it names the figure files)");
  }
  const std::string gains = r.TakeString("gains", "");
  if (!gains.empty()) {
    ReadReference(src, at.At("gains"), gains);  // exists, or fails here naming the suite
    c.gains_path = ResolvedPath(src, gains);
  }
  if (const JsonView nm = r.Take("nominal_model"); nm.exists()) {
    c.has_nominal = true;
    c.nominal = ReadNominalModel(nm, src, at.At("nominal_model"));
  }
  r.Finish();
  return c;
}

// the published values of one table: {label: {metric: value}} for the paper's metrics
void ReadPaperValues(JsonView v, const Suite& suite, const Location& at, SuiteScenario* s);
// the improvements and rank claims of one table
void ReadClaims(ObjectReader* r, const Suite& suite, SuiteScenario* s);

const SuiteController* FindLabel(const Suite& suite, const std::string& label) {
  for (const SuiteController& c : suite.controllers) {
    if (c.label == label) return &c;
  }
  return nullptr;
}

void CheckLabel(const Suite& suite, const Location& at, const std::string& label) {
  if (!FindLabel(suite, label)) throw at.Error("\"" + label + "\"", "must name a controller label of this suite");
}

void CheckPaperMetric(const Location& at, const std::string& m) {
  const MetricInfo* info = FindMetric(m);
  if (!info || !info->paper) throw at.Error("\"" + m + "\"", "must be one of " + MetricNames(true));
}

void ReadPaperValues(JsonView v, const Suite& suite, const Location& at, SuiteScenario* s) {
  ObjectReader pr(v, at);
  for (const auto& [label, row_json] : v.members()) {
    pr.Take(label.c_str());
    CheckLabel(suite, at.At(label), label);
    ObjectReader rr(row_json, at.At(label), true);
    PaperRow row;
    for (const MetricInfo& m : MetricTable()) {
      if (m.paper) rr.Field(m.name, &row[m.name], NonNegative(), m.unit, m.doc);
    }
    rr.Finish();
    s->paper[label] = row;
  }
}

void ReadClaims(ObjectReader* r, const Suite& suite, SuiteScenario* s) {
  if (const JsonView imps = r->Take("improvements"); imps.exists()) {
    if (!imps.is_array()) throw r->Error("improvements", imps.Shown(), "must be an array");
    for (std::size_t k = 0; k < imps.size(); ++k) {
      const Location at = r->where().At("improvements").At(k);
      ObjectReader ir(imps[k], at, true);
      ImprovementClaim c;
      c.controller = ir.TakeString("controller", "");
      c.baseline = ir.TakeString("baseline", "");
      c.metric = ir.TakeString("metric", "");
      CheckLabel(suite, at.At("controller"), c.controller);
      CheckLabel(suite, at.At("baseline"), c.baseline);
      CheckPaperMetric(at.At("metric"), c.metric);
      ir.Field("paper_percent", &c.paper_percent, AnyFinite(), "%", "");
      ir.Finish();
      s->improvements.push_back(c);
    }
  }
  if (const JsonView cl = r->Take("claims"); cl.exists()) {
    if (!cl.is_array()) throw r->Error("claims", cl.Shown(), "must be an array");
    for (std::size_t k = 0; k < cl.size(); ++k) {
      const Location at = r->where().At("claims").At(k);
      ObjectReader ir(cl[k], at, true);
      RankClaim c;
      c.text = ir.TakeString("text", "");
      c.controller = ir.TakeString("controller", "");
      c.metric = ir.TakeString("metric", "");
      CheckPaperMetric(at.At("metric"), c.metric);
      const std::string rank = ir.TakeString("rank", "");
      if (rank != "lowest" && rank != "highest")
        throw ir.Error("rank", "\"" + rank + "\"", "must be \"lowest\" or \"highest\"");
      c.highest = rank == "highest";
      ir.Texts("among", &c.among, "");
      CheckLabel(suite, at.At("controller"), c.controller);
      for (const std::string& n : c.among) CheckLabel(suite, at.At("among"), n);
      if (std::find(c.among.begin(), c.among.end(), c.controller) == c.among.end()) {
        throw ir.Error("among", cl[k].member("among").Shown(), "must include the claim's controller");
      }
      ir.Finish();
      s->claims.push_back(c);
    }
  }
}

SuiteScenario ReadSuiteScenario(JsonView v, const Source& src, const Suite& suite, const Location& at) {
  ObjectReader r(v, at);
  SuiteScenario s;
  s.table = r.TakeString("table", "", Presence::kRequired);
  if (!IsFileStem(s.table))
    throw r.Error("table", "\"" + s.table + "\"", "must match [A-Za-z0-9_-]+ (it names the output files)");
  for (const SuiteScenario& prev : suite.scenarios) {
    if (prev.table == s.table) throw r.Error("table", "\"" + s.table + "\"", "table name used twice in the suite");
  }
  s.title = r.TakeString("title", s.table);
  s.scenario =
      ParseScenarioSource(ReadReference(src, at.At("scenario"), r.TakeString("scenario", "", Presence::kRequired)));
  if (const JsonView p = r.Take("paper"); p.exists()) ReadPaperValues(p, suite, at.At("paper"), &s);
  ReadClaims(&r, suite, &s);
  r.Finish();
  return s;
}

Suite ParseSuiteSource(const Source& src) {
  const Json doc = src.Parse();
  Suite suite;
  suite.source = src.display;
  ObjectReader r(doc, src.Root());
  suite.name = r.TakeString("name", "", Presence::kRequired);
  suite.description = r.TakeString("description", "");
  const JsonView cs = r.Take("controllers", Presence::kRequired);
  if (!cs.is_array() || cs.size() == 0) throw r.Error("controllers", cs.Shown(), "must be a non-empty array");
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Location at = src.Root().At("controllers").At(i);
    SuiteController c;
    try {
      c = ReadSuiteController(cs[i], src, at);
    } catch (const ConfigError& e) {
      throw e.file().empty() ? e.Within(src.display, "") : e;
    }
    if (FindLabel(suite, c.label)) {
      throw at.At(c.label == c.name ? "name" : "label")
          .Error("\"" + c.label + "\"", "controller listed twice in the suite (give each entry its own label)");
    }
    suite.controllers.push_back(c);
  }
  const JsonView ss = r.Take("scenarios", Presence::kRequired);
  if (!ss.is_array() || ss.size() == 0) throw r.Error("scenarios", ss.Shown(), "must be a non-empty array");
  for (std::size_t i = 0; i < ss.size(); ++i) {
    suite.scenarios.push_back(ReadSuiteScenario(ss[i], src, suite, src.Root().At("scenarios").At(i)));
  }
  r.Finish();
  // every gains file is read and validated now, before any run or output
  for (const SuiteController& c : suite.controllers)
    MakeController(c.name, c.gains_path, suite.scenarios.front().scenario);
  return suite;
}

}  // namespace

// ---------------------------------------------------------------- public API

Scenario LoadScenario(const std::string& name_or_path) {
  return ParseScenarioSource(ReadNamed(name_or_path, "scenarios"));
}

Scenario ParseScenario(const std::string& text, const std::string& display_name, const std::string& base_dir) {
  return ParseScenarioSource(Source{display_name, base_dir, text});
}

VehicleParams LoadVehicle(const std::string& path) {
  const Source src = ReadFileOrEmbedded(path);
  const Json doc = src.Parse();
  return ReadVehicleObject(doc, src.Root());
}

Suite LoadSuite(const std::string& name_or_path) { return ParseSuiteSource(ReadNamed(name_or_path, "suites")); }

Suite ParseSuite(const std::string& text, const std::string& display_name, const std::string& base_dir) {
  return ParseSuiteSource(Source{display_name, base_dir, text});
}

VehicleParams ParseVehicle(const std::string& text, const std::string& display_name) {
  const Source src{display_name, ".", text};
  const Json doc = src.Parse();
  return ReadVehicleObject(doc, src.Root());
}

std::unique_ptr<Gains> ParseGains(const ControllerType& type,
                                  const std::string& text,
                                  const std::string& display_name) {
  return ReadGains(type, Source{display_name, ".", text});
}

std::vector<std::string> EmbeddedScenarioNames() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < internal::kEmbeddedConfigCount; ++i) {
    const std::string p = internal::kEmbeddedConfigs[i].path;
    if (p.rfind("scenarios/", 0) == 0) names.push_back(fs::path(p).stem().string());
  }
  return names;
}

std::string EmbeddedConfig(const std::string& relative_path) {
  const char* t = FindEmbedded(relative_path);
  return t ? std::string(t) : std::string();
}

std::string ReadConfigText(const std::string& path) { return ReadFileOrEmbedded(path).text; }

std::unique_ptr<Gains> LoadGains(const ControllerType& type, const std::string& path, std::string* source) {
  if (path.empty()) {
    if (source) *source = "defaults";
    return type.default_gains();
  }
  const Source src = ReadFileOrEmbedded(path);
  if (source) *source = src.display;
  return ReadGains(type, src);
}

const ControllerType& ControllerOfGainsFile(const std::string& path) {
  const Source src = ReadFileOrEmbedded(path);
  const Json doc = src.Parse();
  if (!doc.view().is_object()) throw src.Root().Error(doc.view().Shown(), "must be a JSON object");
  const JsonView c = doc.member("controller");
  if (!c.exists()) throw src.Root().At("controller").Error("", "required field is missing");
  if (!c.is_string()) throw src.Root().At("controller").Error(c.Shown(), "must be a string");
  try {
    return FindControllerType(c.string(), "/controller");
  } catch (const ConfigError& e) {
    throw e.Within(src.display, "");
  }
}

ControllerContext ContextOf(const Scenario& scenario) {
  ControllerContext c;
  c.period = scenario.sim.control_period;
  c.nominal = scenario.nominal.Resolve(scenario.vehicle);
  return c;
}

ControllerInstance MakeController(const ControllerType& type,
                                  std::shared_ptr<const Gains> gains,
                                  const Scenario& scenario,
                                  const std::string& gains_source) {
  ControllerInstance out;
  out.type = &type;
  out.controller = type.make(*gains, ContextOf(scenario));
  out.gains = std::move(gains);
  out.gains_source = gains_source.empty() ? "defaults" : gains_source;
  return out;
}

ControllerInstance MakeController(const std::string& name, const std::string& gains_path, const Scenario& scenario) {
  const ControllerType& type = FindControllerType(name, "--controller");
  std::string source;
  std::shared_ptr<const Gains> gains = LoadGains(type, gains_path, &source);
  return MakeController(type, std::move(gains), scenario, source);
}

Json GainsJson(const ControllerType& type, const Gains& gains) {
  std::unique_ptr<Gains> copy = gains.Clone();
  Json j = Json::Object();
  io::WriteFields([&copy](FieldVisitor& v) { copy->VisitFields(v); }, j.ref());
  j["controller"] = Json(type.name);
  return j;
}

Json ScenarioJson(const Scenario& sc) {
  Json j = Json::Object();
  j["name"] = Json(sc.name);
  j["description"] = Json(sc.description);
  j["source"] = Json(sc.source);
  j["vehicle"] = io::ToJson(sc.vehicle);
  j["nominal_model"] = sc.nominal.explicit_vehicle ? Json::Object({{"vehicle", io::ToJson(sc.nominal.vehicle)}})
                                                   : Json::Object({{"factor", Json(sc.nominal.factor)}});
  j["current"] = io::ToJson(sc.current);
  j["trajectory"] = io::ToJson(sc.trajectory);
  j["initial_state"] = io::ToJson(sc.initial);
  j["sim"] = io::ToJson(sc.sim);
  if (sc.actuators.enabled) j["actuators"] = io::ToJson(sc.actuators);
  if (sc.sensors.enabled) j["sensors"] = io::ToJson(sc.sensors);
  j["metrics"] = io::ToJson(sc.metrics);
  return j;
}

Json MetricsJson(const Metrics& m) {
  Json j = Json::Object();
  for (const MetricInfo& info : MetricTable()) j[info.name] = Json(info.Of(m));
  j["samples"] = Json(m.samples);
  return j;
}

Json VehicleJson(const VehicleParams& p, const std::string& name, const std::string& description) {
  Json j = io::ToJson(p);
  j["name"] = Json(name);
  j["description"] = Json(description);
  return j;
}

std::string FieldReferenceMarkdown() {
  std::string out;
  out += io::FieldDocs("Vehicle (`vehicle`, files in `configs/vehicles/`)",
                       "The paper's fields (`m11` to `pitch_munk`) are required in a vehicle file or inline vehicle "
                       "object; the terms of a real torpedo (`Yrdot` to `xB`, signed derivatives in Prestero's "
                       "convention) are optional and 0 when absent; `name` and `description` (strings) are optional.",
                       VehicleParams{});
  out += io::FieldDocs("Current (`current`)", "All fields optional.", CurrentParams{});
  out += io::FieldDocs("Trajectory (`trajectory`)", "All fields optional.", TrajectoryParams::Paper());
  out += io::FieldDocs("Initial state (`initial_state`)", "All fields optional.", InitialState{});
  out += io::FieldDocs("Run settings (`sim`)", "`duration` is required.", SimConfig{});
  out += io::FieldDocs("Actuators (`actuators`)",
                       "Optional; off unless `enabled`. Defaults are REMUS 100 values (configs/vehicles/README.md).",
                       ActuatorParams{});
  out += io::FieldDocs("Sensors (`sensors`)", "Optional; off unless `enabled`.", SensorParams{});
  out += io::FieldDocs(
      "Metric windows (`metrics`)", "All fields optional. Windows must lie inside the run.", MetricsConfig{});
  for (const ControllerType& t : ControllerTypes()) {
    std::unique_ptr<Gains> g = t.default_gains();
    out += io::FieldDocsOf(t.display_name + " gains (`controller`: `" + t.name + "`)",
                           t.gains_doc + " Built-in values: `configs/" + t.default_gains_file + "`.",
                           [&g](FieldVisitor& v) { g->VisitFields(v); });
  }
  out +=
      "### Metrics (reports, tuning objectives and constraints, `check`)\n\n"
      "All lower-is-better. *Paper*: one of the five indices of the paper's Tables 1 and 2.\n\n"
      "| metric | unit | paper | meaning |\n|---|---|---|---|\n";
  for (const MetricInfo& m : MetricTable()) {
    out += "| `" + std::string(m.name) + "` | " + m.unit + " | " + (m.paper ? "yes" : "") + " | " + m.doc + " |\n";
  }
  out +=
      "\n### Log columns (`run --log`, CSV)\n\n"
      "One row per control step (or every `--log-every` steps, the last always); these columns first, then the "
      "controller's internal signals.\n\n| column | unit | meaning |\n|---|---|---|\n";
  for (const LogColumnInfo& c : LogColumnTable()) {
    out += "| `" + std::string(c.name) + "` | " + c.unit + " | " + c.doc + " |\n";
  }
  return out + "\n";
}

}  // namespace auv
