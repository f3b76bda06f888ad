#pragma once
/// @file scenario_set.hpp
/// Scenario sets: scenarios listed by file or embedded name and scenarios generated as seeded
/// variations of a base (current, nominal-model factor, initial offset, sensor seeds, plants).
/// Tuning jobs (training, validation), campaigns and `auvtune evaluate` read the same
/// ScenarioSetSpec, and the same spec gives the same draws to every caller: they depend only on
/// the seeds (common random numbers).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "auv/fields.hpp"
#include "auv/io/field_io.hpp"
#include "auv/scenario.hpp"

namespace auv::eval {

/// A seeded set of variations of a base scenario.
struct GeneratorSpec {
  enum class Kind { kBase, kNone, kConstant, kCosine };
  static constexpr std::array<const char*, 4> kKindNames{"base", "none", "constant", "cosine"};
  /// uniform: each range drawn independently; stratified: a Latin hypercube, each of the count
  /// equal slices of every range holding exactly one draw (a small set spans its ranges)
  enum class Draws { kUniform, kStratified };
  static constexpr std::array<const char*, 2> kDrawsNames{"uniform", "stratified"};
  static constexpr int kMaxCount = 100000;

  std::string base;  // scenario file or embedded name
  int count{8};
  int seed{1};
  Draws draws{Draws::kUniform};
  Kind current_kind{Kind::kBase};
  Eigen::Vector2d current_speed{NAN, NAN};          // m/s, [lo, hi]; unset: the base's speed
  Eigen::Vector2d current_beta_deg{NAN, NAN};       // deg, [lo, hi]; unset: the base's direction
  Eigen::Vector2d nominal_factor{NAN, NAN};         // -, [lo, hi]; unset: the base's factor
  std::string nominal_vehicle;                      // a vehicle file the controllers believe (e.g. a fitted one)
  Eigen::Vector3d initial_offset_m{0.0, 0.0, 0.0};  // m, added to the base's initial position
  Eigen::Vector2d initial_jitter_m{0.0, 0.0};       // m, [0, j]: uniform in [-j, j] on x and y
  bool sensor_seeds{false};                         // each draw its own sensor-noise seed
  std::vector<std::string> vehicles;                // plants, one drawn uniformly per draw

  void VisitFields(FieldVisitor& v) {
    v.Text("base", &base, "the scenario varied (file, relative to the job, or embedded name)", Presence::kRequired);
    v.Field("count", &count, Closed(1, kMaxCount), "-", "scenarios drawn (a limit of 100000 per generator)");
    v.Field("seed", &seed, Closed(0, 2147483647), "-", "seed of the draws (std::mt19937_64)");
    v.Choice("draws",
             &draws,
             kDrawsNames,
             "how the ranges are sampled (uniform: independently; stratified: a Latin hypercube over current_speed, "
             "current_beta_deg and nominal_factor, one draw in each of count equal slices of each range)");
    v.Choice("current_kind", &current_kind, kKindNames, "current model of the draws (base: the base's)");
    v.Field("current_speed",
            &current_speed,
            OrUnset(NonNegative()),
            "m/s",
            "[lo, hi] of V_max (cosine) or the constant speed (unset: the base's)");
    v.Field("current_beta_deg",
            &current_beta_deg,
            OrUnset(Closed(-360.0, 360.0)),
            "deg",
            "[lo, hi] of the current direction beta_c (unset: the base's)");
    v.Field("nominal_factor",
            &nominal_factor,
            OrUnset(Positive()),
            "-",
            "[lo, hi] of the nominal-model factor (unset: the base's; not with nominal_vehicle)");
    v.Text("nominal_vehicle", &nominal_vehicle, "vehicle file the controllers believe (e.g. `auvtune fit` output)");
    v.Field("initial_offset_m", &initial_offset_m, AnyFinite(), "m", "added to the base's initial position");
    v.Field("initial_jitter_m",
            &initial_jitter_m,
            NonNegative(),
            "m",
            "[0, j]: a uniform offset in [-j, j] on x and y of each draw");
    v.Flag("sensor_seeds", &sensor_seeds, "draw a sensor-noise seed per scenario (the base's sensors must be on)");
    v.Texts("vehicles",
            &vehicles,
            "vehicle files (relative to the job) the plant of each draw is drawn from, uniformly (empty: the base's)");
  }
};

/// Scenarios given by name and/or generated.
struct ScenarioSetSpec {
  std::vector<std::string> scenarios;
  std::vector<GeneratorSpec> generated;

  void VisitFields(FieldVisitor& v) {
    v.Texts("scenarios", &scenarios, "scenario files (relative to the job) or embedded names");
    v.Objects("generated",
              &generated,
              "Scenario generator (`generated`)",
              "seeded variations of a base scenario",
              Presence::kOptional,
              true);
  }
};

/// A named scenario of a set, with where it came from.
struct SetScenario {
  Scenario scenario;
  std::string origin;  // file path, or the generator's draw ("V_max 0.53 m/s, beta 127 deg, ...")
};

/// The scenarios of a set: the listed files, then each generator's draws (common to every caller
/// that gives the same spec: the draws depend only on the seeds). `at` locates errors; relative
/// paths resolve against `base_dir`. Throws ConfigError.
std::vector<SetScenario> ResolveScenarioSet(const ScenarioSetSpec& spec,
                                            const io::Location& at,
                                            const std::string& base_dir);
/// A file referenced from a job or campaign: relative to `base_dir` when it exists there, else as
/// given (embedded names).
std::string ResolveReference(const std::string& base_dir, const std::string& ref);
/// Throws (at `at`) unless `name` can be an output file stem: non-empty, without slashes or spaces.
void CheckOutputStem(const io::Location& at, const std::string& name);

}  // namespace auv::eval
