#include "auv/los_pid.hpp"

#include <algorithm>
#include <cmath>

#include "auv/angles.hpp"
#include "auv/rotation.hpp"

namespace auv {

void LosPidGains::Validate() const {
  LosPidGains copy = *this;
  CheckFieldRules(copy, "los_pid gains");
  if (!(u_min < u_max)) {
    throw ConfigError("", "/u_min", FormatNumber(u_min), "must be < u_max = " + FormatNumber(u_max), "los_pid gains");
  }
}

LosPidController::LosPidController(const LosPidGains& gains, const VehicleParams& nominal, double period)
    : Controller(period), gains_(gains), nominal_(nominal) {
  gains_.Validate();
}

void LosPidController::Reset() {
  int_u_ = int_theta_ = int_psi_ = int_ye_ = int_ze_ = 0.0;
  s_e_ = y_e_ = z_e_ = u_c_ = psi_c_ = theta_c_ = 0.0;
}

void LosPidController::Compute(double, const Measurement& m, const Reference& ref, Input* tau) {
  const LosPidGains& g = gains_;
  const double dt = period();

  // path-tangential frame of the reference point
  // (psi_p, theta_p) = the heading and pitch of eta_1d_dot; R(theta_p, psi_p) from its components
  const Eigen::Vector3d& vd = ref.velocity;
  const double horiz = std::sqrt(vd.x() * vd.x() + vd.y() * vd.y());
  const double speed = std::sqrt(horiz * horiz + vd.z() * vd.z());
  const double psi_p = std::atan2(vd.y(), vd.x());
  const double theta_p = -std::atan2(vd.z(), horiz);
  AttitudeTrig tangent;  // level, north (the angles 0) when the reference stands still
  if (horiz > 0.0) {
    tangent.cp = vd.x() / horiz;
    tangent.sp = vd.y() / horiz;
  }
  if (speed > 0.0) {
    tangent.ct = horiz / speed;
    tangent.st = -vd.z() / speed;
  }
  const Eigen::Vector3d e = m.eta1 - ref.position;
  const Eigen::Vector3d ep = BodyToNed(tangent).transpose() * e;
  s_e_ = ep.x();
  y_e_ = ep.y();
  z_e_ = ep.z();

  // LOS angles, with optional integral action on the cross- and vertical-track errors
  psi_c_ = WrapPi(psi_p - std::atan((y_e_ + g.k_i_los * int_ye_) / g.lookahead));
  const double max_pitch = DegToRad(g.max_pitch_cmd_deg);
  theta_c_ = std::clamp(theta_p + std::atan((z_e_ + g.k_i_los * int_ze_) / g.lookahead), -max_pitch, max_pitch);
  if (g.k_i_los > 0.0) {
    // ILOS integrator, saturated like Fossen's ILOS by the look-ahead-normalised error
    const double ld = g.lookahead;
    int_ye_ += dt * ld * y_e_ / (ld * ld + (y_e_ + g.k_i_los * int_ye_) * (y_e_ + g.k_i_los * int_ye_));
    int_ze_ += dt * ld * z_e_ / (ld * ld + (z_e_ + g.k_i_los * int_ze_) * (z_e_ + g.k_i_los * int_ze_));
  }

  // speed command: catch up with (or wait for) the moving reference point
  u_c_ = std::clamp(vd.norm() - g.k_s * s_e_, g.u_min, g.u_max);

  // surge autopilot
  const double e_u = u_c_ - m.u;
  if (g.ki_u > 0.0) int_u_ = std::clamp(int_u_ + dt * e_u, -g.i_max_u / g.ki_u, g.i_max_u / g.ki_u);
  double tau1 = g.kp_u * e_u + g.ki_u * int_u_;
  if (g.drag_feedforward) tau1 += nominal_.Xu * u_c_ + nominal_.Xuu * std::abs(u_c_) * u_c_;

  // pitch autopilot
  const double e_theta = theta_c_ - m.theta();
  if (g.ki_theta > 0.0) {
    int_theta_ = std::clamp(int_theta_ + dt * e_theta, -g.i_max_theta / g.ki_theta, g.i_max_theta / g.ki_theta);
  }
  const double tau2 = g.kp_theta * e_theta + g.ki_theta * int_theta_ - g.kd_theta * m.q;

  // heading autopilot on the wrapped heading error
  const double e_psi = WrapPi(psi_c_ - m.psi());
  if (g.ki_psi > 0.0) {
    int_psi_ = std::clamp(int_psi_ + dt * e_psi, -g.i_max_psi / g.ki_psi, g.i_max_psi / g.ki_psi);
  }
  const double tau3 = g.kp_psi * e_psi + g.ki_psi * int_psi_ - g.kd_psi * m.r;

  *tau = Input(tau1, tau2, tau3);
}

const std::vector<std::string>& LosPidController::signal_names() const {
  static const std::vector<std::string> kNames = SignalNamesOf(*this);
  return kNames;
}

void LosPidController::GetSignals(double* out) const { WriteSignals(*this, out); }

}  // namespace auv
