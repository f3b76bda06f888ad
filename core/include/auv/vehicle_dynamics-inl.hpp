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
AUV_INLINE_ROWS void CalcExtendedDynamicsRows(
    const DynamicsCoefficients<T>& p, const T* x, const T& ct, const T& st, T* xdot) {
  using std::abs;
  const T& u = x[5];
  const T& v = x[6];
  const T& w = x[7];
  const T& q = x[8];
  const T& r = x[9];
  // the extended model: the right-hand sides of M nu_dot = ... with lift, cross damping, the
  // buoyancy's surge component, the x offsets of G and B and the rigid-body x_G terms (the
  // Kirchhoff and lift terms of one product summed in PrepareExtended)
  xdot[5] = p.m22 * v * r - p.m33 * w * q - p.Xu * u - p.Xuu * abs(u) * u - p.w_minus_b * st;
  xdot[6] = p.k_ur_sway * u * r - p.Yv * v - p.Yvv * abs(v) * v + p.Yuv * u * v + p.Yr * r;
  xdot[7] = p.k_uq_heave * u * q - p.Zw * w - p.Zww * abs(w) * w + p.w_minus_b * ct + p.Zuw * u * w + p.Zq * q;
  xdot[8] = p.k_uw_pitch * u * w - p.Mq * q - p.Mqq * abs(q) * q - p.restoring * st - p.restoring_x * ct +
            p.k_uq_pitch * u * q + p.Mw * w;
  xdot[9] = p.k_uv_yaw * u * v - p.Nr * r - p.Nrr * abs(r) * r + p.k_ur_yaw * u * r + p.Nv * v;
}

// the extended model's sway-yaw and heave-pitch blocks: [v_dot; r_dot] = inv_vr [F_v; F_r] and
// [w_dot; q_dot] = inv_wq [F_w; F_q] when coupled, divisions by the masses when not
template <typename T, typename TIn>
AUV_INLINE_ROWS void AddExtendedInput(const DynamicsCoefficients<T>& p, const TIn* force, T* xdot) {
  xdot[5] = (xdot[5] + force[0]) / p.m11;
  const T fv = xdot[6] + force[1], fr = xdot[9] + force[4];
  const T fw = xdot[7] + force[2], fq = xdot[8] + force[3];
  if (p.coupled_vr) {
    xdot[6] = p.inv_vr[0] * fv + p.inv_vr[1] * fr;
    xdot[9] = p.inv_vr[2] * fv + p.inv_vr[3] * fr;
  } else {
    xdot[6] = fv / p.m22;
    xdot[9] = fr / p.m66;
  }
  if (p.coupled_wq) {
    xdot[7] = p.inv_wq[0] * fw + p.inv_wq[1] * fq;
    xdot[8] = p.inv_wq[2] * fw + p.inv_wq[3] * fq;
  } else {
    xdot[7] = fw / p.m33;
    xdot[8] = fq / p.m55;
  }
}

}  // namespace internal

template <typename T>
void PrepareExtended(DynamicsCoefficients<T>* p) {
  p->k_ur_sway = p->Yur - p->m11;
  p->k_uq_heave = p->m11 + p->Zuq;
  p->k_uw_pitch = p->pitch_munk_sign * (p->m33 - p->m11) + p->Muw;
  p->k_uq_pitch = p->Muq - p->m_xg;
  p->k_uv_yaw = p->Nuv - (p->m22 - p->m11);
  p->k_ur_yaw = p->Nur - p->m_xg;
  const T det_vr = p->m22 * p->m66 - p->M26 * p->M62;
  p->inv_vr[0] = p->m66 / det_vr;
  p->inv_vr[1] = -p->M26 / det_vr;
  p->inv_vr[2] = -p->M62 / det_vr;
  p->inv_vr[3] = p->m22 / det_vr;
  const T det_wq = p->m33 * p->m55 - p->M35 * p->M53;
  p->inv_wq[0] = p->m55 / det_wq;
  p->inv_wq[1] = -p->M35 / det_wq;
  p->inv_wq[2] = -p->M53 / det_wq;
  p->inv_wq[3] = p->m33 / det_wq;
}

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
