#pragma once
/// @file sensors.hpp
/// The sensors: what the controller measures (Measurement, controller.hpp) made from the plant's
/// true state. Noise-free by default (SPEC D: position, attitude, ground velocity, surge speed,
/// body rates); with a sensor model, every channel gets seeded white noise, a bias and optional
/// outliers, the whole measurement may arrive k control periods late, and position fixes may come
/// at a lower rate (held between fixes).

#include <Eigen/Core>
#include <vector>

#include "auv/controller.hpp"
#include "auv/fields.hpp"
#include "auv/plant.hpp"
#include "auv/random.hpp"
#include "auv/state.hpp"

namespace auv {

/// Builds the measurement from the true state and its derivative (noise-free sensors); only the
/// position rows of `xdot` (the ground velocity) are used.
Measurement Measure(const State& x, const State& xdot);
/// The same from the state and the ground velocity eta_1_dot.
Measurement Measure(const State& x, const Eigen::Vector3d& ground_velocity);
/// The same from the plant's drift at x (its ground velocity and attitude trigonometry).
Measurement Measure(const State& x, const PlantDrift& drift);

/// Noise of one group of channels: each reading is value + bias + sigma n (n standard normal), and
/// with probability outlier_rate an extra +-outlier_size sigma (random sign).
struct ChannelNoise {
  double sigma{0.0};          // white-noise standard deviation (channel unit)
  double bias{0.0};           // constant offset (channel unit)
  double outlier_rate{0.0};   // -, probability that a reading is an outlier
  double outlier_size{20.0};  // -, outlier offset in sigmas

  void VisitFields(FieldVisitor& v) {
    v.Field("sigma", &sigma, NonNegative(), "channel unit", "white-noise standard deviation");
    v.Field("bias", &bias, AnyFinite(), "channel unit", "constant offset");
    v.Field("outlier_rate", &outlier_rate, Closed(0.0, 1.0), "-", "probability that a reading is an outlier");
    v.Field("outlier_size", &outlier_size, NonNegative(), "-", "outlier offset in sigmas (random sign)");
  }
};

/// The sensor model of a scenario (`sensors`). Off by default.
struct SensorParams {
  bool enabled{false};
  ChannelNoise position;            // m: x, y, z
  ChannelNoise attitude_deg;        // deg: theta, psi
  ChannelNoise velocity;            // m/s: the NED ground velocity
  ChannelNoise surge;               // m/s: u
  ChannelNoise rates;               // rad/s: q, r
  int latency_steps{0};             // control periods between a reading and its use
  double position_fix_period{0.0};  // s, position fixes every this long, held between (0: every step)
  int seed{1};                      // seed of the noise

  /// Throws ConfigError naming the field; `control_period` (s): the fix period must be a whole
  /// number of control periods.
  void Validate(double control_period) const;

  void VisitFields(FieldVisitor& v) {
    v.Flag("enabled", &enabled, "measure through this model (false: perfect sensors)");
    v.Object("position", &position, "Sensor channel noise (`sensors/position`, ...)", "x, y, z (m)");
    v.Object("attitude_deg", &attitude_deg, "Sensor channel noise (`sensors/position`, ...)", "theta, psi (deg)");
    v.Object("velocity", &velocity, "Sensor channel noise (`sensors/position`, ...)", "ground velocity (m/s)");
    v.Object("surge", &surge, "Sensor channel noise (`sensors/position`, ...)", "surge speed u (m/s)");
    v.Object("rates", &rates, "Sensor channel noise (`sensors/position`, ...)", "q, r (rad/s)");
    v.Field("latency_steps", &latency_steps, Closed(0, 1000), "-", "control periods between a reading and its use");
    v.Field("position_fix_period",
            &position_fix_period,
            NonNegative(),
            "s",
            "position fixes every this long, held in between (0: every control step)");
    v.Field("seed", &seed, Closed(0, 2147483647), "-", "seed of the sensor noise");
  }
};

/// The sensors of one run. Reset() before the run, then one Read() per control step, in order.
/// Never allocates after Reset().
class Sensors {
 public:
  Sensors(const SensorParams& params, double control_period);

  void Reset();
  /// CAUTION: hot loop. The measurement the controller gets at this step, from the true state and
  /// the plant's drift at it (valid until the next Read).
  const Measurement& Read(const State& x, const PlantDrift& drift);

 private:
  // a channel's noise in the state's units (degrees converted), and whether it has any
  struct ChannelError {
    bool active{false};
    double bias{0}, sigma{0}, outlier_rate{0}, outlier{0};  // outlier: the offset's magnitude
  };
  static ChannelError ErrorOf(const ChannelNoise& n, double scale);
  // the error of one reading of a channel (bias, white noise, outlier)
  double Error(const ChannelError& c);

  SensorParams p_;
  ChannelError position_, attitude_, velocity_, surge_, rates_;
  long fix_every_{1};  // control steps between position fixes
  Rng rng_;
  long step_{0};
  Eigen::Vector3d last_fix_{Eigen::Vector3d::Zero()};
  std::vector<Measurement> ring_;  // latency_steps + 1 readings
};

}  // namespace auv
