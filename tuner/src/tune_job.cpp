#include "auv/tuner/tune_job.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "auv/config_io.hpp"
#include "auv/fields.hpp"
#include "auv/suite.hpp"

namespace auv {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string Shown(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

// a strict view of one JSON object: every key must be read, types are checked, errors carry the path
class Obj {
 public:
  Obj(const json& j, std::string file, std::string path) : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j.is_object()) throw ConfigError(file_, path_.empty() ? "/" : path_, Shown(j), "must be an object");
  }
  std::string At(const std::string& key) const { return path_ + "/" + key; }
  ConfigError Error(const std::string& key, const std::string& value, const std::string& rule) const {
    return ConfigError(file_, At(key), value, rule);
  }
  const json* Get(const std::string& key) {
    used_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& Need(const std::string& key) {
    const json* v = Get(key);
    if (!v) throw Error(key, "(missing)", "is required");
    return *v;
  }
  double Number(const json& v, const std::string& key) const {
    if (!v.is_number()) throw Error(key, Shown(v), "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw Error(key, Shown(v), "must be finite");
    return x;
  }
  double Number(const std::string& key, double def, bool required = false) {
    const json* v = required ? &Need(key) : Get(key);
    return v ? Number(*v, key) : def;
  }
  int Integer(const std::string& key, int def, int min) {
    const json* v = Get(key);
    if (!v) return def;
    if (!v->is_number_integer()) throw Error(key, Shown(*v), "must be an integer");
    const long long x = v->get<long long>();
    if (x < min || x > 100000000) throw Error(key, Shown(*v), "must be an integer >= " + std::to_string(min));
    return static_cast<int>(x);
  }
  std::string String(const std::string& key, const std::string& def, bool required = false) {
    const json* v = required ? &Need(key) : Get(key);
    if (!v) return def;
    if (!v->is_string()) throw Error(key, Shown(*v), "must be a string");
    return v->get<std::string>();
  }
  bool Bool(const std::string& key, bool def) {
    const json* v = Get(key);
    if (!v) return def;
    if (!v->is_boolean()) throw Error(key, Shown(*v), "must be true or false");
    return v->get<bool>();
  }
  // [lo, hi] with lo <= hi
  std::pair<double, double> Range(const std::string& key, std::pair<double, double> def) {
    const json* v = Get(key);
    if (!v) return def;
    if (!v->is_array() || v->size() != 2) throw Error(key, Shown(*v), "must be [lo, hi]");
    const double lo = Number((*v)[0], key), hi = Number((*v)[1], key);
    if (lo > hi) throw Error(key, Shown(*v), "needs lo <= hi");
    return {lo, hi};
  }
  void Finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key())) throw Error(it.key(), Shown(it.value()), "is not a known field here");
    }
  }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  const json& j_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

Aggregate ReadAggregate(Obj* o, const std::string& key, Aggregate def) {
  const json* v = o->Get(key);
  if (!v) return def;
  const std::string s = v->is_string() ? v->get<std::string>() : "";
  if (s == "mean") return Aggregate::kMean;
  if (s == "worst") return Aggregate::kWorst;
  if (s == "cvar") return Aggregate::kCvar;
  throw o->Error(key, Shown(*v), "must be \"mean\", \"worst\" or \"cvar\"");
}

void CheckMetric(const Obj& o, const std::string& key, const std::string& name) {
  const auto& names = TunableMetricNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    throw o.Error(key, "\"" + name + "\"", "unknown metric; known: " + all);
  }
}

// a referenced file: relative to the job's folder when it exists there, else as given (embedded names)
std::string Resolve(const std::string& base_dir, const std::string& ref) {
  const fs::path p = fs::path(ref).is_absolute() ? fs::path(ref) : fs::path(base_dir) / ref;
  if (fs::exists(p)) return p.lexically_normal().string();
  return ref;
}

