#include "auv/config_io.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <set>

#include "auv/io/field_io.hpp"
#include "auv/io/files.hpp"
#include "auv/log.hpp"
#include "auv/scenario_file.hpp"
#include "auv/suite_file.hpp"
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

// the files that ObjectOrFile fields name, relative to the file being read (on disk or embedded)
class ConfigFiles final : public io::FileResolver {
 public:
  explicit ConfigFiles(Source from) : from_(std::move(from)) {}
  File Open(const std::string& ref, const Location& at) const override {
    Source s = ReadReference(from_, at, ref);
    File f;
    f.doc = s.Parse();
    f.root = s.Root();
    f.files = std::make_shared<ConfigFiles>(std::move(s));
    return f;
  }

 private:
  Source from_;
};

// a vehicle file's document (every field of the vehicle table, optional name and description)
VehicleFile ReadVehicleFile(JsonView obj, const Location& where) {
  VehicleFile f;
  io::ReadStruct(obj, where, &f, true);
  return f;
}

// the nominal model read at `at` of `src` (`v` is {"factor": f} or {"vehicle": object or path})
NominalModel NominalOf(const NominalModelFile& file, JsonView v, const Location& at) {
  NominalModel nm;
  nm.factor = file.factor;
  if (const JsonView vv = v.member("vehicle"); vv.exists()) {
    if (v.member("factor").exists())
      throw at.At("vehicle").Error(vv.Shown(), "give either factor or vehicle, not both");
    nm.explicit_vehicle = true;
    nm.vehicle = file.vehicle.params;
  }
  return nm;
}

// the one rule between the nominal model's fields, checked before either is read
void CheckNominal(JsonView v, const Location& at) {
  if (v.member("vehicle").exists() && v.member("factor").exists()) {
    throw at.At("vehicle").Error(v.member("vehicle").Shown(), "give either factor or vehicle, not both");
  }
}

// a part's own rules (Validate), located at its path
template <class F>
void Located(const Source& src, const char* path, F&& validate) {
  try {
    validate();
  } catch (const ConfigError& e) {
    throw e.Within(src.display, path);
  }
}

