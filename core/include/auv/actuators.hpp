#pragma once
/// @file actuators.hpp
/// The actuators between the controller and the plant: a thruster with a thrust range and a
/// first-order lag, and stern planes (pitch) and rudders (yaw) whose moments and side forces grow
/// with the square of the surge speed, with angle and rate limits and a first-order servo lag.
/// Physics of the plant (the controllers' own clip options are part of their laws). Off by
/// default: the paper's plant applies the commanded input exactly.
///
/// Over a control period [t_k, t_k + t_1) the commands are held; each actuator follows
///   x_dot = clip((c - x) / T, -rate, rate)     (T = 0: x = c at once, within the rate limit),
/// evaluated in closed form at any time inside the period (a ramp at the rate limit, then the
/// exponential), so the plant's RK4 stages see the actuator's own trajectory without extra states.
/// Forces and moments: X = thrust, M = M_delta u|u| delta_s, Z = Z_delta u|u| delta_s,
/// N = N_delta u|u| delta_r, Y = Y_delta u|u| delta_r. The commanded fin angles come from the
/// controller's moments by the inverse of the same law at the measured surge speed:
///   delta_c = tau / (coefficient u_a |u_a|),  u_a = max(u, allocation_speed).

#include <Eigen/Core>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "auv/fields.hpp"
#include "auv/state.hpp"

namespace auv {

struct ActuatorParams {
  bool enabled{false};             // false: the plant applies the controller's input as commanded
  double thrust_min{-20.0};        // N, lowest thrust (negative: astern)
  double thrust_max{20.0};         // N, highest thrust
  double thrust_time_constant{0};  // s, first-order lag of the thrust (0: none)
  double fin_pitch_moment{-6.15};  // N m / (m/s)^2 / rad, M_delta: pitch moment per u|u| per stern-plane radian
  double fin_heave_force{-9.64};   // N / (m/s)^2 / rad, Z_delta: heave force per u|u| per stern-plane radian
  double fin_yaw_moment{-6.15};    // N m / (m/s)^2 / rad, N_delta: yaw moment per u|u| per rudder radian
  double fin_sway_force{9.64};     // N / (m/s)^2 / rad, Y_delta: sway force per u|u| per rudder radian
  double fin_max_deg{13.6};        // deg, fin angle limit
  double fin_rate_max_deg{30.0};   // deg/s, fin rate limit
  double fin_time_constant{0.1};   // s, first-order servo lag (0: none)
  double allocation_speed{0.5};    // m/s, surge speed floor of the fin allocation

  /// Throws ConfigError naming the field (limits, time constants, non-zero moment coefficients).
  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Flag("enabled", &enabled, "model the thruster and the fins between controller and plant");
    v.Field("thrust_min", &thrust_min, AnyFinite(), "N", "lowest thrust (negative: astern)");
    v.Field("thrust_max", &thrust_max, AnyFinite(), "N", "highest thrust (> thrust_min)");
    v.Field("thrust_time_constant", &thrust_time_constant, NonNegative(), "s", "first-order thrust lag (0: none)");
    v.Field("fin_pitch_moment",
            &fin_pitch_moment,
            AnyFinite(),
            "N m s^2/m^2/rad",
            "M_delta: pitch moment = M_delta u|u| delta_s (non-zero)");
    v.Field(
        "fin_heave_force", &fin_heave_force, AnyFinite(), "N s^2/m^2/rad", "Z_delta: heave force of the stern planes");
    v.Field("fin_yaw_moment",
            &fin_yaw_moment,
            AnyFinite(),
            "N m s^2/m^2/rad",
            "N_delta: yaw moment = N_delta u|u| delta_r (non-zero)");
    v.Field("fin_sway_force", &fin_sway_force, AnyFinite(), "N s^2/m^2/rad", "Y_delta: sway force of the rudders");
    v.Field("fin_max_deg", &fin_max_deg, Open(0.0, 90.0), "deg", "fin angle limit");
    v.Field("fin_rate_max_deg", &fin_rate_max_deg, Positive(), "deg/s", "fin rate limit");
    v.Field("fin_time_constant", &fin_time_constant, NonNegative(), "s", "first-order servo lag (0: none)");
    v.Field(
        "allocation_speed", &allocation_speed, Positive(), "m/s", "u floor when fin angles are computed from moments");
  }
};

