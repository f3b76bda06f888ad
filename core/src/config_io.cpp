#include "auv/config_io.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "auv/dcarc.hpp"
#include "auv/los_pid.hpp"
#include "auv/prescribed_performance.hpp"
#include "embedded_configs.hpp"

namespace auv {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kEmbeddedPrefix = "embedded:configs/";

// ---------------------------------------------------------------- sources: disk or embedded

struct Source {
  std::string display;   // shown in messages
  std::string base_dir;  // folder for relative references (embedded ones keep the prefix)
  std::string text;
};

const char* FindEmbedded(const std::string& rel) {
  for (std::size_t i = 0; i < internal::kEmbeddedConfigCount; ++i) {
    if (rel == internal::kEmbeddedConfigs[i].path) return internal::kEmbeddedConfigs[i].content;
  }
  return nullptr;
}

bool IsEmbedded(const std::string& p) { return p.rfind(kEmbeddedPrefix, 0) == 0; }

Source ReadDisk(const std::string& path) {
  if (fs::is_directory(path)) throw ConfigError(path, "", "", "is a folder, not a config file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return Source{path, fs::path(path).parent_path().string(), ss.str()};
}

Source ReadEmbedded(const std::string& rel_in) {
  const std::string rel = fs::path(rel_in).lexically_normal().generic_string();
  const char* text = FindEmbedded(rel);
  if (!text) throw ConfigError(kEmbeddedPrefix + rel, "", "", "no such embedded config");
  return Source{kEmbeddedPrefix + rel, kEmbeddedPrefix + fs::path(rel).parent_path().generic_string(), text};
}

// resolves `ref` (found at `json_path` of `from`) against the folder of the referring file, in the
// same store; a missing target is reported at the reference
Source ReadReference(const Source& from, const std::string& json_path, const std::string& ref) {
  if (IsEmbedded(from.base_dir)) {
    const std::string dir = from.base_dir.substr(std::string(kEmbeddedPrefix).size());
    const std::string rel = (fs::path(dir) / ref).lexically_normal().generic_string();
    if (!FindEmbedded(rel)) {
      throw ConfigError(from.display, json_path, "\"" + ref + "\"", std::string("no embedded config ") + kEmbeddedPrefix + rel);
    }
    return ReadEmbedded(rel);
  }
  const fs::path p = (fs::path(ref).is_absolute() ? fs::path(ref) : fs::path(from.base_dir) / ref).lexically_normal();
  if (!fs::is_regular_file(p)) {
    throw ConfigError(from.display, json_path, "\"" + ref + "\"", "cannot open the referenced file " + p.string());
  }
  return ReadDisk(p.string());
}

// a file given on the command line: on disk, or (when no such file exists) an embedded config
Source ReadFileOrEmbedded(const std::string& path) {
  if (IsEmbedded(path)) return ReadEmbedded(path.substr(std::string(kEmbeddedPrefix).size()));
  if (fs::exists(path)) return ReadDisk(path);
  if (FindEmbedded(fs::path(path).lexically_normal().generic_string())) return ReadEmbedded(path);
  throw ConfigError(path, "", "", "cannot open file (no such file, and no embedded config of that name)");
}

// JSON path of the first string equal to `needle` in j ("" if none)
bool FindString(const json& j, const std::string& needle, std::string* path) {
  if (j.is_string()) return j.get<std::string>() == needle;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string sub;
      if (FindString(it.value(), needle, &sub)) {
        *path = "/" + it.key() + sub;
        return true;
      }
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      std::string sub;
      if (FindString(j[i], needle, &sub)) {
        *path = "/" + std::to_string(i) + sub;
        return true;
      }
    }
  }
  return false;
}

// the JSON path of the element the parser is on, and duplicate-key detection (nlohmann keeps the last)
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string file) : file_(std::move(file)) {}
  bool operator()(int, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        Element();
        frames_.push_back(Frame{event == E::object_start, {}, "", -1});
        break;
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) throw ConfigError(file_, Path(), "\"" + f.key + "\"", "duplicate key");
        break;
      }
      case E::value:
        Element();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
    long index;
  };
  void Element() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  std::string Path() const {
    std::string p;
    for (const Frame& f : frames_) p += "/" + (f.object ? f.key : std::to_string(f.index));
    return p;
  }
  std::string file_;
  std::vector<Frame> frames_;
};

