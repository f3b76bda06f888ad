#include "auv/vehicle_model.hpp"

#include <cmath>

#include "auv/vehicle_dynamics-inl.hpp"

namespace auv {

VehicleParams VehicleParams::Scaled(double factor) const {
  VehicleParams p = *this;
  for (double* f : {&p.m11,
                    &p.m22,
                    &p.m33,
                    &p.m55,
                    &p.m66,
                    &p.Xu,
                    &p.Yv,
                    &p.Zw,
                    &p.Mq,
                    &p.Nr,
                    &p.Xuu,
                    &p.Yvv,
                    &p.Zww,
                    &p.Mqq,
                    &p.Nrr,
                    &p.W,
                    &p.B}) {
    *f *= factor;
  }
  return p;
}

void VehicleParams::Validate() const {
  VehicleParams copy = *this;
  CheckFieldRules(copy, "vehicle");
  if (!(m22 > m11)) {
    throw ConfigError(
        "",
        "/m22",
        FormatNumber(m22),
        "must be > m11 = " + FormatNumber(m11) + " (paper Remark 2: sway input gain m22/(m22-m11) must be positive)",
        "vehicle");
  }
  if (!(m33 > m11)) {
    throw ConfigError(
        "",
        "/m33",
        FormatNumber(m33),
        "must be > m11 = " + FormatNumber(m11) + " (paper Remark 2: heave input gain m33/(m33-m11) must be positive)",
        "vehicle");
  }
  // the mass matrix must be positive definite: its 2x2 sway-yaw and heave-pitch blocks (their
  // symmetric parts; the diagonal is positive by the field rules)
  const double m_xg = mass() * xG;
  auto check_block = [&](const char* field, double value, double a, double d, double b, double c, const char* block) {
    const double off = 0.5 * (b + c);
    if (!(a * d - off * off > 0.0)) {
      throw ConfigError("",
                        std::string("/") + field,
                        FormatNumber(value),
                        std::string("makes the ") + block + " block of the mass matrix not positive definite (" +
                            FormatNumber(a) + " * " + FormatNumber(d) + " <= (" + FormatNumber(off) +
                            ")^2, the product of the diagonal entries against the square of the mean off-diagonal "
                            "entry)",
                        "vehicle");
    }
  };
  check_block("Yrdot", Yrdot, m22, m66, m_xg - Yrdot, m_xg - Nvdot, "sway-yaw");
  check_block("Zqdot", Zqdot, m33, m55, -m_xg - Zqdot, -m_xg - Mwdot, "heave-pitch");
}

DynamicsCoefficients<double> CoefficientsOf(const VehicleParams& p) {
  DynamicsCoefficients<double> c;
  c.m11 = p.m11;
  c.m22 = p.m22;
  c.m33 = p.m33;
  c.m55 = p.m55;
  c.m66 = p.m66;
  c.Xu = p.Xu;
  c.Yv = p.Yv;
  c.Zw = p.Zw;
  c.Mq = p.Mq;
  c.Nr = p.Nr;
  c.Xuu = p.Xuu;
  c.Yvv = p.Yvv;
  c.Zww = p.Zww;
  c.Mqq = p.Mqq;
  c.Nrr = p.Nrr;
  c.w_minus_b = p.W - p.B;
  c.restoring = p.restoring();
  c.pitch_munk_sign = p.pitch_munk == VehicleParams::PitchMunk::kKirchhoff ? 1.0 : -1.0;
  c.extended = p.HasExtendedTerms();
  const double m_xg = p.mass() * p.xG;
  c.M26 = m_xg - p.Yrdot;
  c.M62 = m_xg - p.Nvdot;
  c.M35 = -m_xg - p.Zqdot;
  c.M53 = -m_xg - p.Mwdot;
  c.Yr = p.Yr;
  c.Nv = p.Nv;
  c.Zq = p.Zq;
  c.Mw = p.Mw;
  c.Yuv = p.Yuv;
  c.Yur = p.Yur;
  c.Nuv = p.Nuv;
  c.Nur = p.Nur;
  c.Zuw = p.Zuw;
  c.Zuq = p.Zuq;
  c.Muw = p.Muw;
  c.Muq = p.Muq;
  c.restoring_x = p.xG * p.W - p.xB * p.B;
  c.m_xg = m_xg;
  c.coupled_vr = c.M26 != 0.0 || c.M62 != 0.0;
  c.coupled_wq = c.M35 != 0.0 || c.M53 != 0.0;
  PrepareExtended(&c);
  return c;
}

bool VehicleParams::HasExtendedTerms() const {
  for (double t : {Yrdot, Nvdot, Zqdot, Mwdot, Yr, Nv, Zq, Mw, Yuv, Yur, Zuw, Zuq, Muw, Muq, Nuv, Nur, xG, xB}) {
    if (t != 0.0) return true;
  }
  return W != B;
}

VehicleModel::VehicleModel(const VehicleParams& params, bool side_forces)
    : params_(params), coeffs_(CoefficientsOf(params)) {
  params_.Validate();
  if (side_forces) coeffs_.extended = true;
}

void VehicleModel::CalcDerivatives(const double* x,
                                   const BodyForce& force,
                                   const Eigen::Vector3d& c_ned,
                                   double* xdot) const {
  CalcVehicleDerivatives(coeffs_, x, force.data(), c_ned.data(), xdot);
}

void VehicleModel::CalcDrift(const double* x, const AttitudeTrig& a, const Eigen::Vector3d& c_ned, double* rows) const {
  CalcVehicleDrift(coeffs_, x, a.ct, a.st, a.cp, a.sp, c_ned.data(), rows);
}

void VehicleModel::AddInput(const BodyForce& force, double* rows) const {
  AddVehicleInput(coeffs_, force.data(), rows);
}

double VehicleModel::KineticEnergy(const State& x) const {
  const VehicleParams& p = params_;
  return 0.5 * (p.m11 * x[kU] * x[kU] + p.m22 * x[kV] * x[kV] + p.m33 * x[kW] * x[kW] + p.m55 * x[kQ] * x[kQ] +
                p.m66 * x[kR] * x[kR]);
}

}  // namespace auv