/// One first-order lag with a rate limit over one period with its command held (closed form).
class RateLimitedLag {
 public:
  /// From the value x0 toward the command c over a period of length `period`: time constant
  /// T >= 0, rate limit > 0 (may be inf). Evaluates the values at the period's middle and end
  /// (the integrator's stage times): without a ramp from the exponential's decay over half and
  /// the whole period, computed once for a given T and period.
  void Start(double x0, double c, double T, double rate, double period);
  /// CAUTION: hot loop. The value s >= 0 after the start.
  double At(double s) const;
  double start() const { return start_; }    // At(0)
  double middle() const { return middle_; }  // At(period / 2)
  double end() const { return end_; }        // At(period)
  double command() const { return c_; }

 private:
  double x0_{0}, c_{0}, T_{0}, rate_{std::numeric_limits<double>::infinity()};
  double sign_{0};      // direction of the ramp
  double ramp_end_{0};  // s, end of the rate-limited ramp
  double x1_{0};        // value at the ramp's end
  double start_{0}, middle_{0}, end_{0};
  // exp(-(period / 2) / T) and exp(-period / T) for the T and period they were computed for
  double decay_T_{-1}, decay_period_{-1}, decay_middle_{0}, decay_end_{0};
};

// inline: three calls per control step
inline void RateLimitedLag::Start(double x0, double c, double T, double rate, double period) {
  assert(T >= 0 && rate > 0 && period > 0);
  x0_ = x0;
  c_ = c;
  T_ = T;
  rate_ = rate;
  const double e0 = c - x0;
  sign_ = e0 > 0 ? 1.0 : (e0 < 0 ? -1.0 : 0.0);
  // the lag's own rate |e| / T exceeds the limit until |e| = rate T: a ramp at the limit first
  const double knee = rate * T;
  ramp_end_ = std::abs(e0) > knee ? (std::abs(e0) - knee) / rate : 0.0;
  x1_ = ramp_end_ > 0.0 ? x0 + sign_ * rate * ramp_end_ : x0;
  start_ = T == 0.0 && ramp_end_ == 0.0 ? c : x0;  // At(0)
  if (ramp_end_ > 0.0 || T == 0.0) {
    middle_ = At(0.5 * period);
    end_ = At(period);
    return;
  }
  // no ramp: c + (x0 - c) exp(-s / T), the exponentials the same every period
  if (T != decay_T_ || period != decay_period_) {
    decay_T_ = T;
    decay_period_ = period;
    decay_middle_ = std::exp(-(0.5 * period) / T);
    decay_end_ = std::exp(-period / T);
  }
  middle_ = c + (x1_ - c) * decay_middle_;
  end_ = c + (x1_ - c) * decay_end_;
}

/// The actuators' state across periods. Reset() before a run; per period: Command(), then ForceAt()
/// for any time inside the period, then Advance().
class Actuators {
 public:
  explicit Actuators(const ActuatorParams& params);

  void Reset();
  /// Starts a period of length `period` from the controller's input and the measured surge speed.
  void Command(const Input& tau, double u_measured, double period);
  /// CAUTION: hot loop. The applied force s seconds into the period at the true surge speed u.
  BodyForce ForceAt(double s, double u) const;
  /// Moves the state to the end of the period.
  void Advance();

  /// thrust (N), delta_s, delta_r (rad) at the start of the current period.
  double thrust() const { return thrust_; }
  double delta_s() const { return delta_s_; }
  double delta_r() const { return delta_r_; }
  /// Whether the current command exceeds a limit (thrust range, fin angle) or a fin rate limit
  /// binds during the period.
  bool thrust_saturated() const { return thrust_saturated_; }
  bool pitch_fin_saturated() const { return pitch_saturated_; }
  bool yaw_fin_saturated() const { return yaw_saturated_; }

  const ActuatorParams& params() const { return p_; }
  /// True when the fins apply sway or heave forces (the vehicle model then takes its extended form).
  bool side_forces() const { return p_.enabled && (p_.fin_heave_force != 0.0 || p_.fin_sway_force != 0.0); }

 private:
  ActuatorParams p_;
  double fin_max_, fin_rate_, period_{0};
  bool first_{true};
  double thrust_{0}, delta_s_{0}, delta_r_{0};
  bool thrust_saturated_{false}, pitch_saturated_{false}, yaw_saturated_{false};
  RateLimitedLag thrust_lag_, pitch_lag_, yaw_lag_;
};

}  // namespace auv
