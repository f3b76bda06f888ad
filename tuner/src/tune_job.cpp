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
  eval::CheckOutputStem(root.At("name"), job.name);
  job.description = file.description;
  try {
    job.controller = &FindControllerType(file.controller, "/controller");
  } catch (const ConfigError& e) {
    throw e.Within(display_name, "");
  }
  job.gains_path = file.gains.empty() ? "" : eval::ResolveReference(base_dir, file.gains);

  // scenario sets first: the start gains are built against the first training scenario
  job.training = eval::ResolveScenarioSet(file.training, root.At("training"), base_dir);
  if (job.training.empty()) throw root.At("training").Error("{}", "is an empty scenario set");
  job.validation = eval::ResolveScenarioSet(file.validation, root.At("validation"), base_dir);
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
    r.path = eval::ResolveReference(base_dir, file.references[i].gains);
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
