#pragma once
/// @file vehicle_dynamics.hpp
/// The 5-DOF equations of motion (SPEC 1.2, 1.3, and the optional terms of a real torpedo)
/// templated on the scalar type, so that the simulator (T = double, through VehicleModel) and the
/// model fitter (T = ceres::Jet, autodiff) evaluate one and the same model. The definition is in
/// vehicle_dynamics-inl.hpp.

namespace auv {

/// The coefficients the equations of motion use, in the scalar type T (the fitter makes some of
/// them Jets). The combinations that enter as one number are stored as one number:
/// `w_minus_b` = W - B (N), `restoring` = z_G W - z_B B (N m), `restoring_x` = x_G W - x_B B (N m),
/// and the off-diagonal mass entries M26 = m x_G - Y_rdot, M62 = m x_G - N_vdot,
/// M35 = -m x_G - Z_qdot, M53 = -m x_G - M_wdot (kg m).
template <typename T>
struct DynamicsCoefficients {
  T m11, m22, m33, m55, m66;  // kg, kg m^2: masses and inertias including added mass
  T Xu, Yv, Zw, Mq, Nr;       // linear drag (positive magnitudes)
  T Xuu, Yvv, Zww, Mqq, Nrr;  // quadratic drag (positive magnitudes)
  T w_minus_b;                // N, W - B
  T restoring;                // N m, z_G W - z_B B
  double pitch_munk_sign;     // +1 Kirchhoff (SPEC 1.3), -1 MATLAB (SPEC 9 #27)

  // the terms of a real torpedo (VehicleParams "extended" fields); used only when `extended`
  bool extended{false};
  // the paper's model with the buoyancy's surge component -(W - B) sin(theta) as well (the fitter,
  // which estimates W - B; the extended model always has it)
  bool surge_buoyancy{false};
  bool coupled_vr{false}, coupled_wq{false};  // non-zero M26 or M62; M35 or M53 (else: divisions)
  T M26{0}, M62{0}, M35{0}, M53{0};           // kg m, sway-yaw and heave-pitch mass couplings
  T Yr{0}, Nv{0}, Zq{0}, Mw{0};               // linear cross damping (signed, entering with +)
  T Yuv{0}, Yur{0}, Nuv{0}, Nur{0};           // body and fin lift, sway-yaw (signed)
  T Zuw{0}, Zuq{0}, Muw{0}, Muq{0};           // body and fin lift, heave-pitch (signed)
  T restoring_x{0};                           // N m, x_G W - x_B B
  T m_xg{0};                                  // kg m, rigid-body m x_G
  // the inverses of the sway-yaw block [m22 M26; M62 m66] and the heave-pitch block
  // [m33 M35; M53 m55], row-major (the extended model multiplies by a coupled block's inverse);
  // set by PrepareExtended once the masses and couplings are
  T inv_vr[4]{}, inv_wq[4]{};
  // the extended rows' coefficients of the products that appear in two terms, summed once:
  // sway u r: Y_ur - m11; heave u q: m11 + Z_uq; pitch u w: sign (m33 - m11) + M_uw and u q:
  // M_uq - m x_G; yaw u v: N_uv - (m22 - m11) and u r: N_ur - m x_G
  T k_ur_sway{0}, k_uq_heave{0}, k_uw_pitch{0}, k_uq_pitch{0}, k_uv_yaw{0}, k_ur_yaw{0};
};

/// Sets p's derived entries (the inverse mass blocks, the summed coefficients) from its masses,
/// couplings and terms: CoefficientsOf does; a caller that fills DynamicsCoefficients itself for
/// the extended model must.
template <typename T>
void PrepareExtended(DynamicsCoefficients<T>* p);

/// CAUTION: hot loop. x_dot = f(x, F) + [c_ned; 0] for the state x = [x, y, z, theta, psi, u, v,
/// w, q, r] (state.hpp), the applied body force F = [X, Y, Z, M, N] (state.hpp BodyForce) and the
/// NED current velocity c_ned; all arrays are plain pointers (10, 5, 3 and 10 entries).
/// Equations: see VehicleModel. Never allocates; `xdot` must not alias `x`.
template <typename T, typename TIn>
void CalcVehicleDerivatives(const DynamicsCoefficients<T>& p, const T* x, const TIn* force, const TIn* c_ned, T* xdot);

/// CalcVehicleDerivatives in two halves, for callers that need what does not depend on the force
/// before it is known (the simulator measures between them). CalcVehicleDrift takes the sines and
/// cosines of theta = x[3], psi = x[4] and writes every row without the force: the kinematic rows
/// 0..4 are final; of the dynamic rows 5..9, the paper's model (not `extended`) finishes the sway
/// and heave rows and leaves the surge, pitch and yaw rows as numerators, the extended model leaves
/// all five as the right-hand sides of M nu_dot = ... AddVehicleInput adds the force and divides by
/// the masses or solves the 2x2 sway-yaw and heave-pitch blocks. The two in sequence are the same
/// arithmetic as CalcVehicleDerivatives.
template <typename T, typename TIn>
void CalcVehicleDrift(const DynamicsCoefficients<T>& p,
                      const T* x,
                      const T& ct,
                      const T& st,
                      const T& cp,
                      const T& sp,
                      const TIn* c_ned,
                      T* xdot);
template <typename T, typename TIn>
void AddVehicleInput(const DynamicsCoefficients<T>& p, const TIn* force, T* xdot);

}  // namespace auv