// reads a scenario and turns any error into one located in the job file
Scenario ReadScenarioRef(const Obj& o, const std::string& key, const std::string& base_dir, const std::string& ref) {
  try {
    return LoadScenario(Resolve(base_dir, ref));
  } catch (const ConfigError& e) {
    throw o.Error(key, "\"" + ref + "\"", std::string("cannot be loaded: ") + e.what());
  }
}

// uniform in [lo, hi] (Uniform01: the same on every platform)
double Draw(std::mt19937_64* rng, std::pair<double, double> r) { return r.first + (r.second - r.first) * Uniform01(rng); }

std::string Fixed(double x, int prec) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(prec);
  s << x;
  return s.str();
}

// a seeded set of variations of a base scenario (current, model error, initial offset)
// draws are named <base>.g<k>, or <base>.<set>g<k> for generator `set` of an array (set >= 0)
std::vector<JobScenario> Generate(const json& g, const Obj& parent, const std::string& key, const std::string& base_dir,
                                  int set) {
  Obj o(g, parent.file(), parent.At(key));
  const std::string base_ref = o.String("base", "", true);
  const Scenario base = ReadScenarioRef(o, "base", base_dir, base_ref);
  const int count = o.Integer("count", 8, 1);
  const std::uint64_t seed = static_cast<std::uint64_t>(o.Integer("seed", 1, 0));
  const std::string kind = o.String("current_kind", "");
  if (!kind.empty() && kind != "none" && kind != "constant" && kind != "cosine") {
    throw o.Error("current_kind", "\"" + kind + "\"", "must be none, constant or cosine");
  }
  const auto speed = o.Range("current_speed", {base.current.speed, base.current.speed});
  const auto beta = o.Range("current_beta_deg", {base.current.beta_deg, base.current.beta_deg});
  const auto factor = o.Range("nominal_factor", {base.nominal.factor, base.nominal.factor});
  const auto jitter = o.Range("initial_jitter_m", {0.0, 0.0});
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  if (const json* v = o.Get("initial_offset_m")) {
    if (!v->is_array() || v->size() != 3) throw o.Error("initial_offset_m", Shown(*v), "must be [dx, dy, dz] in m");
    for (int i = 0; i < 3; ++i) offset[i] = o.Number((*v)[i], "initial_offset_m");
  }
  // the controllers' nominal model: an explicit vehicle (e.g. one fitted by `auvtune fit`)
  bool has_nominal_vehicle = false;
  VehicleParams nominal_vehicle;
  const std::string nominal_ref = o.String("nominal_vehicle", "");
  if (!nominal_ref.empty()) {
    try {
      nominal_vehicle = LoadVehicle(Resolve(base_dir, nominal_ref));
    } catch (const ConfigError& e) {
      throw o.Error("nominal_vehicle", "\"" + nominal_ref + "\"", std::string("cannot be loaded: ") + e.what());
    }
    has_nominal_vehicle = true;
  }
  if (has_nominal_vehicle && o.Get("nominal_factor")) {
    throw o.Error("nominal_factor", Shown(g["nominal_factor"]), "give either nominal_factor or nominal_vehicle, not both");
  }
  if (speed.first < 0) throw o.Error("current_speed", Shown(*o.Get("current_speed")), "must be >= 0 m/s");
  if (factor.first <= 0) throw o.Error("nominal_factor", Shown(*o.Get("nominal_factor")), "must be > 0");
  o.Finish();
  std::mt19937_64 rng(seed);
  std::vector<JobScenario> out;
  for (int k = 0; k < count; ++k) {
    JobScenario js{base, ""};
    Scenario& s = js.scenario;
    if (kind == "none") s.current.kind = CurrentParams::Kind::kNone;
    if (kind == "constant") s.current.kind = CurrentParams::Kind::kConstant;
    if (kind == "cosine") s.current.kind = CurrentParams::Kind::kCosine;
    s.current.speed = Draw(&rng, speed);
    s.current.beta_deg = Draw(&rng, beta);
    s.nominal.factor = Draw(&rng, factor);
    if (has_nominal_vehicle) {
      s.nominal.explicit_vehicle = true;
      s.nominal.vehicle = nominal_vehicle;
    }
    const double jx = Draw(&rng, {-jitter.second, jitter.second});
    const double jy = Draw(&rng, {-jitter.second, jitter.second});
    s.initial.position += offset + Eigen::Vector3d(jx, jy, 0.0);
    s.name = base.name + "." + (set >= 0 ? std::to_string(set) : std::string()) + "g" + std::to_string(k);
    js.origin = base_ref + " with current " + std::string(CurrentParams::kKindNames[static_cast<int>(s.current.kind)]) +
                " V " + Fixed(s.current.speed, 3) + " m/s, beta " + Fixed(s.current.beta_deg, 1) + " deg; nominal " +
                (has_nominal_vehicle ? nominal_ref : "x" + Fixed(s.nominal.factor, 3)) + "; initial position (" + Fixed(s.initial.position.x(), 2) + ", " +
                Fixed(s.initial.position.y(), 2) + ", " + Fixed(s.initial.position.z(), 2) + ") m";
    s.description = js.origin;
    try {
      s.Validate();
    } catch (const ConfigError& e) {
      throw o.Error("", "draw " + std::to_string(k), std::string("gives an invalid scenario: ") + e.what());
    }
    out.push_back(std::move(js));
  }
  return out;
}

