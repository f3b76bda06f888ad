#pragma once
/// @file los_pid.hpp
/// Baseline: LOS guidance on the reference trajectory with PID speed, heading and pitch autopilots
/// (SPEC 10; Fossen 2021 ch. 12 and 15, MSS ALOS/ILOS style).

#include "auv/controller.hpp"
#include "auv/fields.hpp"
#include "auv/vehicle_params.hpp"

namespace auv {

/// Gains of the LOS-PID baseline. Guidance, with (s_e, y_e, z_e) = R_p^T (eta_1 - eta_1d) the
/// along-, cross- and vertical-track errors in the path-tangential frame of the reference:
///   psi_c   = psi_p   - atan((y_e + k_i_los y_int) / lookahead),
///   theta_c = theta_p + atan((z_e + k_i_los z_int) / lookahead),
///   u_c     = clamp(|eta_1d_dot| - k_s s_e, u_min, u_max).
/// Autopilots (integrators clamped for anti-windup):
///   tau_1 = kp_u e_u + ki_u int e_u [+ X_u u_c + X_uu |u_c| u_c from the nominal model],
///   tau_2 = kp_theta e_theta + ki_theta int e_theta - kd_theta q,
///   tau_3 = kp_psi wrap(e_psi) + ki_psi int e_psi - kd_psi r.
struct LosPidGains {
  double lookahead{10.0};          // m, LOS look-ahead distance Delta
  double k_i_los{1.0};             // -, integral LOS gain on y_e, z_e (0: proportional LOS)
  double k_s{1.0};                 // 1/s, along-track speed correction
  double u_min{0.2};               // m/s, lower bound of the speed command
  double u_max{2.5};               // m/s, upper bound of the speed command
  double kp_u{400.0};              // N per m/s, surge proportional gain
  double ki_u{100.0};              // N per m, surge integral gain
  double i_max_u{1000.0};          // N, bound of the surge integral term
  bool drag_feedforward{false};    // add the nominal drag at u_c to tau_1
  double kp_theta{400.0};          // N m/rad, pitch proportional gain
  double ki_theta{20.0};           // N m/(rad s), pitch integral gain
  double kd_theta{250.0};          // N m s/rad, pitch-rate damping
  double i_max_theta{100.0};       // N m, bound of the pitch integral term
  double kp_psi{120.0};            // N m/rad, heading proportional gain
  double ki_psi{10.0};             // N m/(rad s), heading integral gain
  double kd_psi{150.0};            // N m s/rad, yaw-rate damping
  double i_max_psi{100.0};         // N m, bound of the heading integral term
  double max_pitch_cmd_deg{30.0};  // deg, bound on |theta_c|

  void Validate() const;
  /// To another vehicle (gain_scaling.hpp): the surge gains and bound with m11, the pitch ones with
  /// m55, the heading ones with m66; the guidance (look-ahead, speeds) is kept.
  void Rescale(const GainScale& s) {
    kp_u = s.Force(kp_u);
    ki_u = s.Force(ki_u);
    i_max_u = s.Force(i_max_u);
    kp_theta = s.Pitch(kp_theta);
    ki_theta = s.Pitch(ki_theta);
    kd_theta = s.Pitch(kd_theta);
    i_max_theta = s.Pitch(i_max_theta);
    kp_psi = s.Yaw(kp_psi);
    ki_psi = s.Yaw(ki_psi);
    kd_psi = s.Yaw(kd_psi);
    i_max_psi = s.Yaw(i_max_psi);
  }

  void VisitFields(FieldVisitor& v) {
    v.Field("lookahead", &lookahead, Positive(), "m", "LOS look-ahead distance Delta");
    v.Field("k_i_los", &k_i_los, NonNegative(), "-", "integral LOS gain on cross/vertical-track error");
    v.Field("k_s", &k_s, NonNegative(), "1/s", "along-track speed correction u_c = U_d - k_s s_e");
    v.Field("u_min", &u_min, NonNegative(), "m/s", "lower bound of the speed command");
    v.Field("u_max", &u_max, Positive(), "m/s", "upper bound of the speed command");
    v.Field("kp_u", &kp_u, NonNegative(), "N s/m", "surge speed proportional gain");
    v.Field("ki_u", &ki_u, NonNegative(), "N/m", "surge speed integral gain");
    v.Field("i_max_u", &i_max_u, NonNegative(), "N", "anti-windup bound of the surge integral term");
    v.Flag("drag_feedforward", &drag_feedforward, "add nominal drag X_u u_c + X_uu |u_c| u_c to tau_1");
    v.Field("kp_theta", &kp_theta, NonNegative(), "N m/rad", "pitch proportional gain");
    v.Field("ki_theta", &ki_theta, NonNegative(), "N m/(rad s)", "pitch integral gain");
    v.Field("kd_theta", &kd_theta, NonNegative(), "N m s/rad", "pitch-rate damping gain");
    v.Field("i_max_theta", &i_max_theta, NonNegative(), "N m", "anti-windup bound of the pitch integral term");
    v.Field("kp_psi", &kp_psi, NonNegative(), "N m/rad", "heading proportional gain");
    v.Field("ki_psi", &ki_psi, NonNegative(), "N m/(rad s)", "heading integral gain");
    v.Field("kd_psi", &kd_psi, NonNegative(), "N m s/rad", "yaw-rate damping gain");
    v.Field("i_max_psi", &i_max_psi, NonNegative(), "N m", "anti-windup bound of the heading integral term");
    v.Field("max_pitch_cmd_deg", &max_pitch_cmd_deg, Open(0.0, 90.0), "deg", "bound on the pitch command");
  }
};

class LosPidController final : public Controller {
 public:
  /// `nominal` is used only by the optional drag feed-forward. Validates the gains.
  LosPidController(const LosPidGains& gains, const VehicleParams& nominal, double period);

  std::string name() const override { return "los_pid"; }
  void Reset() override;
  void Compute(double t, const Measurement& m, const Reference& ref, Input* tau) override;
  const std::vector<std::string>& signal_names() const override;
  void GetSignals(double* out) const override;
  /// The signals, once (controller.hpp): along/cross/vertical-track errors, then the commands.
  template <class V>
  void VisitSignals(V& v) const {
    v("s_e", s_e_);
    v("y_e", y_e_);
    v("z_e", z_e_);
    v("u_c", u_c_);
    v("psi_c", psi_c_);
    v("theta_c", theta_c_);
  }

  const LosPidGains& gains() const { return gains_; }

 private:
  LosPidGains gains_;
  VehicleParams nominal_;
  // integrator states
  double int_u_{0}, int_theta_{0}, int_psi_{0}, int_ye_{0}, int_ze_{0};
  // last signals: along/cross/vertical-track errors, commands
  double s_e_{0}, y_e_{0}, z_e_{0}, u_c_{0}, psi_c_{0}, theta_c_{0};
};

}  // namespace auv
