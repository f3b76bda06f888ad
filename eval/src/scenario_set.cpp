#include "auv/eval/scenario_set.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <random>
#include <set>

#include "auv/config_io.hpp"
#include "auv/random.hpp"

namespace auv::eval {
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
std::vector<SetScenario> Generate(const GeneratorSpec& g, const Location& at, const std::string& base_dir, int set) {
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
  std::vector<SetScenario> out;
  for (int k = 0; k < g.count; ++k) {
    SetScenario js{base, ""};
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

std::vector<SetScenario> ResolveSet(const ScenarioSetSpec& spec, const Location& at, const std::string& base_dir) {
  std::vector<SetScenario> out;
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    out.push_back({ReadScenarioRef(at.At("scenarios").At(i), base_dir, spec.scenarios[i]), spec.scenarios[i]});
  }
  const bool many = spec.generated.size() > 1;
  for (std::size_t k = 0; k < spec.generated.size(); ++k) {
    const Location g_at = many ? at.At("generated").At(k) : at.At("generated");
    std::vector<SetScenario> gen = Generate(spec.generated[k], g_at, base_dir, many ? static_cast<int>(k) : -1);
    out.insert(out.end(), gen.begin(), gen.end());
  }
  std::set<std::string> names;
  for (const SetScenario& s : out) {
    if (!names.insert(s.scenario.name).second) {
      throw at.Error("\"" + s.scenario.name + "\"", "lists the scenario twice (names must be unique)");
    }
  }
  return out;
}

}  // namespace

std::vector<SetScenario> ResolveScenarioSet(const ScenarioSetSpec& spec,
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

}  // namespace auv::eval