std::vector<JobScenario> ReadSet(Obj* job, const std::string& key, const std::string& base_dir, bool required) {
  const json* v = job->Get(key);
  if (!v) {
    if (required) throw job->Error(key, "(missing)", "is required: {\"scenarios\": [...]} and/or {\"generated\": {...}}");
    return {};
  }
  Obj o(*v, job->file(), job->At(key));
  std::vector<JobScenario> out;
  if (const json* list = o.Get("scenarios")) {
    if (!list->is_array()) throw o.Error("scenarios", Shown(*list), "must be an array of scenario files or names");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const json& e = (*list)[i];
      const std::string at = "scenarios/" + std::to_string(i);
      if (!e.is_string()) throw o.Error(at, Shown(e), "must be a scenario file or embedded name");
      out.push_back({ReadScenarioRef(o, at, base_dir, e.get<std::string>()), e.get<std::string>()});
    }
  }
  if (const json* g = o.Get("generated")) {
    // one generator object, or an array of them
    const bool many = g->is_array();
    for (std::size_t k = 0; k < (many ? g->size() : 1); ++k) {
      std::vector<JobScenario> gen =
          Generate(many ? (*g)[k] : *g, o, many ? "generated/" + std::to_string(k) : "generated", base_dir,
                   many ? static_cast<int>(k) : -1);
      out.insert(out.end(), gen.begin(), gen.end());
    }
  }
  o.Finish();
  if (out.empty()) throw job->Error(key, Shown(*v), "is an empty scenario set");
  std::set<std::string> names;
  for (const JobScenario& s : out) {
    if (!names.insert(s.scenario.name).second) {
      throw job->Error(key, "\"" + s.scenario.name + "\"", "lists the scenario twice (names must be unique)");
    }
  }
  return out;
}