json Parse(const Source& src) {
  try {
    return json::parse(src.text, DuplicateKeyCheck(src.display));
  } catch (const json::out_of_range& e) {
    // a number literal beyond the range of a double (e.g. 1e999): locate it by re-parsing with a marker
    const std::string what = e.what();
    const auto a = what.find('\''), b = what.rfind('\'');
    if (e.id == 406 && a != std::string::npos && b > a) {
      const std::string literal = what.substr(a + 1, b - a - 1);
      const auto at = src.text.find(literal);
      if (at != std::string::npos) {
        std::string marked = src.text;
        marked.replace(at, literal.size(), "\"__auv_nonfinite_marker__\"");
        std::string path;
        try {
          if (FindString(json::parse(marked), "__auv_nonfinite_marker__", &path)) {
            throw ConfigError(src.display, path, literal, "must be finite (the number overflows a double)");
          }
        } catch (const json::exception&) {
        }
      }
    }
    throw ConfigError(src.display, "", "", std::string("malformed JSON: ") + what);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("parse error");
    throw ConfigError(src.display, "", "", "malformed JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  }
}

std::string Shown(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// ---------------------------------------------------------------- strict reader over a field table

class Reader {
 public:
  // all_required: every visited field must be present; `required` names further mandatory fields
  Reader(const json& obj, std::string file, std::string path, bool all_required, std::set<std::string> required = {})
      : obj_(obj), file_(std::move(file)), path_(std::move(path)), all_required_(all_required),
        required_(std::move(required)) {
    if (!obj_.is_object()) throw Error("", Shown(obj_), "must be a JSON object");
  }

  ConfigError Error(const std::string& name, const std::string& value, const std::string& rule) const {
    return ConfigError(file_, name.empty() ? path_ : path_ + "/" + name, value, rule);
  }

  // returns nullptr when absent (after checking requiredness); marks the key as known
  const json* Take(const char* name, bool optional = false) {
    known_.insert(name);
    auto it = obj_.find(name);
    if (it == obj_.end()) {
      if (!optional && (all_required_ || required_.count(name))) throw Error(name, "", "required field is missing");
      return nullptr;
    }
    return &*it;
  }

  void Field(const char* name, double* x, Rule r, const char*, const char*) {
    const json* v = Take(name);
    if (v) *x = Number(name, *v, r);
  }
  void Field(const char* name, int* x, Rule r, const char*, const char*) {
    const json* v = Take(name);
    if (!v) return;
    if (!v->is_number_integer()) throw Error(name, Shown(*v), "must be an integer");
    const double d = v->get<double>();
    if (!r.Admits(d)) throw Error(name, Shown(*v), r.Describe());
    *x = v->get<int>();
  }
  template <int N>
  void Field(const char* name, Eigen::Matrix<double, N, 1>* x, Rule r, const char*, const char*) {
    const json* v = Take(name);
    if (!v) return;
    if (!v->is_array() || v->size() != static_cast<std::size_t>(N)) {
      throw Error(name, Shown(*v), "must be an array of " + std::to_string(N) + " numbers");
    }
    for (int i = 0; i < N; ++i) (*x)[i] = Number(std::string(name) + "/" + std::to_string(i), (*v)[i], r);
  }
  void Flag(const char* name, bool* x, const char*) {
    const json* v = Take(name);
    if (!v) return;
    if (!v->is_boolean()) throw Error(name, Shown(*v), "must be true or false");
    *x = v->get<bool>();
  }
  template <class E, std::size_t N>
  void Choice(const char* name, E* x, const std::array<const char*, N>& names, const char*) {
    const json* v = Take(name);
    if (!v) return;
    std::string options;
    for (std::size_t i = 0; i < N; ++i) options += (i ? ", " : "") + std::string("\"") + names[i] + "\"";
    if (v->is_string()) {
      for (std::size_t i = 0; i < N; ++i) {
        if (v->get<std::string>() == names[i]) {
          *x = static_cast<E>(i);
          return;
        }
      }
    }
    throw Error(name, Shown(*v), "must be one of " + options);
  }
  // optional: absent is fine even when the reader requires all fields
  std::string String(const char* name, const std::string& fallback, bool optional = false) {
    const json* v = Take(name, optional);
    if (!v) return fallback;
    if (!v->is_string()) throw Error(name, Shown(*v), "must be a string");
    return v->get<std::string>();
  }

  // every key must have been taken
  void Finish() const {
    for (auto it = obj_.begin(); it != obj_.end(); ++it) {
      if (!known_.count(it.key())) {
        std::string list;
        for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
        throw Error(it.key(), Shown(it.value()), "unknown field (known fields: " + list + ")");
      }
    }
  }

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  double Number(const std::string& name, const json& v, const Rule& r) const {
    if (!v.is_number()) throw Error(name, Shown(v), "must be a number");
    const double d = v.get<double>();
    if (!r.Admits(d)) throw Error(name, std::isfinite(d) ? Shown(v) : FormatNumber(d), r.Describe());
    return d;
  }

  const json& obj_;
  std::string file_, path_;
  bool all_required_;
  std::set<std::string> required_;
  std::set<std::string> known_;
};

// reads the fields of `s` from obj; then runs the struct's Validate() and locates its errors
template <class S>
void ReadStruct(const json& obj, const std::string& file, const std::string& path, bool all_required, S* s,
                std::set<std::string> required = {}) {
  Reader r(obj, file, path, all_required, std::move(required));
  s->VisitFields(r);
  r.Finish();
  try {
    s->Validate();
  } catch (const ConfigError& e) {
    throw e.Within(file, path);
  }
}

// ---------------------------------------------------------------- writer and documentation

class Writer {
 public:
  explicit Writer(json* out) : out_(out) {}
  void Field(const char* name, double* x, Rule, const char*, const char*) { (*out_)[name] = Num(*x); }
  void Field(const char* name, int* x, Rule, const char*, const char*) { (*out_)[name] = *x; }
  template <int N>
  void Field(const char* name, Eigen::Matrix<double, N, 1>* x, Rule, const char*, const char*) {
    json a = json::array();
    for (int i = 0; i < N; ++i) a.push_back(Num((*x)[i]));
    (*out_)[name] = a;
  }
  void Flag(const char* name, bool* x, const char*) { (*out_)[name] = *x; }
  template <class E, std::size_t N>
  void Choice(const char* name, E* x, const std::array<const char*, N>& names, const char*) {
    (*out_)[name] = names[static_cast<std::size_t>(*x)];
  }
  static json Num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

 private:
  json* out_;
};

template <class S>
json ToJson(S s) {
  json j = json::object();
  Writer w(&j);
  s.VisitFields(w);
  return j;
}

class DocWriter {
 public:
  explicit DocWriter(std::string* out) : out_(out) {}
  void Field(const char* name, double* x, Rule r, const char* unit, const char* doc) {
    Row(name, unit, r.Describe(), FormatNumber(*x), doc);
  }
  void Field(const char* name, int* x, Rule r, const char* unit, const char* doc) {
    Row(name, unit, "integer, " + r.Describe(), std::to_string(*x), doc);
  }
  template <int N>
  void Field(const char* name, Eigen::Matrix<double, N, 1>* x, Rule r, const char* unit, const char* doc) {
    std::string d = "[";
    for (int i = 0; i < N; ++i) d += (i ? ", " : "") + FormatNumber((*x)[i]);
    Row(name, unit, std::to_string(N) + " numbers, each " + r.Describe(), d + "]", doc);
  }
  void Flag(const char* name, bool* x, const char* doc) { Row(name, "-", "true or false", *x ? "true" : "false", doc); }
  template <class E, std::size_t N>
  void Choice(const char* name, E* x, const std::array<const char*, N>& names, const char* doc) {
    std::string opts;
    for (std::size_t i = 0; i < N; ++i) opts += (i ? " \\| " : "") + std::string("`") + names[i] + "`";
    Row(name, "-", "one of " + opts, std::string("`") + names[static_cast<std::size_t>(*x)] + "`", doc);
  }

 private:
  void Row(const std::string& name, const std::string& unit, const std::string& rule, const std::string& def,
           const std::string& doc) {
    *out_ += "| `" + name + "` | " + unit + " | " + rule + " | " + def + " | " + doc + " |\n";
  }
  std::string* out_;
};

template <class S>
std::string DocTable(const std::string& title, const std::string& intro, S s) {
  std::string out = "### " + title + "\n\n" + intro + "\n\n| field | unit | rule | default | meaning |\n|---|---|---|---|---|\n";
  DocWriter d(&out);
  s.VisitFields(d);
  return out + "\n";
}

// ---------------------------------------------------------------- scenario parts

VehicleParams ReadVehicleObject(const json& obj, const std::string& file, const std::string& path) {
  VehicleParams p;
  Reader r(obj, file, path, true);
  r.String("name", "", true);
  r.String("description", "", true);
  p.VisitFields(r);
  r.Finish();
  try {
    p.Validate();
  } catch (const ConfigError& e) {
    throw e.Within(file, path);
  }
  return p;
}

// a vehicle given inline (object) or as a path to a vehicle file (string)
VehicleParams ReadVehicleRef(const json& v, const Source& src, const std::string& path) {
  if (v.is_string()) {
    const Source ref = ReadReference(src, path, v.get<std::string>());
    return ReadVehicleObject(Parse(ref), ref.display, "");
  }
  if (v.is_object()) return ReadVehicleObject(v, src.display, path);
  throw ConfigError(src.display, path, Shown(v), "must be a vehicle object or the path of a vehicle file");
}

TrajectoryParams ReadTrajectory(const json& obj, const std::string& file, const std::string& path) {
  TrajectoryParams t = TrajectoryParams::Paper();
  Reader r(obj, file, path, false);
  t.VisitFields(r);
  if (const json* segs = r.Take("segments")) {
    if (!segs->is_array()) throw r.Error("segments", Shown(*segs), "must be an array of segment objects");
    t.segments.clear();
    for (std::size_t i = 0; i < segs->size(); ++i) {
      TrajectorySegment s;
      const std::string at = path + "/segments/" + std::to_string(i);
      Reader sr((*segs)[i], file, at, false, {"type"});
      s.VisitFields(sr);
      sr.Finish();
      t.segments.push_back(s);
    }
  }
  r.Finish();
  try {
    t.Validate();
    Trajectory check(t);  // blends longer than their segment are found here
  } catch (const ConfigError& e) {
    throw e.Within(file, path);
  }
  return t;
}

// {"factor": f} or {"vehicle": inline vehicle or the path of a vehicle file, e.g. a fitted one}
NominalModel ReadNominalModel(const json& v, const Source& src, const std::string& path) {
  NominalModel nm;
  Reader nr(v, src.display, path, false);
  if (const json* f = nr.Take("factor")) {
    if (!f->is_number() || !std::isfinite(f->get<double>()) || !(f->get<double>() > 0)) {
      throw nr.Error("factor", Shown(*f), "must be finite and > 0");
    }
    nm.factor = f->get<double>();
  }
  if (const json* vv = nr.Take("vehicle")) {
    if (v.contains("factor")) throw nr.Error("vehicle", Shown(*vv), "give either factor or vehicle, not both");
    nm.explicit_vehicle = true;
    nm.vehicle = ReadVehicleRef(*vv, src, path + "/vehicle");
  }
  nr.Finish();
  return nm;
}

Scenario ParseScenarioSource(const Source& src) {
  const json j = Parse(src);
  Scenario sc;
  sc.source = src.display;
  Reader r(j, src.display, "", false, {"name", "sim"});
  sc.name = r.String("name", "");
  if (sc.name.empty()) throw r.Error("name", "\"\"", "must be a non-empty string");
  sc.description = r.String("description", "");
  if (const json* v = r.Take("vehicle")) sc.vehicle = ReadVehicleRef(*v, src, "/vehicle");
  if (const json* v = r.Take("nominal_model")) sc.nominal = ReadNominalModel(*v, src, "/nominal_model");
  if (const json* v = r.Take("current")) ReadStruct(*v, src.display, "/current", false, &sc.current);
  if (const json* v = r.Take("trajectory")) sc.trajectory = ReadTrajectory(*v, src.display, "/trajectory");
  if (const json* v = r.Take("initial_state")) {
    Reader ir(*v, src.display, "/initial_state", false);
    sc.initial.VisitFields(ir);
    ir.Finish();
  }
  if (const json* v = r.Take("sim")) ReadStruct(*v, src.display, "/sim", false, &sc.sim, {"duration"});
  if (const json* v = r.Take("metrics")) ReadStruct(*v, src.display, "/metrics", false, &sc.metrics);
  r.Finish();
  try {
    sc.Validate();
  } catch (const ConfigError& e) {
    throw e.Within(src.display, "");
  }
  return sc;
}

// ---------------------------------------------------------------- controllers

// reads a gains file for controller `name` into `gains` (omitted fields keep their values)
template <class G>
std::string ReadGains(const std::string& name, const Source* given, const std::string& path, G* gains) {
  if (!given && path.empty()) return "defaults";
  const Source src = given ? *given : ReadFileOrEmbedded(path);
  const json j = Parse(src);
  Reader r(j, src.display, "", false, {"controller"});
  const std::string ctrl = r.String("controller", "");
  if (ctrl != name) {
    throw r.Error("controller", "\"" + ctrl + "\"", "gains are for controller \"" + ctrl + "\", not \"" + name + "\"");
  }
  r.String("description", "");
  gains->VisitFields(r);
  r.Finish();
  try {
    gains->Validate();
  } catch (const ConfigError& e) {
    throw e.Within(src.display, "");
  }
  return src.display;
}

template <class G>
std::string GainsText(const std::string& name, const G& g) {
  json j = ToJson(g);
  j["controller"] = name;
  return j.dump();
}

// resolves "name" or a path to a Source: disk first, then embedded (folder/name.json)
Source ReadNamed(const std::string& name_or_path, const std::string& folder) {
  if (fs::exists(name_or_path)) {
    if (fs::is_directory(name_or_path)) throw ConfigError(name_or_path, "", "", "is a folder, not a config file");
    return ReadDisk(name_or_path);
  }
  std::string rel = name_or_path;
  if (IsEmbedded(rel)) rel = rel.substr(std::string(kEmbeddedPrefix).size());
  if (FindEmbedded(rel)) return ReadEmbedded(rel);
  if (FindEmbedded(folder + "/" + rel + ".json")) return ReadEmbedded(folder + "/" + rel + ".json");
  std::string names;
  for (std::size_t i = 0; i < internal::kEmbeddedConfigCount; ++i) {
    const std::string p = internal::kEmbeddedConfigs[i].path;
    if (p.rfind(folder + "/", 0) == 0) names += (names.empty() ? "" : ", ") + fs::path(p).stem().string();
  }
  throw ConfigError(name_or_path, "", "", "no such file, and no embedded " + folder + " entry of that name (embedded: " +
                                              names + ")");
}

std::vector<std::string> ReadStringList(const json& v, const Reader& r, const std::string& name) {
  if (!v.is_array()) throw r.Error(name, Shown(v), "must be an array of strings");
  std::vector<std::string> out;
  for (const json& e : v) {
    if (!e.is_string()) throw r.Error(name, Shown(v), "must be an array of strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

// path under which a referenced file is given to MakeController (keeps the embedded prefix)
std::string ResolvedPath(const Source& base, const std::string& ref) {
  if (IsEmbedded(base.base_dir)) {
    const std::string dir = base.base_dir.substr(std::string(kEmbeddedPrefix).size());
    return kEmbeddedPrefix + (fs::path(dir) / ref).lexically_normal().generic_string();
  }
  const fs::path p = fs::path(ref).is_absolute() ? fs::path(ref) : fs::path(base.base_dir) / ref;
  return p.lexically_normal().string();
}

Suite ParseSuiteSource(const Source& src) {
  const json j = Parse(src);
  Suite suite;
  suite.source = src.display;
  Reader r(j, src.display, "", false, {"name", "controllers", "scenarios"});
  suite.name = r.String("name", "");
  suite.description = r.String("description", "");
  const std::vector<std::string> known = ControllerNames();
  const json* cs = r.Take("controllers");
  if (!cs->is_array() || cs->empty()) throw r.Error("controllers", Shown(*cs), "must be a non-empty array");
  for (std::size_t i = 0; i < cs->size(); ++i) {
    const std::string at = "/controllers/" + std::to_string(i);
    Reader cr((*cs)[i], src.display, at, false, {"name"});
    SuiteController c;
    c.name = cr.String("name", "");
    if (std::find(known.begin(), known.end(), c.name) == known.end()) {
      throw cr.Error("name", "\"" + c.name + "\"", "must be a known controller");
    }
    c.label = cr.String("label", c.name);
    const bool label_ok = !c.label.empty() && std::all_of(c.label.begin(), c.label.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (!label_ok) {
      throw cr.Error("label", "\"" + c.label + "\"", "must match [A-Za-z0-9_-]+ (it names the figure files)");
    }
    const std::string gains = cr.String("gains", "");
    if (!gains.empty()) {
      ReadReference(src, at + "/gains", gains);  // exists, or fails here naming the suite
      c.gains_path = ResolvedPath(src, gains);
    }
    if (const json* nm = cr.Take("nominal_model")) {
      c.has_nominal = true;
      c.nominal = ReadNominalModel(*nm, src, at + "/nominal_model");
    }
    for (const SuiteController& prev : suite.controllers) {
      if (prev.label == c.label) {
        throw cr.Error(c.label == c.name ? "name" : "label", "\"" + c.label + "\"",
                       "controller listed twice in the suite (give each entry its own label)");
      }
    }
    cr.Finish();
    suite.controllers.push_back(c);
  }
  const json* ss = r.Take("scenarios");
  if (!ss->is_array() || ss->empty()) throw r.Error("scenarios", Shown(*ss), "must be a non-empty array");
  for (std::size_t i = 0; i < ss->size(); ++i) {
    const std::string at = "/scenarios/" + std::to_string(i);
    Reader sr((*ss)[i], src.display, at, false, {"table", "scenario"});
    SuiteScenario s;
    s.table = sr.String("table", "");
    const bool stem_ok = !s.table.empty() && std::all_of(s.table.begin(), s.table.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (!stem_ok) throw sr.Error("table", "\"" + s.table + "\"", "must match [A-Za-z0-9_-]+ (it names the output files)");
    for (const SuiteScenario& prev : suite.scenarios) {
      if (prev.table == s.table) throw sr.Error("table", "\"" + s.table + "\"", "table name used twice in the suite");
    }
    s.title = sr.String("title", s.table);
    const Source scen = ReadReference(src, at + "/scenario", sr.String("scenario", ""));
    s.scenario = ParseScenarioSource(scen);
    auto check_controller = [&](const Reader& rr, const char* field, const std::string& n) {
      for (const SuiteController& c : suite.controllers) {
        if (c.label == n) return;
      }
      throw rr.Error(field, "\"" + n + "\"", "must name a controller label of this suite");
    };
    if (const json* p = sr.Take("paper")) {
      Reader pr(*p, src.display, at + "/paper", false);
      for (auto it = p->begin(); it != p->end(); ++it) {
        check_controller(pr, it.key().c_str(), it.key());
        PaperRow row;
        Reader rr(it.value(), src.display, at + "/paper/" + it.key(), true);
        rr.Field("e_l", &row.e_l, NonNegative(), "", "");
        rr.Field("e_b", &row.e_b, NonNegative(), "", "");
        rr.Field("E_2", &row.E_2, NonNegative(), "", "");
        rr.Field("L2_tau1", &row.L2_tau1, NonNegative(), "", "");
        rr.Field("L2_tau23", &row.L2_tau23, NonNegative(), "", "");
        rr.Finish();
        s.paper[it.key()] = row;
      }
    }
    auto check_metric = [&](const Reader& rr, const std::string& m) {
      for (const char* ok : {"e_l", "e_b", "E_2", "L2_tau1", "L2_tau23"}) {
        if (m == ok) return;
      }
      throw rr.Error("metric", "\"" + m + "\"", "must be one of e_l, e_b, E_2, L2_tau1, L2_tau23");
    };
    if (const json* imps = sr.Take("improvements")) {
      if (!imps->is_array()) throw sr.Error("improvements", Shown(*imps), "must be an array");
      for (std::size_t k = 0; k < imps->size(); ++k) {
        Reader ir((*imps)[k], src.display, at + "/improvements/" + std::to_string(k), true);
        ImprovementClaim c;
        c.controller = ir.String("controller", "");
        c.baseline = ir.String("baseline", "");
        c.metric = ir.String("metric", "");
        check_controller(ir, "controller", c.controller);
        check_controller(ir, "baseline", c.baseline);
        check_metric(ir, c.metric);
        ir.Field("paper_percent", &c.paper_percent, AnyFinite(), "%", "");
        ir.Finish();
        s.improvements.push_back(c);
      }
    }
    if (const json* cl = sr.Take("claims")) {
      if (!cl->is_array()) throw sr.Error("claims", Shown(*cl), "must be an array");
      for (std::size_t k = 0; k < cl->size(); ++k) {
        Reader ir((*cl)[k], src.display, at + "/claims/" + std::to_string(k), true);
        RankClaim c;
        c.text = ir.String("text", "");
        c.controller = ir.String("controller", "");
        c.metric = ir.String("metric", "");
        check_metric(ir, c.metric);
        const std::string rank = ir.String("rank", "");
        if (rank != "lowest" && rank != "highest") throw ir.Error("rank", "\"" + rank + "\"", "must be \"lowest\" or \"highest\"");
        c.highest = rank == "highest";
        c.among = ReadStringList(*ir.Take("among"), ir, "among");
        check_controller(ir, "controller", c.controller);
        for (const std::string& n : c.among) check_controller(ir, "among", n);
        if (std::find(c.among.begin(), c.among.end(), c.controller) == c.among.end()) {
          throw ir.Error("among", Shown((*cl)[k]["among"]), "must include the claim's controller");
        }
        ir.Finish();
        s.claims.push_back(c);
      }
    }
    sr.Finish();
    suite.scenarios.push_back(std::move(s));
  }
  r.Finish();
  // every gains file is read and validated now, before any run or output
  for (const SuiteController& c : suite.controllers) MakeController(c.name, c.gains_path, suite.scenarios.front().scenario);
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
  return ReadVehicleObject(Parse(src), src.display, "");
}

Suite LoadSuite(const std::string& name_or_path) { return ParseSuiteSource(ReadNamed(name_or_path, "suites")); }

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

std::vector<std::string> ControllerNames() { return {"gappc", "ppc", "dcarc", "los_pid"}; }

namespace {

// builds controller `name` from gains text `given` (when not null) or the file `gains_path`
ControllerInstance BuildController(const std::string& name, const Source* given, const std::string& gains_path,
                                   const Scenario& scenario) {
  const double period = scenario.sim.control_period;
  const VehicleParams nominal = scenario.nominal.Resolve(scenario.vehicle);
  ControllerInstance out;
  out.name = name;
  // reads the gains (defaults where omitted), records them, and builds the controller from them
  auto build = [&](auto gains, auto make) {
    out.gains_source = ReadGains(name, given, gains_path, &gains);
    out.gains_json = GainsText(name, gains);
    out.controller = make(gains);
    return std::move(out);
  };
  if (name == "los_pid") {
    return build(LosPidGains{}, [&](const LosPidGains& g) { return std::make_unique<LosPidController>(g, nominal, period); });
  }
  if (name == "gappc") {
    return build(GappcGains{}, [&](const GappcGains& g) { return std::make_unique<PrescribedPerformanceController>(g, period); });
  }
  if (name == "ppc") {
    return build(PpcGains{}, [&](const PpcGains& g) { return std::make_unique<PrescribedPerformanceController>(g, period); });
  }
  if (name == "dcarc") {
    return build(DcarcGains{}, [&](const DcarcGains& g) { return std::make_unique<DcarcController>(g, nominal, period); });
  }
  std::string names;
  for (const auto& n : ControllerNames()) names += (names.empty() ? "" : ", ") + n;
  throw ConfigError("", "--controller", name, "must be one of: " + names);
}

}  // namespace

void CheckJsonText(const std::string& text, const std::string& display_name) { Parse(Source{display_name, ".", text}); }

ControllerInstance MakeController(const std::string& name, const std::string& gains_path, const Scenario& scenario) {
  return BuildController(name, nullptr, gains_path, scenario);
}

ControllerInstance MakeControllerFromText(const std::string& name, const std::string& gains_text,
                                          const std::string& display_name, const Scenario& scenario) {
  const Source src{display_name, ".", gains_text};
  return BuildController(name, &src, "", scenario);
}

std::string ScenarioToJson(const Scenario& sc) {
  json j;
  j["name"] = sc.name;
  j["description"] = sc.description;
  j["source"] = sc.source;
  j["vehicle"] = ToJson(sc.vehicle);
  j["nominal_model"] = sc.nominal.explicit_vehicle ? json{{"vehicle", ToJson(sc.nominal.vehicle)}}
                                                   : json{{"factor", sc.nominal.factor}};
  j["current"] = ToJson(sc.current);
  json traj = ToJson(sc.trajectory);
  traj["segments"] = json::array();
  for (const auto& s : sc.trajectory.segments) traj["segments"].push_back(ToJson(s));
  j["trajectory"] = traj;
  j["initial_state"] = ToJson(sc.initial);
  j["sim"] = ToJson(sc.sim);
  j["metrics"] = ToJson(sc.metrics);
  return j.dump();
}

std::string MetricsToJson(const Metrics& m) {
  json j;
  j["e_l"] = Writer::Num(m.e_l);
  j["e_b"] = Writer::Num(m.e_b);
  j["E_2"] = Writer::Num(m.E_2);
  j["L2_tau1"] = Writer::Num(m.L2_tau1);
  j["L2_tau23"] = Writer::Num(m.L2_tau23);
  j["max_error"] = Writer::Num(m.max_error);
  j["final_error"] = Writer::Num(m.final_error);
  j["settling_time"] = Writer::Num(m.settling_time);
  j["samples"] = m.samples;
  return j.dump();
}

std::string FieldReferenceMarkdown() {
  std::string out;
  out += DocTable("Vehicle (`vehicle`, files in `configs/vehicles/`)",
                  "All fields are required in a vehicle file or inline vehicle object; `name` and `description` "
                  "(strings) are optional.",
                  VehicleParams{});
  out += DocTable("Current (`current`)", "All fields optional.", CurrentParams{});
  out += DocTable("Trajectory (`trajectory`)",
                  "All fields optional; `segments` (an array of segment objects) replaces the paper's list.",
                  TrajectoryParams::Paper());
  out += DocTable("Trajectory segment (`trajectory/segments/N`)", "`type` is required; the rest optional.",
                  TrajectorySegment{});
  out += DocTable("Initial state (`initial_state`)", "All fields optional.", InitialState{});
  out += DocTable("Run settings (`sim`)", "`duration` is required.", SimConfig{});
  out += DocTable("Metrics (`metrics`)", "All fields optional. Windows must lie inside the run.", MetricsConfig{});
  out += DocTable("LOS-PID gains (`controller`: `los_pid`)",
                  "Gains files hold `\"controller\"` (required) and any of these fields; omitted ones keep the "
                  "defaults shown.",
                  LosPidGains{});
  out += DocTable("GAPPC gains (`controller`: `gappc`)",
                  "Gaze-assisted prescribed performance control (SPEC 3); defaults are the paper's gains "
                  "(configs/gains/gappc.paper.json).",
                  GappcGains{});
  out += DocTable("PPC gains (`controller`: `ppc`)",
                  "Prescribed performance baseline with a time-only first-loop envelope (SPEC 4).", PpcGains{});
  out += DocTable("DCARC gains (`controller`: `dcarc`)",
                  "Desired-compensation adaptive robust control, SPEC 5 reconstruction; uses the scenario's nominal "
                  "model for the initial estimates and their boxes.",
                  DcarcGains{});
  return out;
}

}  // namespace auv
