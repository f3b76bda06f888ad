#pragma once
/// @file excitation.hpp
/// Identification manoeuvres (`auvtune excite`): open-loop speed steps, zig-zags in yaw and pitch
/// and chirps, run on a scenario's plant, plus seeded sensor noise and outliers on the log.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "auv/controller.hpp"
#include "auv/fields.hpp"
#include "auv/scenario.hpp"
#include "auv/simulator.hpp"

namespace auv::fitter {

/// The input sequence. tau_1 is a staircase through the levels
/// tau1_min + {0.5, 1, 0, 0.75, 0.25} (tau1_max - tau1_min), one level per `surge_step_period`.
/// tau_3 is a yaw zig-zag: +yaw_moment until psi exceeds psi(0) + yaw_switch_deg, then -yaw_moment
/// until psi is below psi(0) - yaw_switch_deg, and so on; tau_2 is the same in pitch about theta = 0.
/// A linear chirp from chirp_f0 to chirp_f1 over chirp_period (repeated), of amplitude
/// chirp_amplitude, is added to tau_2 and tau_3 (in quadrature).
struct ExcitationParams {
  double duration{120.0};          // s, length of the manoeuvre
  double tau1_min{80.0};           // N, lowest surge force
  double tau1_max{600.0};          // N, highest surge force
  double surge_step_period{25.0};  // s, time on each surge level
  double yaw_moment{20.0};         // N m, yaw zig-zag amplitude (0: off)
  double yaw_switch_deg{25.0};     // deg, heading deviation that reverses the yaw moment
  double pitch_moment{120.0};      // N m, pitch zig-zag amplitude (0: off)
  double pitch_switch_deg{12.0};   // deg, pitch that reverses the pitch moment
  double chirp_amplitude{10.0};    // N m, chirp added to tau_2 and tau_3 (0: off)
  double chirp_f0{0.02};           // Hz, chirp start frequency
  double chirp_f1{0.5};            // Hz, chirp end frequency
  double chirp_period{40.0};       // s, chirp sweep length (repeats)

  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Field("duration", &duration, Positive(), "s", "length of the manoeuvre");
    v.Field("tau1_min", &tau1_min, AnyFinite(), "N", "lowest surge force of the staircase");
    v.Field("tau1_max", &tau1_max, AnyFinite(), "N", "highest surge force of the staircase (>= tau1_min)");
    v.Field("surge_step_period", &surge_step_period, Positive(), "s", "time on each surge level");
    v.Field("yaw_moment", &yaw_moment, NonNegative(), "N m", "yaw zig-zag moment amplitude (0: off)");
    v.Field("yaw_switch_deg", &yaw_switch_deg, Open(0.0, 180.0), "deg", "heading deviation reversing the yaw moment");
    v.Field("pitch_moment", &pitch_moment, NonNegative(), "N m", "pitch zig-zag moment amplitude (0: off)");
    v.Field("pitch_switch_deg", &pitch_switch_deg, Open(0.0, 60.0), "deg", "pitch reversing the pitch moment");
    v.Field("chirp_amplitude", &chirp_amplitude, NonNegative(), "N m", "chirp added to tau_2 and tau_3 (0: off)");
    v.Field("chirp_f0", &chirp_f0, Positive(), "Hz", "chirp start frequency");
    v.Field("chirp_f1", &chirp_f1, Positive(), "Hz", "chirp end frequency");
    v.Field("chirp_period", &chirp_period, Positive(), "s", "chirp sweep length (repeats)");
  }
};