// "k1[2]" -> ("k1", 2); "u_v" -> ("u_v", -1)
bool SplitName(const std::string& name, std::string* field, int* index) {
  const auto b = name.find('[');
  if (b == std::string::npos) {
    *field = name;
    *index = -1;
    return !name.empty();
  }
  if (name.back() != ']' || b == 0 || b + 2 > name.size() - 1) return false;
  const std::string digits = name.substr(b + 1, name.size() - b - 2);
  if (digits.empty() || digits.size() > 3 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return false;
  *field = name.substr(0, b);
  *index = std::stoi(digits);
  return true;
}

std::string ReadFile(const std::string& path) {
  if (fs::is_directory(path)) throw ConfigError(path, "", "", "is a folder, not a tuning job file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "", "cannot open the tuning job file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

double TuneParameter::ToValue(double unit) const {
  const double t = std::clamp(unit, 0.0, 1.0);
  if (log) return std::exp(std::log(lower) + t * (std::log(upper) - std::log(lower)));
  return lower + t * (upper - lower);
}

double TuneParameter::ToUnit(double value) const {
  if (upper <= lower) return 0.0;
  const double t = log ? (std::log(value) - std::log(lower)) / (std::log(upper) - std::log(lower))
                       : (value - lower) / (upper - lower);
  return std::clamp(t, 0.0, 1.0);
}

const char* AggregateName(Aggregate a) {
  switch (a) {
    case Aggregate::kMean:
      return "mean";
    case Aggregate::kWorst:
      return "worst";
    case Aggregate::kCvar:
      return "cvar";
  }
  return "?";
}

const std::vector<std::string>& TunableMetricNames() {
  static const std::vector<std::string> names = {"e_l", "e_b", "E_2", "L2_tau1", "L2_tau23", "max_error",
                                                 "final_error", "settling_time"};
  return names;
}

double TuneMetric(const Metrics& m, const std::string& name, double t_end) {
  if (name == "settling_time" && std::isnan(m.settling_time)) return t_end;  // still outside the band at the end
  return MetricByName(m, name);
}

std::vector<double> TuneJob::Values(const std::vector<double>& unit_x) const {
  std::vector<double> v(parameters.size());
  for (std::size_t i = 0; i < parameters.size(); ++i) v[i] = parameters[i].ToValue(unit_x[i]);
  return v;
}

std::string TuneJob::GainsWith(const std::vector<double>& values) const {
  json g = json::parse(start_gains_json);
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const TuneParameter& p = parameters[i];
    if (p.index < 0) {
      g[p.field] = values[i];
    } else {
      g[p.field][static_cast<std::size_t>(p.index)] = values[i];
    }
  }
  return g.dump();
}

TuneJob LoadTuneJob(const std::string& path) {
  return ParseTuneJob(ReadFile(path), path, fs::path(path).parent_path().string());
}

TuneJob ParseTuneJob(const std::string& text, const std::string& display_name, const std::string& base_dir_in) {
  const std::string base_dir = base_dir_in.empty() ? "." : base_dir_in;
  CheckJsonText(text, display_name);  // syntax, duplicate keys, overflowing numbers
  const json j = json::parse(text);
  Obj o(j, display_name, "");
  TuneJob job;
  job.source = display_name;
  job.text = text;
  job.name = o.String("name", "", true);
  if (job.name.empty() || job.name.find_first_of("/\\ ") != std::string::npos) {
    throw o.Error("name", "\"" + job.name + "\"", "must be a non-empty file stem without slashes or spaces");
  }
  job.description = o.String("description", "");
  job.controller = o.String("controller", "", true);
  const auto names = ControllerNames();
  if (std::find(names.begin(), names.end(), job.controller) == names.end()) {
    throw o.Error("controller", "\"" + job.controller + "\"", "unknown controller");
  }
  const std::string gains_ref = o.String("gains", "");
  job.gains_path = gains_ref.empty() ? "" : Resolve(base_dir, gains_ref);

  // scenario sets first: the start gains are built against the first training scenario
  job.training = ReadSet(&o, "training", base_dir, true);
  job.validation = ReadSet(&o, "validation", base_dir, false);
  const Scenario& first = job.training.front().scenario;
  try {
    job.start_gains_json = MakeController(job.controller, job.gains_path, first).gains_json;
  } catch (const ConfigError& e) {
    throw o.Error("gains", "\"" + gains_ref + "\"", std::string("cannot be loaded: ") + e.what());
  }
  const json start = json::parse(job.start_gains_json);

  // parameters
  const json& ps = o.Need("parameters");
  if (!ps.is_array() || ps.empty()) throw o.Error("parameters", Shown(ps), "must be a non-empty array");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    Obj po(ps[i], display_name, "/parameters/" + std::to_string(i));
    TuneParameter p;
    p.name = po.String("name", "", true);
    if (!SplitName(p.name, &p.field, &p.index)) {
      throw po.Error("name", "\"" + p.name + "\"", "must be a gains field, or field[i] for a vector component");
    }
    const auto f = start.find(p.field);
    if (f == start.end() || p.field == "controller") {
      throw po.Error("name", "\"" + p.name + "\"", "is not a field of the " + job.controller + " gains");
    }
    if (p.index < 0 && !f->is_number()) {
      throw po.Error("name", "\"" + p.name + "\"",
                     f->is_array() ? "is a vector: name one component, e.g. " + p.field + "[0]" : "is not a numeric field");
    }
    if (p.index >= 0 && (!f->is_array() || p.index >= static_cast<int>(f->size()) || !(*f)[p.index].is_number())) {
      throw po.Error("name", "\"" + p.name + "\"",
                     f->is_array() ? "index out of range (the field has " + std::to_string(f->size()) + " components)"
                                   : "is a scalar field: drop the index");
    }
    if (!seen.insert(p.name).second) throw po.Error("name", "\"" + p.name + "\"", "is listed twice");
    p.lower = po.Number("lower", 0, true);
    p.upper = po.Number("upper", 0, true);
    if (!(p.lower < p.upper)) {
      throw po.Error("upper", Shown(ps[i]["upper"]), "must be greater than lower (" + Shown(ps[i]["lower"]) + ")");
    }
    const std::string scale = po.String("scale", "linear");
    if (scale != "linear" && scale != "log") throw po.Error("scale", "\"" + scale + "\"", "must be \"linear\" or \"log\"");
    p.log = scale == "log";
    if (p.log && p.lower <= 0) throw po.Error("lower", Shown(ps[i]["lower"]), "must be > 0 on a log scale");
    const double v = p.index < 0 ? f->get<double>() : (*f)[p.index].get<double>();
    p.start = std::clamp(v, p.lower, p.upper);
    po.Finish();
    job.parameters.push_back(p);
  }

  // objective
  {
    Obj oo(o.Need("objective"), display_name, "/objective");
    const json& terms = oo.Need("terms");
    if (!terms.is_object() || terms.empty()) throw oo.Error("terms", Shown(terms), "must be a non-empty {metric: weight} object");
    Obj to(terms, display_name, "/objective/terms");
    for (auto it = terms.begin(); it != terms.end(); ++it) {
      CheckMetric(oo, "terms/" + it.key(), it.key());
      const double w = to.Number(it.key(), 0, true);
      if (w < 0) throw to.Error(it.key(), Shown(it.value()), "weight must be >= 0");
      job.objective.terms.emplace_back(it.key(), w);
    }
    to.Finish();
    job.objective.aggregate = ReadAggregate(&oo, "aggregate", Aggregate::kMean);
    job.objective.cvar_alpha = oo.Number("cvar_alpha", 0.75);
    if (!(job.objective.cvar_alpha >= 0 && job.objective.cvar_alpha < 1)) {
      throw oo.Error("cvar_alpha", Fixed(job.objective.cvar_alpha, 3), "must be in [0, 1)");
    }
    job.objective.normalize = oo.Bool("normalize", true);
    job.objective.divergence_penalty = oo.Number("divergence_penalty", 1000);
    if (job.objective.divergence_penalty <= 0) {
      throw oo.Error("divergence_penalty", Fixed(job.objective.divergence_penalty, 3), "must be > 0");
    }
    oo.Finish();
  }

  // constraints
  if (const json* cs = o.Get("constraints")) {
    if (!cs->is_array()) throw o.Error("constraints", Shown(*cs), "must be an array of {metric, max, over}");
    for (std::size_t i = 0; i < cs->size(); ++i) {
      Obj co((*cs)[i], display_name, "/constraints/" + std::to_string(i));
      ConstraintSpec c;
      c.metric = co.String("metric", "", true);
      CheckMetric(co, "metric", c.metric);
      c.max = co.Number("max", 0, true);
      if (c.max <= 0) throw co.Error("max", Shown((*cs)[i]["max"]), "must be > 0 (metrics are non-negative)");
      c.over = ReadAggregate(&co, "over", Aggregate::kWorst);
      c.relative = co.Bool("relative_to_start", false);
      co.Finish();
      job.constraints.push_back(c);
    }
  }
  const std::string nd = o.String("never_diverge", "penalty");
  if (nd != "penalty" && nd != "constraint") {
    throw o.Error("never_diverge", "\"" + nd + "\"", "must be \"penalty\" or \"constraint\"");
  }
  job.never_diverge_constraint = nd == "constraint";

  // search
  {
    Obj so(o.Need("search"), display_name, "/search");
    SearchOptions& s = job.search;
    s.global = so.String("global", "GN_CRS2_LM");
    s.local = so.String("local", "LN_BOBYQA");
    if (!s.global.empty() && !IsGlobalAlgorithm(s.global)) {
      throw so.Error("global", "\"" + s.global + "\"", "unknown global algorithm; known: " + GlobalAlgorithmNames() + ", or \"\"");
    }
    if (!s.local.empty() && !IsLocalAlgorithm(s.local)) {
      throw so.Error("local", "\"" + s.local + "\"", "unknown local algorithm; known: " + LocalAlgorithmNames() + ", or \"\"");
    }
    if (s.global.empty() && s.local.empty()) throw so.Error("global", "\"\"", "give a global or a local algorithm");
    s.starts = so.Integer("starts", 1, 1);
    s.max_evaluations = so.Integer("max_evaluations", 200, 1);
    s.global_share = so.Number("global_share", 0.6);
    if (!(s.global_share > 0 && s.global_share <= 1)) throw so.Error("global_share", Fixed(s.global_share, 3), "must be in (0, 1]");
    s.max_wall_time_s = so.Number("max_wall_time_s", 600);
    if (s.max_wall_time_s <= 0) throw so.Error("max_wall_time_s", Fixed(s.max_wall_time_s, 1), "must be > 0 s");
    s.seed = static_cast<std::uint64_t>(so.Integer("seed", 1, 0));
    s.local_initial_step = so.Number("local_initial_step", 0.1);
    if (!(s.local_initial_step > 0 && s.local_initial_step <= 1)) {
      throw so.Error("local_initial_step", Fixed(s.local_initial_step, 3), "must be in (0, 1] (unit-cube coordinates)");
    }
    s.local_xtol = so.Number("local_xtol", 1e-4);
    if (s.local_xtol <= 0) throw so.Error("local_xtol", Fixed(s.local_xtol, 6), "must be > 0");
    so.Finish();
  }
  job.checkpoint_every = o.Integer("checkpoint_every", 10, 1);

  // reference gains evaluated beside the start and the result
  if (const json* rs = o.Get("references")) {
    if (!rs->is_array()) throw o.Error("references", Shown(*rs), "must be an array of {label, gains}");
    for (std::size_t i = 0; i < rs->size(); ++i) {
      Obj ro((*rs)[i], display_name, "/references/" + std::to_string(i));
      ReferenceGains r;
      r.label = ro.String("label", "", true);
      const std::string ref = ro.String("gains", "", true);
      r.path = Resolve(base_dir, ref);
      try {
        MakeController(job.controller, r.path, first);
      } catch (const ConfigError& e) {
        throw ro.Error("gains", "\"" + ref + "\"", std::string("cannot be loaded: ") + e.what());
      }
      ro.Finish();
      job.references.push_back(r);
    }
  }
  o.Finish();

  // the corners of the search box must give valid gains (e.g. a bound below a gain's minimum)
  for (const bool upper : {false, true}) {
    std::vector<double> v;
    for (const TuneParameter& p : job.parameters) v.push_back(upper ? p.upper : p.lower);
    try {
      MakeControllerFromText(job.controller, job.GainsWith(v), display_name, first);
    } catch (const ConfigError& e) {
      throw ConfigError(display_name, "/parameters", upper ? "(every upper bound)" : "(every lower bound)",
                        std::string("the gains at this corner of the search box are invalid: ") + e.what());
    }
  }
  return job;
}

}  // namespace auv
