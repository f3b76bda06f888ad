#pragma once
/// @file vehicle_dynamics-inl.hpp
/// Definition of CalcVehicleDerivatives; include it where the template is instantiated
/// (core/src/vehicle_model.cpp for double, the fitter's cost functions for ceres::Jet).

#include <cmath>

#include "auv/vehicle_dynamics.hpp"

// the paper model's rows are a few dozen operations: inlined into each integrator stage (GCC's
// heuristics stop inlining once the extended branch is in the same function)
#if defined(__GNUC__)
#define AUV_INLINE_ROWS inline __attribute__((always_inline))
#else
#define AUV_INLINE_ROWS inline
#endif

namespace auv {

namespace internal {

// The dynamics rows of the extended model (kept out of line, so that the paper model's path
// stays small enough to be inlined into the integrator's stages)
template <typename T>
void CalcExtendedDynamicsRows(const DynamicsCoefficients<T>& p, const T* x, const T& ct, const T& st, T* xdot) {
  using std::abs;
  const T& u = x[5];
  const T& v = x[6];
  const T& w = x[7];
  const T& q = x[8];
  const T& r = x[9];
  // the extended model: the right-hand sides of M nu_dot = ... with lift, cross damping, the
  // buoyancy's surge component, the x offsets of G and B and the rigid-body x_G terms
  xdot[5] = p.m22 * v * r - p.m33 * w * q - p.Xu * u - p.Xuu * abs(u) * u - p.w_minus_b * st;
  xdot[6] = -p.m11 * u * r - p.Yv * v - p.Yvv * abs(v) * v + p.Yuv * u * v + p.Yur * u * r + p.Yr * r;
  xdot[7] = p.m11 * u * q - p.Zw * w - p.Zww * abs(w) * w + p.w_minus_b * ct + p.Zuw * u * w + p.Zuq * u * q + p.Zq * q;
  xdot[8] = p.pitch_munk_sign * (p.m33 - p.m11) * u * w - p.Mq * q - p.Mqq * abs(q) * q - p.restoring * st -
            p.restoring_x * ct + p.Muw * u * w + p.Muq * u * q + p.Mw * w - p.m_xg * u * q;
  xdot[9] = -(p.m22 - p.m11) * u * v - p.Nr * r - p.Nrr * abs(r) * r + p.Nuv * u * v + p.Nur * u * r + p.Nv * v -
            p.m_xg * u * r;
}

// the extended model's 2x2 solves of the sway-yaw and heave-pitch blocks
template <typename T, typename TIn>
void AddExtendedInput(const DynamicsCoefficients<T>& p, const TIn* force, T* xdot) {
  xdot[5] = (xdot[5] + force[0]) / p.m11;
  // [m22 M26; M62 m66] [v_dot; r_dot] = [F_v; F_r] and [m33 M35; M53 m55] [w_dot; q_dot] = [F_w; F_q]
  const T fv = xdot[6] + force[1], fr = xdot[9] + force[4];
  const T fw = xdot[7] + force[2], fq = xdot[8] + force[3];
  if (p.coupled_vr) {
    const T det = p.m22 * p.m66 - p.M26 * p.M62;
    xdot[6] = (p.m66 * fv - p.M26 * fr) / det;
    xdot[9] = (p.m22 * fr - p.M62 * fv) / det;
  } else {
    xdot[6] = fv / p.m22;
    xdot[9] = fr / p.m66;
  }
  if (p.coupled_wq) {
    const T det = p.m33 * p.m55 - p.M35 * p.M53;
    xdot[7] = (p.m55 * fw - p.M35 * fq) / det;
    xdot[8] = (p.m33 * fq - p.M53 * fw) / det;
  } else {
    xdot[7] = fw / p.m33;
    xdot[8] = fq / p.m55;
  }
}

}  // namespace internal

template <typename T, typename TIn>
AUV_INLINE_ROWS void CalcVehicleDrift(const DynamicsCoefficients<T>& p,
                                      const T* x,
                                      const T& ct,
                                      const T& st,
                                      const T& cp,
                                      const T& sp,
                                      const TIn* c_ned,
                                      T* xdot) {
  using std::abs;
  const T& u = x[5];
  const T& v = x[6];
  const T& w = x[7];
  const T& q = x[8];
  const T& r = x[9];

  // kinematics: eta_1_dot = R(theta, psi) nu_1 + c_ned
  xdot[0] = cp * ct * u - sp * v + cp * st * w + c_ned[0];
  xdot[1] = sp * ct * u + cp * v + sp * st * w + c_ned[1];
  xdot[2] = -st * u + ct * w + c_ned[2];
  // kinematics: theta_dot = q, psi_dot = r / cos(theta)
  xdot[3] = q;
  xdot[4] = r / ct;

  // dynamics: Kirchhoff added-mass terms, drag opposing motion, restoring moment (SPEC 1.3)
  if (!p.extended) {
    // the paper's model; the surge, pitch and yaw rows stop before "+ tau_i) / m_ii" (AddVehicleInput)
    xdot[5] = p.m22 * v * r - p.m33 * w * q - p.Xu * u - p.Xuu * abs(u) * u;
    xdot[6] = (-p.m11 * u * r - p.Yv * v - p.Yvv * abs(v) * v) / p.m22;
    xdot[7] = (p.m11 * u * q - p.Zw * w - p.Zww * abs(w) * w + p.w_minus_b * ct) / p.m33;
    xdot[8] = p.pitch_munk_sign * (p.m33 - p.m11) * u * w - p.Mq * q - p.Mqq * abs(q) * q - p.restoring * st;
    xdot[9] = -(p.m22 - p.m11) * u * v - p.Nr * r - p.Nrr * abs(r) * r;
    if (p.surge_buoyancy) xdot[5] -= p.w_minus_b * st;
    return;
  }
  internal::CalcExtendedDynamicsRows(p, x, ct, st, xdot);
}

template <typename T, typename TIn>
AUV_INLINE_ROWS void AddVehicleInput(const DynamicsCoefficients<T>& p, const TIn* force, T* xdot) {
  if (!p.extended) {
    xdot[5] = (xdot[5] + force[0]) / p.m11;
    xdot[8] = (xdot[8] + force[3]) / p.m55;
    xdot[9] = (xdot[9] + force[4]) / p.m66;
    return;
  }
  internal::AddExtendedInput(p, force, xdot);
}

template <typename T, typename TIn>
void CalcVehicleDerivatives(const DynamicsCoefficients<T>& p, const T* x, const TIn* force, const TIn* c_ned, T* xdot) {
  using std::cos;
  using std::sin;
  const T ct = cos(x[3]), st = sin(x[3]);
  const T cp = cos(x[4]), sp = sin(x[4]);
  CalcVehicleDrift(p, x, ct, st, cp, sp, c_ned, xdot);
  AddVehicleInput(p, force, xdot);
}

}  // namespace auv
