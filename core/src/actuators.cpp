#include "auv/actuators.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "auv/angles.hpp"

namespace auv {

void ActuatorParams::Validate() const {
  ActuatorParams copy = *this;
  CheckFieldRules(copy, "actuators");
  if (!(thrust_max > thrust_min)) {
    throw ConfigError(
        "", "/thrust_max", FormatNumber(thrust_max), "must be > thrust_min = " + FormatNumber(thrust_min), "actuators");
  }
  if (enabled && fin_pitch_moment == 0.0) {
    throw ConfigError(
        "", "/fin_pitch_moment", "0", "must be non-zero: the stern planes make the pitch moment", "actuators");
  }
  if (enabled && fin_yaw_moment == 0.0) {
    throw ConfigError("", "/fin_yaw_moment", "0", "must be non-zero: the rudders make the yaw moment", "actuators");
  }
}

double RateLimitedLag::At(double s) const {
  if (s <= 0.0) return T_ == 0.0 && ramp_end_ == 0.0 ? c_ : x0_;  // no lag, no ramp: at once
  if (s < ramp_end_) return x0_ + sign_ * rate_ * s;
  if (T_ == 0.0) return c_;
  return c_ + (x1_ - c_) * std::exp(-(s - ramp_end_) / T_);
}

Actuators::Actuators(const ActuatorParams& params) : p_(params) {
  p_.Validate();
  fin_max_ = DegToRad(p_.fin_max_deg);
  fin_rate_ = DegToRad(p_.fin_rate_max_deg);
  Reset();
}

void Actuators::Reset() {
  first_ = true;
  thrust_ = delta_s_ = delta_r_ = 0.0;
  thrust_saturated_ = pitch_saturated_ = yaw_saturated_ = false;
}

void Actuators::Command(const Input& tau, double u_measured, double period) {
  period_ = period;
  const double ua = std::max(u_measured, p_.allocation_speed);
  const double q = ua * ua;
  const double thrust_c = std::clamp(tau[0], p_.thrust_min, p_.thrust_max);
  const double ds_raw = tau[1] / (p_.fin_pitch_moment * q), dr_raw = tau[2] / (p_.fin_yaw_moment * q);
  const double ds_c = std::clamp(ds_raw, -fin_max_, fin_max_), dr_c = std::clamp(dr_raw, -fin_max_, fin_max_);
  // the thruster starts at its first command (as if it had been holding it); the fins at 0
  if (first_) thrust_ = thrust_c;
  first_ = false;
  const double inf = std::numeric_limits<double>::infinity();
  thrust_lag_.Start(thrust_, thrust_c, p_.thrust_time_constant, inf, period);
  pitch_lag_.Start(delta_s_, ds_c, p_.fin_time_constant, fin_rate_, period);
  yaw_lag_.Start(delta_r_, dr_c, p_.fin_time_constant, fin_rate_, period);
  // saturated: the command is clipped, or the rate limit binds for part of the period
  const double knee = fin_rate_ * p_.fin_time_constant;
  thrust_saturated_ = thrust_c != tau[0];
  pitch_saturated_ = ds_c != ds_raw || std::abs(ds_c - delta_s_) > knee;
  yaw_saturated_ = dr_c != dr_raw || std::abs(dr_c - delta_r_) > knee;
}

BodyForce Actuators::ForceAt(double s, double u) const {
  const double q = u * std::abs(u);
  // the integrator's stages at the period's start, middle and end (s = (t + h/2) - t may differ
  // from h/2 in the last bit) take the values Start evaluated; any other time the closed form
  const double tol = 1e-9 * period_;
  double thrust, ds, dr;
  if (s <= 0.0) {
    thrust = thrust_lag_.start();
    ds = pitch_lag_.start();
    dr = yaw_lag_.start();
  } else if (std::abs(s - 0.5 * period_) <= tol) {
    thrust = thrust_lag_.middle();
    ds = pitch_lag_.middle();
    dr = yaw_lag_.middle();
  } else if (std::abs(s - period_) <= tol) {
    thrust = thrust_lag_.end();
    ds = pitch_lag_.end();
    dr = yaw_lag_.end();
  } else {
    thrust = thrust_lag_.At(s);
    ds = pitch_lag_.At(s);
    dr = yaw_lag_.At(s);
  }
  BodyForce f;
  f << thrust, p_.fin_sway_force * q * dr, p_.fin_heave_force * q * ds, p_.fin_pitch_moment * q * ds,
      p_.fin_yaw_moment * q * dr;
  return f;
}

void Actuators::Advance() {
  thrust_ = thrust_lag_.end();
  delta_s_ = pitch_lag_.end();
  delta_r_ = yaw_lag_.end();
}

}  // namespace auv
