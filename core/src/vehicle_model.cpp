#include "auv/vehicle_model.hpp"

#include <cmath>

namespace auv {

Eigen::Matrix3d BodyToNed(double theta, double psi) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Eigen::Matrix3d r;
  r << cp * ct, -sp, cp * st,
       sp * ct, cp, sp * st,
       -st, 0.0, ct;
  return r;
}

VehicleParams VehicleParams::Scaled(double factor) const {
  VehicleParams p = *this;
  for (double* f : {&p.m11, &p.m22, &p.m33, &p.m55, &p.m66, &p.Xu, &p.Yv, &p.Zw, &p.Mq, &p.Nr,
                    &p.Xuu, &p.Yvv, &p.Zww, &p.Mqq, &p.Nrr, &p.W, &p.B}) {
    *f *= factor;
  }
  return p;
}

void VehicleParams::Validate() const {
  VehicleParams copy = *this;
  CheckFieldRules(copy, "VehicleParams");
  if (!(m22 > m11)) {
    throw ConfigError("", "/m22", FormatNumber(m22),
                      "must be > m11 = " + FormatNumber(m11) +
                          " (paper Remark 2: sway input gain m22/(m22-m11) must be positive)", "VehicleParams");
  }
  if (!(m33 > m11)) {
    throw ConfigError("", "/m33", FormatNumber(m33),
                      "must be > m11 = " + FormatNumber(m11) +
                          " (paper Remark 2: heave input gain m33/(m33-m11) must be positive)", "VehicleParams");
  }
}

VehicleModel::VehicleModel(const VehicleParams& params)
    : params_(params), pitch_munk_sign_(params.pitch_munk == VehicleParams::PitchMunk::kKirchhoff ? 1.0 : -1.0) {
  params_.Validate();
}

void VehicleModel::CalcDerivatives(const State& x,
                                   const Input& tau,
                                   const Eigen::Vector3d& c_ned,
                                   State* xdot) const {
  const VehicleParams& p = params_;
  const double theta = x[kTheta], psi = x[kPsi];
  const double u = x[kU], v = x[kV], w = x[kW], q = x[kQ], r = x[kR];
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);

  // kinematics: eta_1_dot = R(theta, psi) nu_1 + c_ned
  (*xdot)[kX] = cp * ct * u - sp * v + cp * st * w + c_ned[0];
  (*xdot)[kY] = sp * ct * u + cp * v + sp * st * w + c_ned[1];
  (*xdot)[kZ] = -st * u + ct * w + c_ned[2];
  // kinematics: theta_dot = q, psi_dot = r / cos(theta)
  (*xdot)[kTheta] = q;
  (*xdot)[kPsi] = r / ct;

  // dynamics: Kirchhoff added-mass terms, drag opposing motion, restoring moment (SPEC 1.3)
  (*xdot)[kU] = (p.m22 * v * r - p.m33 * w * q - p.Xu * u - p.Xuu * std::abs(u) * u + tau[0]) / p.m11;
  (*xdot)[kV] = (-p.m11 * u * r - p.Yv * v - p.Yvv * std::abs(v) * v) / p.m22;
  (*xdot)[kW] = (p.m11 * u * q - p.Zw * w - p.Zww * std::abs(w) * w + (p.W - p.B) * ct) / p.m33;
  (*xdot)[kQ] = (pitch_munk_sign_ * (p.m33 - p.m11) * u * w - p.Mq * q - p.Mqq * std::abs(q) * q -
                 p.restoring() * st + tau[1]) /
                p.m55;
  (*xdot)[kR] = (-(p.m22 - p.m11) * u * v - p.Nr * r - p.Nrr * std::abs(r) * r + tau[2]) / p.m66;
}

double VehicleModel::KineticEnergy(const State& x) const {
  const VehicleParams& p = params_;
  return 0.5 * (p.m11 * x[kU] * x[kU] + p.m22 * x[kV] * x[kV] + p.m33 * x[kW] * x[kW] +
                p.m55 * x[kQ] * x[kQ] + p.m66 * x[kR] * x[kR]);
}

}  // namespace auv