/// Sensor model applied to a log after the run: x_logged = x_true + bias + white noise, and a
/// fraction of state cells replaced by outliers x_true + bias +- outlier_size sigma (random sign).
/// Attitude noise and bias act on theta and psi, rate noise on q and r, velocity noise on u, v, w.
struct SensorNoise {
  double position_sigma{0.0};      // m, white noise on x, y, z
  double attitude_sigma_deg{0.0};  // deg, white noise on theta, psi
  double velocity_sigma{0.0};      // m/s, white noise on u, v, w
  double rate_sigma{0.0};          // rad/s, white noise on q, r
  double position_bias{0.0};       // m, constant bias on x, y, z
  double attitude_bias_deg{0.0};   // deg, constant bias on theta, psi
  double velocity_bias{0.0};       // m/s, constant bias on u, v, w
  double rate_bias{0.0};           // rad/s, constant bias on q, r
  double outlier_fraction{0.0};    // -, probability that a state cell is an outlier
  double outlier_size{20.0};       // -, outlier offset in units of the channel's sigma
  int seed{1};                     // -, seed of the std::mt19937_64 noise generator

  void Validate() const;
  bool active() const;

  void VisitFields(FieldVisitor& v) {
    v.Field("position_sigma", &position_sigma, NonNegative(), "m", "white noise on x, y, z");
    v.Field("attitude_sigma_deg", &attitude_sigma_deg, NonNegative(), "deg", "white noise on theta, psi");
    v.Field("velocity_sigma", &velocity_sigma, NonNegative(), "m/s", "white noise on u, v, w");
    v.Field("rate_sigma", &rate_sigma, NonNegative(), "rad/s", "white noise on q, r");
    v.Field("position_bias", &position_bias, AnyFinite(), "m", "constant bias on x, y, z");
    v.Field("attitude_bias_deg", &attitude_bias_deg, AnyFinite(), "deg", "constant bias on theta, psi");
    v.Field("velocity_bias", &velocity_bias, AnyFinite(), "m/s", "constant bias on u, v, w");
    v.Field("rate_bias", &rate_bias, AnyFinite(), "rad/s", "constant bias on q, r");
    v.Field(
        "outlier_fraction", &outlier_fraction, Closed(0.0, 1.0), "-", "probability that a state cell is an outlier");
    v.Field("outlier_size", &outlier_size, NonNegative(), "-", "outlier offset in channel sigmas (random sign)");
    v.Field("seed", &seed, Closed(0, 2147483647), "-", "seed of the noise generator (std::mt19937_64)");
  }
};

/// An excitation job: the manoeuvre and the sensor model (configs/excite/*.json).
struct ExcitationConfig {
  std::string description;  // free text
  ExcitationParams manoeuvre;
  SensorNoise noise;

  /// Validates both parts (paths /manoeuvre/..., /noise/...).
  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Text("description", &description, "free text");
    v.Object("manoeuvre", &manoeuvre, "Excitation manoeuvre (`manoeuvre`)", "the input sequence");
    v.Object("noise", &noise, "Sensor noise (`noise`)", "the sensor model applied to the log");
  }
};

/// The open-loop manoeuvre as a Controller (it measures only theta and psi, for the zig-zags).
class ExcitationController : public Controller {
 public:
  ExcitationController(const ExcitationParams& params, double period);
  std::string name() const override { return "excitation"; }
  void Reset() override;
  void Compute(double t, const Measurement& m, const Reference& ref, Input* tau) override;

 private:
  ExcitationParams p_;
  bool first_{true};
  double psi0_{0.0};        // rad, heading at t = 0 (zig-zag centre)
  double yaw_sign_{1.0};    // current sign of the yaw moment
  double pitch_sign_{1.0};  // current sign of the pitch moment
};

/// Runs the manoeuvre on the scenario's plant (its vehicle, current, initial state and control
/// period; duration from `params`; the trajectory only fills the x_d columns and the error bound is
/// off), logging every control step into `log`. Returns the simulator's rollout (its outcome).
RolloutResult RunExcitation(const Scenario& scenario,
                            const ExcitationParams& params,
                            Log* log,
                            const std::function<void(double)>& progress = {});

/// Adds `noise` to the state columns of a log in place (deterministic for a given seed).
/// Returns the number of outlier cells.
long AddSensorNoise(const SensorNoise& noise, Log* log);

}  // namespace auv::fitter