Scenario ParseScenarioSource(const Source& src) {
  const Json doc = src.Parse();
  ScenarioFile file;
  // a waypoint mission replaces the paper's segments (giving both is an error of Validate)
  const JsonView trajectory = doc.view().member("trajectory");
  if (trajectory.member("waypoints").exists() || trajectory.member("survey").exists()) {
    file.trajectory.segments.clear();
  }
  CheckNominal(doc.view().member("nominal_model"), src.Root().At("nominal_model"));
  const ConfigFiles files(src);
  ObjectReader r(doc, src.Root());
  r.SetFiles(&files);
  file.VisitFields(r);
  r.Finish();
  if (file.name.empty()) throw src.Root().At("name").Error("\"\"", "must be a non-empty string");

  Scenario sc;
  sc.source = src.display;
  sc.name = file.name;
  sc.description = file.description;
  sc.vehicle = file.vehicle.params;
  sc.nominal = NominalOf(file.nominal_model, doc.view().member("nominal_model"), src.Root().At("nominal_model"));
  sc.current = file.current;
  sc.trajectory = file.trajectory;
  sc.initial = file.initial_state;
  sc.sim = file.sim;
  sc.metrics = file.metrics;
  sc.actuators = file.actuators;
  sc.sensors = file.sensors;
  // each part's own rules, where it was read; then the rules that join them
  Located(src, "/current", [&] { sc.current.Validate(); });
  Located(src, "/trajectory", [&] {
    sc.trajectory.Validate();
    Trajectory check(sc.trajectory);  // blends longer than their segment, and mission geometry, are found here
  });
  Located(src, "/sim", [&] { sc.sim.Validate(); });
  Located(src, "/metrics", [&] { sc.metrics.Validate(); });
  Located(src, "/actuators", [&] { sc.actuators.Validate(); });
  Located(src, "/sensors", [&] { sc.sensors.Validate(sc.sim.control_period); });
  Located(src, "", [&] { sc.Validate(); });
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

// one controller entry of a suite, resolved: the registry's controller, its label and gains file
SuiteController ResolveSuiteController(const SuiteControllerFile& f,
                                       JsonView v,
                                       const Source& src,
                                       const Location& at) {
  SuiteController c;
  c.name = f.name;
  try {
    FindControllerType(c.name, at.path + "/name");
  } catch (const ConfigError& e) {
    throw e.file().empty() ? e.Within(src.display, "") : e;  // the message names the suite
  }
  c.label = v.member("label").exists() ? f.label : c.name;
  if (!IsFileStem(c.label)) {
    throw at.At("label").Error("\"" + c.label + "\"", "must match [A-Za-z0-9_-]+ (it names the figure files)");
  }
  if (!f.gains.empty()) {
    ReadReference(src, at.At("gains"), f.gains);  // exists, or fails here naming the suite
    c.gains_path = ResolvedPath(src, f.gains);
  }
  if (const JsonView nm = v.member("nominal_model"); nm.exists()) {
    c.has_nominal = true;
    c.nominal = NominalOf(f.nominal_model, nm, at.At("nominal_model"));
  }
  return c;
}

// one table of a suite, resolved: its scenario read, its values and claims checked against the labels
SuiteScenario ResolveSuiteScenario(
    const SuiteScenarioFile& f, JsonView v, const Source& src, const Suite& suite, const Location& at) {
  SuiteScenario s;
  s.table = f.table;
  if (!IsFileStem(s.table)) {
    throw at.At("table").Error("\"" + s.table + "\"", "must match [A-Za-z0-9_-]+ (it names the output files)");
  }
  for (const SuiteScenario& prev : suite.scenarios) {
    if (prev.table == s.table) throw at.At("table").Error("\"" + s.table + "\"", "table name used twice in the suite");
  }
  s.title = v.member("title").exists() ? f.title : s.table;
  s.scenario = ParseScenarioSource(ReadReference(src, at.At("scenario"), f.scenario));
  for (const auto& [label, row] : f.paper) s.paper[label] = row.values;
  for (std::size_t k = 0; k < f.improvements.size(); ++k) {
    const Location ia = at.At("improvements").At(k);
    const ImprovementFile& i = f.improvements[k];
    CheckLabel(suite, ia.At("controller"), i.controller);
    CheckLabel(suite, ia.At("baseline"), i.baseline);
    CheckPaperMetric(ia.At("metric"), i.metric);
    s.improvements.push_back({i.controller, i.baseline, i.metric, i.paper_percent});
  }
  for (std::size_t k = 0; k < f.claims.size(); ++k) {
    const Location ca = at.At("claims").At(k);
    const ClaimFile& c = f.claims[k];
    CheckPaperMetric(ca.At("metric"), c.metric);
    if (c.rank != "lowest" && c.rank != "highest") {
      throw ca.At("rank").Error("\"" + c.rank + "\"", "must be \"lowest\" or \"highest\"");
    }
    CheckLabel(suite, ca.At("controller"), c.controller);
    for (const std::string& n : c.among) CheckLabel(suite, ca.At("among"), n);
    if (std::find(c.among.begin(), c.among.end(), c.controller) == c.among.end()) {
      throw ca.At("among").Error(v.member("claims")[k].member("among").Shown(), "must include the claim's controller");
    }
    RankClaim rc;
    rc.controller = c.controller;
    rc.metric = c.metric;
    rc.highest = c.rank == "highest";
    rc.among = c.among;
    rc.text = c.text;
    s.claims.push_back(rc);
  }
  return s;
}

// the labels of a suite's controllers, as its text gives them (for the checks made before reading)
std::vector<std::string> LabelsIn(JsonView doc) {
  std::vector<std::string> labels;
  const JsonView cs = doc.member("controllers");
  for (std::size_t i = 0; cs.is_array() && i < cs.size(); ++i) {
    const JsonView l = cs[i].member("label"), n = cs[i].member("name");
    if (l.is_string())
      labels.push_back(l.string());
    else if (n.is_string())
      labels.push_back(n.string());
  }
  return labels;
}

Suite ParseSuiteSource(const Source& src) {
  const Json doc = src.Parse();
  // a paper value of a label the suite does not have is reported before its values are read
  const std::vector<std::string> labels = LabelsIn(doc.view());
  const JsonView ss = doc.view().member("scenarios");
  for (std::size_t i = 0; ss.is_array() && i < ss.size(); ++i) {
    const JsonView paper = ss[i].member("paper");
    if (!paper.is_object()) continue;
    for (const auto& [label, row] : paper.members()) {
      if (std::find(labels.begin(), labels.end(), label) == labels.end()) {
        throw src.Root()
            .At("scenarios")
            .At(i)
            .At("paper")
            .At(label)
            .Error("\"" + label + "\"", "must name a controller label of this suite");
      }
    }
  }
  const JsonView cs = doc.view().member("controllers");
  for (std::size_t i = 0; cs.is_array() && i < cs.size(); ++i) {
    CheckNominal(cs[i].member("nominal_model"), src.Root().At("controllers").At(i).At("nominal_model"));
  }
  SuiteFile file;
  const ConfigFiles files(src);
  ObjectReader r(doc, src.Root());
  r.SetFiles(&files);
  file.VisitFields(r);
  r.Finish();

  Suite suite;
  suite.source = src.display;
  suite.name = file.name;
  suite.description = file.description;
  if (file.controllers.empty()) throw r.Error("controllers", "[]", "must be a non-empty array");
  for (std::size_t i = 0; i < file.controllers.size(); ++i) {
    const Location at = src.Root().At("controllers").At(i);
    const SuiteController c = ResolveSuiteController(file.controllers[i], doc.view().member("controllers")[i], src, at);
    if (FindLabel(suite, c.label)) {
      throw at.At(c.label == c.name ? "name" : "label")
          .Error("\"" + c.label + "\"", "controller listed twice in the suite (give each entry its own label)");
    }
    suite.controllers.push_back(c);
  }
  if (file.scenarios.empty()) throw r.Error("scenarios", "[]", "must be a non-empty array");
  for (std::size_t i = 0; i < file.scenarios.size(); ++i) {
    suite.scenarios.push_back(
        ResolveSuiteScenario(file.scenarios[i], ss[i], src, suite, src.Root().At("scenarios").At(i)));
  }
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
  return ReadVehicleFile(doc, src.Root()).params;
}

Suite LoadSuite(const std::string& name_or_path) { return ParseSuiteSource(ReadNamed(name_or_path, "suites")); }

Suite ParseSuite(const std::string& text, const std::string& display_name, const std::string& base_dir) {
  return ParseSuiteSource(Source{display_name, base_dir, text});
}

VehicleParams ParseVehicle(const std::string& text, const std::string& display_name) {
  const Source src{display_name, ".", text};
  const Json doc = src.Parse();
  return ReadVehicleFile(doc, src.Root()).params;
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
  std::set<std::string> documented;  // a nested table shared by scenarios and suites appears once
  out += io::FieldDocs(
      "Scenarios (`auvtune run SCENARIO`, `configs/scenarios/*.json`)",
      "`name` and `sim` are required; every other part is optional. A vehicle is an inline object or the path of a "
      "vehicle file, relative to the file that names it (`\"../vehicles/paper.json\"`); paths inside an embedded "
      "file resolve inside the embedded copy of `configs/`. A vehicle file holds every field of the vehicle table: "
      "the paper's (`m11` to `pitch_munk`) are required, the terms of a real torpedo (`Yrdot` to `xB`, signed "
      "derivatives in Prestero's convention) optional and 0 when absent; `name` and `description` are optional. "
      "`trajectory.segments` replaces the paper's segment list; each segment's curvature and vertical rate move "
      "from the previous segment's over its `blend` seconds with the smootherstep, so the reference is C2. "
      "Actuators default to REMUS 100 values (configs/vehicles/README.md).",
      ScenarioFile{},
      &documented);
  out += io::FieldDocs("Comparison suites (`auvtune compare SUITE`, `configs/suites/*.json`)",
                       "Every controller entry runs on every table's scenario. `paper`, `improvements` and `claims` "
                       "name entries by label; a label names a controller entry of this suite. An entry's "
                       "`nominal_model` replaces the scenario's for that entry only, so one suite can run the DCARC "
                       "on the 1.2x model and on a fitted vehicle file side by side (`suites/identification.json`).",
                       SuiteFile{},
                       &documented);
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
