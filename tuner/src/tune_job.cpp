#include "auv/tuner/tune_job.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "auv/config_io.hpp"
#include "auv/fields.hpp"
#include "auv/io/field_io.hpp"
#include "auv/io/files.hpp"

namespace auv::tuner {

void TuneJobFile::VisitFields(FieldVisitor& v) {
  v.Text("name", &name, "output stem: OUT/NAME.gains.json, NAME.report.json, NAME.md", Presence::kRequired);
  v.Text("description", &description, "free text");
  v.Text("controller", &controller, "the controller tuned (a name of the controller registry)", Presence::kRequired);
  v.Text("gains", &gains, "starting gains file, relative to the job (default: the built-in gains)");
  v.Objects("parameters",
            &parameters,
            "Searched parameter (`parameters/N`)",
            "the gains searched, with their bounds",
            Presence::kRequired);
  v.Object("training",
           &training,
           "Scenario set (`training`, `validation`)",
           "the scenarios the objective is computed on",
           Presence::kRequired);
  v.Object("validation",
           &validation,
           "Scenario set (`training`, `validation`)",
           "held-out scenarios, evaluated once at the start, tuned and reference gains");
  v.Object("objective", &objective, "Objective (`objective`)", "what the search minimises", Presence::kRequired);
  v.Objects(
      "constraints", &constraints, "Constraint (`constraints/N`)", "inequality constraints on aggregated metrics");
  v.Choice("never_diverge",
           &never_diverge,
           kNeverDivergeNames,
           "penalty: a diverged run scores P (1 - t/(2T)); constraint: the diverged fraction is a constraint too");
  v.Object("search", &search, "Search (`search`)", "algorithms and budgets", Presence::kRequired);
  v.Field("checkpoint_every",
          &checkpoint_every,
          Closed(1, kMaxCheckpointEvery),
          "-",
          "evaluations between checkpoints (a limit of 1 million)");
  v.Objects("references",
            &references,
            "Reference gains (`references/N`)",
            "gains evaluated beside the start and the tuned gains on the same scenarios");
}

namespace {

using io::Location;
namespace fs = std::filesystem;

// a referenced file: relative to the job's folder when it exists there, else as given (embedded names)
std::string Resolve(const std::string& base_dir, const std::string& ref) {
  const fs::path p = fs::path(ref).is_absolute() ? fs::path(ref) : fs::path(base_dir) / ref;
  std::error_code ec;
  if (fs::exists(p, ec)) return p.lexically_normal().string();
  return ref;
}

// reads a scenario and turns any error into one located in the job file
Scenario ReadScenarioRef(const Location& at, const std::string& base_dir, const std::string& ref) {
  try {
    return LoadScenario(Resolve(base_dir, ref));
  } catch (const ConfigError& e) {
    throw at.Error("\"" + ref + "\"", std::string("cannot be loaded: ") + e.what());
  }
}

// uniform in [lo, hi] (Uniform01: the same on every platform)
double Draw(std::mt19937_64* rng, double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); }

// 0, ..., n - 1 in a seeded order (Fisher-Yates with Uniform01: the same on every platform)
std::vector<int> SeededPermutation(int n, std::mt19937_64* rng) {
  std::vector<int> p(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) p[static_cast<std::size_t>(k)] = k;
  for (int k = n - 1; k > 0; --k) {
    const int i = std::min(k, static_cast<int>(Uniform01(rng) * (k + 1)));
    std::swap(p[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(i)]);
  }
  return p;
}

// [lo, hi] with lo <= hi, or the base's value when unset
std::pair<double, double> RangeOr(const Location& at, const Eigen::Vector2d& r, double base) {
  if (std::isnan(r[0]) && std::isnan(r[1])) return {base, base};
  if (std::isnan(r[0]) || std::isnan(r[1]) || r[0] > r[1]) {
    throw at.Error("[" + FormatNumber(r[0]) + ", " + FormatNumber(r[1]) + "]", "must be [lo, hi] with lo <= hi");
  }
  return {r[0], r[1]};
}

// a seeded set of variations of a base scenario (current, model error, initial offset)
// draws are named <base>.g<k>, or <base>.<set>g<k> for generator `set` of an array (set >= 0)
std::vector<JobScenario> Generate(const GeneratorSpec& g, const Location& at, const std::string& base_dir, int set) {
  const Scenario base = ReadScenarioRef(at.At("base"), base_dir, g.base);
  const auto speed = RangeOr(at.At("current_speed"), g.current_speed, base.current.speed);
  const auto beta = RangeOr(at.At("current_beta_deg"), g.current_beta_deg, base.current.beta_deg);
  const auto factor = RangeOr(at.At("nominal_factor"), g.nominal_factor, base.nominal.factor);
  if (!(g.initial_jitter_m[0] <= g.initial_jitter_m[1])) {
    throw at.At("initial_jitter_m")
        .Error("[" + FormatNumber(g.initial_jitter_m[0]) + ", " + FormatNumber(g.initial_jitter_m[1]) + "]",
               "must be [lo, hi] with lo <= hi");
  }
  // the controllers' nominal model: an explicit vehicle (e.g. one fitted by `auvtune fit`)
  const bool has_nominal_vehicle = !g.nominal_vehicle.empty();
  VehicleParams nominal_vehicle;
  if (has_nominal_vehicle) {
    if (!std::isnan(g.nominal_factor[0])) {
      throw at.At("nominal_factor")
          .Error("[" + FormatNumber(g.nominal_factor[0]) + ", " + FormatNumber(g.nominal_factor[1]) + "]",
                 "give either nominal_factor or nominal_vehicle, not both");
    }
    try {
      nominal_vehicle = LoadVehicle(Resolve(base_dir, g.nominal_vehicle));
    } catch (const ConfigError& e) {
      throw at.At("nominal_vehicle")
          .Error("\"" + g.nominal_vehicle + "\"", std::string("cannot be loaded: ") + e.what());
    }
  }
  if (g.sensor_seeds && !base.sensors.enabled) {
    throw at.At("sensor_seeds").Error("true", "the base scenario's sensors are off: there is no noise to seed");
  }
  std::vector<VehicleParams> plants;
  for (std::size_t i = 0; i < g.vehicles.size(); ++i) {
    try {
      plants.push_back(LoadVehicle(Resolve(base_dir, g.vehicles[i])));
    } catch (const ConfigError& e) {
      throw at.At("vehicles").At(i).Error("\"" + g.vehicles[i] + "\"", std::string("cannot be loaded: ") + e.what());
    }
  }
  std::mt19937_64 rng(static_cast<std::uint64_t>(g.seed));
  // sensor seeds and plants from a stream of their own, so that a generator keeps its other draws
  std::mt19937_64 extra(static_cast<std::uint64_t>(g.seed) ^ 0x9E3779B97F4A7C15ull);
  // stratified: draw k of a range lies in its slice slot[k] of count (a seeded permutation per range,
  // from a stream of its own, so that the draws consume the main stream exactly as uniform ones do)
  const bool stratified = g.draws == GeneratorSpec::Draws::kStratified;
  std::array<std::vector<int>, 3> slot;  // speed, direction, factor; empty unless stratified
  std::mt19937_64 strata(static_cast<std::uint64_t>(g.seed) ^ 0xD1B54A32D192ED03ull);
  if (stratified) {
    for (std::vector<int>& p : slot) p = SeededPermutation(g.count, &strata);
  }
  const auto draw = [&](int range, int k, const std::pair<double, double>& r) {
    if (!stratified) return Draw(&rng, r.first, r.second);
    const double u = (slot[static_cast<std::size_t>(range)][static_cast<std::size_t>(k)] + Uniform01(&rng)) / g.count;
    return r.first + (r.second - r.first) * u;  // u <= 1: slot <= count - 1 and Uniform01 < 1
  };
  std::vector<JobScenario> out;
  for (int k = 0; k < g.count; ++k) {
    JobScenario js{base, ""};
    Scenario& s = js.scenario;
    if (g.current_kind != GeneratorSpec::Kind::kBase) {
      s.current.kind = static_cast<CurrentParams::Kind>(static_cast<int>(g.current_kind) - 1);
    }
    s.current.speed = draw(0, k, speed);
    s.current.beta_deg = draw(1, k, beta);
    s.nominal.factor = draw(2, k, factor);
    if (has_nominal_vehicle) {
      s.nominal.explicit_vehicle = true;
      s.nominal.vehicle = nominal_vehicle;
    }
    const double jx = Draw(&rng, -g.initial_jitter_m[1], g.initial_jitter_m[1]);
    const double jy = Draw(&rng, -g.initial_jitter_m[1], g.initial_jitter_m[1]);
    s.initial.position += g.initial_offset_m + Eigen::Vector3d(jx, jy, 0.0);
    std::size_t plant = 0;
    if (g.sensor_seeds) s.sensors.seed = static_cast<int>(extra() % 2147483647u);
    if (!plants.empty()) {
      plant =
          std::min(plants.size() - 1, static_cast<std::size_t>(Uniform01(&extra) * static_cast<double>(plants.size())));
      s.vehicle = plants[plant];
    }
    s.name = base.name + "." + (set >= 0 ? std::to_string(set) : std::string()) + "g" + std::to_string(k);
    js.origin = g.base + " with current " + std::string(CurrentParams::kKindNames[static_cast<int>(s.current.kind)]) +
                " V " + FormatFixed(s.current.speed, 3) + " m/s, beta " + FormatFixed(s.current.beta_deg, 1) +
                " deg; nominal " + (has_nominal_vehicle ? g.nominal_vehicle : "x" + FormatFixed(s.nominal.factor, 3)) +
                "; initial position (" + FormatFixed(s.initial.position.x(), 2) + ", " +
                FormatFixed(s.initial.position.y(), 2) + ", " + FormatFixed(s.initial.position.z(), 2) + ") m" +
                (g.sensor_seeds ? "; sensor seed " + std::to_string(s.sensors.seed) : std::string()) +
                (plants.empty() ? std::string() : "; vehicle " + g.vehicles[plant]);
    s.description = js.origin;
    try {
      s.Validate();
    } catch (const ConfigError& e) {
      throw at.Error("draw " + std::to_string(k), std::string("gives an invalid scenario: ") + e.what());
    }
    out.push_back(std::move(js));
  }
  return out;
}

std::vector<JobScenario> ResolveSet(const ScenarioSetSpec& spec, const Location& at, const std::string& base_dir) {
  std::vector<JobScenario> out;
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    out.push_back({ReadScenarioRef(at.At("scenarios").At(i), base_dir, spec.scenarios[i]), spec.scenarios[i]});
  }
  const bool many = spec.generated.size() > 1;
  for (std::size_t k = 0; k < spec.generated.size(); ++k) {
    const Location g_at = many ? at.At("generated").At(k) : at.At("generated");
    std::vector<JobScenario> gen = Generate(spec.generated[k], g_at, base_dir, many ? static_cast<int>(k) : -1);
    out.insert(out.end(), gen.begin(), gen.end());
  }
  std::set<std::string> names;
  for (const JobScenario& s : out) {
    if (!names.insert(s.scenario.name).second) {
      throw at.Error("\"" + s.scenario.name + "\"", "lists the scenario twice (names must be unique)");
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

// finds a numeric field of a gains table by name: its storage and its size (1 for a scalar, N
// for a vector, 0 when the field is not numeric)
class NumericField final : public FieldVisitor {
 public:
  explicit NumericField(std::string name) : name_(std::move(name)) {}
  bool found{false};
  double* data{nullptr};
  int size{0};

 protected:
  void Number(const FieldInfo& f, double* x, const Rule&) override { Hit(f, x, 1); }
  void Integer(const FieldInfo& f, int*, const Rule&) override { Hit(f, nullptr, 0); }
  void Vector(const FieldInfo& f, double* x, int n, const Rule&) override { Hit(f, x, n); }
  void Numbers(const FieldInfo& f, std::vector<double>*, const Rule&, std::size_t) override { Hit(f, nullptr, 0); }
  void NumberMap(const FieldInfo& f, std::map<std::string, double>*, const Rule&, std::size_t) override {
    Hit(f, nullptr, 0);
  }
  void String(const FieldInfo& f, std::string*) override { Hit(f, nullptr, 0); }
  void Strings(const FieldInfo& f, std::vector<std::string>*) override { Hit(f, nullptr, 0); }
  void Boolean(const FieldInfo& f, bool*) override { Hit(f, nullptr, 0); }
  void Enumeration(const FieldInfo& f, int*, const char* const*, int) override { Hit(f, nullptr, 0); }
  void Nested(const FieldInfo& f, const char*, const std::function<void(FieldVisitor&)>&) override {
    Hit(f, nullptr, 0);
  }
  void List(const FieldInfo& f, const char*, const ListAccess&) override { Hit(f, nullptr, 0); }
  void Map(const FieldInfo& f, const char*, const MapAccess&) override { Hit(f, nullptr, 0); }

 private:
  void Hit(const FieldInfo& f, double* x, int n) {
    if (found || name_ != f.name) return;
    found = true;
    data = x;
    size = n;
  }
  std::string name_;
};

// the storage of parameter p in `gains` (located when the job was read)
double* Locate(Gains* gains, const TuneParameter& p) {
  NumericField finder(p.field);
  gains->VisitFields(finder);
  assert(finder.data && p.index < finder.size && "parameters are located when the job is read");
  return finder.data + std::max(0, p.index);
}

TuneParameter ResolveParameter(const ParameterSpec& spec,
                               const Location& at,
                               const std::string& controller,
                               Gains* start) {
  TuneParameter p;
  p.name = spec.name;
  if (!SplitName(p.name, &p.field, &p.index)) {
    throw at.At("name").Error("\"" + p.name + "\"", "must be a gains field, or field[i] for a vector component");
  }
  NumericField finder(p.field);
  start->VisitFields(finder);
  if (!finder.found) throw at.At("name").Error("\"" + p.name + "\"", "is not a field of the " + controller + " gains");
  if (finder.size == 0) throw at.At("name").Error("\"" + p.name + "\"", "is not a numeric field");
  const bool vector = finder.size > 1;
  if (p.index < 0 && vector) {
    throw at.At("name").Error("\"" + p.name + "\"", "is a vector: name one component, e.g. " + p.field + "[0]");
  }
  if (p.index >= 0 && !vector) throw at.At("name").Error("\"" + p.name + "\"", "is a scalar field: drop the index");
  if (p.index >= finder.size) {
    throw at.At("name").Error("\"" + p.name + "\"",
                              "index out of range (the field has " + std::to_string(finder.size) + " components)");
  }
  p.lower = spec.lower;
  p.upper = spec.upper;
  if (!(p.lower < p.upper)) {
    throw at.At("upper").Error(FormatNumber(p.upper), "must be greater than lower (" + FormatNumber(p.lower) + ")");
  }
  p.log = spec.scale == ParameterSpec::Scale::kLog;
  if (p.log && p.lower <= 0) throw at.At("lower").Error(FormatNumber(p.lower), "must be > 0 on a log scale");
  p.start = std::clamp(finder.data[std::max(0, p.index)], p.lower, p.upper);
  return p;
}

void CheckMetric(const Location& at, const std::string& name) {
  if (!FindMetric(name)) throw at.Error("\"" + name + "\"", "unknown metric; known: " + MetricNames());
}

// every rule that needs more than one field, with the scenarios, gains and parameters resolved
TuneJob Resolve(TuneJobFile file,
                const std::string& text,
                const std::string& display_name,
                const std::string& base_dir) {
  const Location root{display_name, ""};
  TuneJob job;
  job.source = display_name;
  job.text = text;
  job.name = file.name;
  CheckOutputStem(root.At("name"), job.name);
  job.description = file.description;
  try {
    job.controller = &FindControllerType(file.controller, "/controller");
  } catch (const ConfigError& e) {
    throw e.Within(display_name, "");
  }
  job.gains_path = file.gains.empty() ? "" : Resolve(base_dir, file.gains);

  // scenario sets first: the start gains are built against the first training scenario
  job.training = ResolveSet(file.training, root.At("training"), base_dir);
  if (job.training.empty()) throw root.At("training").Error("{}", "is an empty scenario set");
  job.validation = ResolveSet(file.validation, root.At("validation"), base_dir);
  const Scenario& first = job.training.front().scenario;
  std::unique_ptr<Gains> start;
  try {
    start = LoadGains(*job.controller, job.gains_path);
    MakeController(*job.controller, std::shared_ptr<const Gains>(start->Clone()), first);
  } catch (const ConfigError& e) {
    throw root.At("gains").Error("\"" + file.gains + "\"", std::string("cannot be loaded: ") + e.what());
  }

  if (file.parameters.empty()) throw root.At("parameters").Error("[]", "must be a non-empty array");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < file.parameters.size(); ++i) {
    const Location at = root.At("parameters").At(i);
    job.parameters.push_back(ResolveParameter(file.parameters[i], at, job.controller->name, start.get()));
    if (!seen.insert(job.parameters.back().name).second) {
      throw at.At("name").Error("\"" + job.parameters.back().name + "\"", "is listed twice");
    }
  }
  job.start_gains = std::move(start);

  job.objective = file.objective;
  for (const auto& [metric, weight] : job.objective.terms)
    CheckMetric(root.At("objective").At("terms").At(metric), metric);
  job.constraints = file.constraints;
  for (std::size_t i = 0; i < job.constraints.size(); ++i) {
    CheckMetric(root.At("constraints").At(i).At("metric"), job.constraints[i].metric);
  }
  job.never_diverge_constraint = file.never_diverge == TuneJobFile::NeverDiverge::kConstraint;
  job.search = file.search;
  job.checkpoint_every = file.checkpoint_every;

  for (std::size_t i = 0; i < file.references.size(); ++i) {
    ReferenceGains r;
    r.label = file.references[i].label;
    r.path = Resolve(base_dir, file.references[i].gains);
    try {
      r.gains = LoadGains(*job.controller, r.path);
      MakeController(*job.controller, r.gains, first);
    } catch (const ConfigError& e) {
      throw root.At("references")
          .At(i)
          .At("gains")
          .Error("\"" + file.references[i].gains + "\"", std::string("cannot be loaded: ") + e.what());
    }
    job.references.push_back(r);
  }

  // the corners of the search box must give valid gains (e.g. a bound below a gain's minimum)
  for (const bool upper : {false, true}) {
    std::vector<double> v;
    for (const TuneParameter& p : job.parameters) v.push_back(upper ? p.upper : p.lower);
    try {
      MakeController(*job.controller, std::shared_ptr<const Gains>(job.GainsWith(v)), first);
    } catch (const ConfigError& e) {
      throw root.At("parameters")
          .Error(upper ? "(every upper bound)" : "(every lower bound)",
                 std::string("the gains at this corner of the search box are invalid: ") + e.what());
    }
  }
  job.file = std::move(file);
  return job;
}

}  // namespace

double TuneParameter::ToValue(double unit) const {
  // the start's own coordinate gives the start exactly: exp(log(x)) is not always x, and a run
  // with noisy sensors and saturating fins can move far on one ulp of a gain
  if (unit == ToUnit(start)) return start;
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

std::vector<JobScenario> ResolveScenarioSet(const ScenarioSetSpec& spec,
                                            const io::Location& at,
                                            const std::string& base_dir) {
  return ResolveSet(spec, at, base_dir);
}

std::string ResolveReference(const std::string& base_dir, const std::string& ref) { return Resolve(base_dir, ref); }

void CheckOutputStem(const io::Location& at, const std::string& name) {
  if (name.empty() || name.find_first_of("/\\ ") != std::string::npos) {
    throw at.Error("\"" + name + "\"", "must be a non-empty file stem without slashes or spaces");
  }
}

const char* AggregateName(Aggregate a) { return kAggregateNames[static_cast<std::size_t>(a)]; }

double TuneMetric(const Metrics& m, const std::string& name, double t_end) {
  const MetricInfo* info = FindMetric(name);
  assert(info && "metric names are checked when the job is read");
  if (name == "settling_time" && std::isnan(m.settling_time)) return t_end;  // still outside the band at the end
  return info->Of(m);
}

std::vector<double> TuneJob::Values(const std::vector<double>& unit_x) const {
  assert(unit_x.size() == parameters.size());
  std::vector<double> v(parameters.size());
  for (std::size_t i = 0; i < parameters.size(); ++i) v[i] = parameters[i].ToValue(unit_x[i]);
  return v;
}

std::unique_ptr<Gains> TuneJob::GainsWith(const std::vector<double>& values) const {
  assert(values.size() == parameters.size());
  std::unique_ptr<Gains> g = start_gains->Clone();
  for (std::size_t i = 0; i < parameters.size(); ++i) *Locate(g.get(), parameters[i]) = values[i];
  return g;
}

TuneJob LoadTuneJob(const std::string& path) {
  return ParseTuneJob(io::ReadTextFile(path, "the tuning job"), path, fs::path(path).parent_path().string());
}

TuneJob ParseTuneJob(const std::string& text, const std::string& display_name, const std::string& base_dir_in) {
  const std::string base_dir = base_dir_in.empty() ? "." : base_dir_in;
  const io::Json doc = io::ParseJson(text, display_name);
  TuneJobFile file;
  io::ReadStruct(doc, {display_name, ""}, &file);
  try {
    file.search.Validate();
  } catch (const ConfigError& e) {
    throw e.Within(display_name, "/search");
  }
  return Resolve(std::move(file), text, display_name, base_dir);
}

std::string FieldReferenceMarkdown() {
  return io::FieldDocs("Tuning jobs (`auvtune tune JOB.json`, `configs/tune/*.json`)",
                       "A job names the controller and its starting gains, the gains searched, the training and "
                       "validation scenarios, the objective, the constraints and the search. Paths are relative to "
                       "the job file.",
                       TuneJobFile{});
}

}  // namespace auv::tuner
