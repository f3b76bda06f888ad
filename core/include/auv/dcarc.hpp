#pragma once
/// @file dcarc.hpp
/// DCARC baseline (SPEC 5 reconstruction of ref. [17]): Yao-style desired-compensation adaptive
/// robust control on the double loop of SPEC 2.
///
/// Error system (SPEC 2, 5): y_1 = R^T (eta_1_dot - eta_1d_dot + K_1 eta_1e), y_2 = [q - q_d, r - r_d],
/// sigma = beta + S_1 y_1 with beta = R^T (eta_1d_ddot - K_1 (eta_1_dot - eta_1d_dot)), and
///   p_1i y_1i_dot = psi_1i^T vartheta_1i + phi_ui y_2d,i + c_1i + Delta_1i,
///   m_55 y_21_dot = psi_21^T vartheta_21 + tau_2 + Delta_21,  m_66 y_22_dot = psi_22^T vartheta_22 + tau_3 + Delta_22,
/// with the regressors psi and parameters vartheta of SPEC 5 and c_1 = [0, u y_22, -u y_21].
/// Control (psi^d: psi with u, v, w, q, r, theta replaced by the reference motion U_d, 0, 0, q_r, r_r,
/// theta_r; sigma and the filtered q_d_dot, r_d_dot kept as measured):
/// @f[
/// \begin{aligned}
/// \tau_1 &= -\psi^{d\top}_{11}\hat\vartheta_{11}-\hat d_{11}-k_{11}y_{11},\quad
/// u_s r_d = -\psi^{d\top}_{12}\hat\vartheta_{12}-\hat d_{12}-k_{12}y_{12},\quad
/// -u_s q_d = -\psi^{d\top}_{13}\hat\vartheta_{13}-\hat d_{13}-k_{13}y_{13},\\ %
/// \tau_2 &= -\psi^{d\top}_{21}\hat\vartheta_{21}-\hat d_{21}-k_{21}y_{21}+u\,y_{13},\quad
/// \tau_3 = -\psi^{d\top}_{22}\hat\vartheta_{22}-\hat d_{22}-k_{22}y_{22}-u\,y_{12},
/// \end{aligned}
/// @f]
/// with k_ij = k_s,ij + h_ij^2 / (4 eps_ij), r_d, q_d clipped to +-rate_limit before the dirty
/// derivative s / (T_f s + 1), and the discrete projected adaptation
///   vartheta_hat <- clip(vartheta_hat + t_1 Gamma_theta o psi^d y, box),  d_hat <- clip(d_hat + t_1 gamma_d y, +-d_M),
/// box = [box_lo, box_hi] x vartheta_hat(0), vartheta_hat(0) computed from the nominal model.
///
/// The plain-regressor option cancels the true drag at the measured speed; from the paper's 15 m
/// initial offset (y_1 about -10 m/s) nothing then limits the surge speed and the run diverges
/// (results/README.md). The desired-compensation default compensates drag at U_d only.
///
/// Gamma_theta defaults: Gamma = k_s / (T_a psi_ref^2) with T_a = 25 s (about 4 time constants in
/// 100 s, SPEC 5 "settle in about 100 s"), where psi_ref is a typical regressor magnitude on the paper
/// path, floored at 0.1: row 11 psi_ref = [0.5, 0.1, 0.1, 1.5, 2.25] (sigma_1 in transients, v r, w q,
/// U, U^2); rows 12, 13 [0.5, 0.1, 0.1]; row 21 [0.15, 0.1, 0.1, 0.1, 0.1]; row 22 [0.15, 0.1, 0.1, 0.1].

#include <Eigen/Core>
#include <array>

#include "auv/controller.hpp"
#include "auv/fields.hpp"
#include "auv/vehicle_params.hpp"

namespace auv {

/// Gains of the DCARC (SPEC 5 starting values; the paper gives none).
struct DcarcGains {
  /// desired: Yao's desired-compensation regressors psi^d (SPEC D); plain: the ARC regressors psi.
  enum class Regressor { kDesired, kPlain };
  static constexpr std::array<const char*, 2> kRegressorNames{"desired", "plain"};

  Eigen::Vector3d k1{1.0, 1.0, 1.0};      // 1/s, K_1 of eq. (4)
  Eigen::Vector3d k_s1{300.0, 1.0, 1.0};  // N s/m; 1/s; 1/s, linear feedback of loop 1
  Eigen::Vector2d k_s2{400.0, 400.0};     // N m s/rad, linear feedback of loop 2
  Eigen::Vector3d h1{0.0, 0.0, 0.0};      // nonlinear robust gains of loop 1 (0: robust term off)
  Eigen::Vector2d h2{0.0, 0.0};           // nonlinear robust gains of loop 2 (0: off)
  Eigen::Vector3d eps1{1.0, 1.0, 1.0};    // robust-term accuracy eps of loop 1
  Eigen::Vector2d eps2{1.0, 1.0};         // robust-term accuracy eps of loop 2
  Regressor regressor{Regressor::kDesired};
  Eigen::Matrix<double, 5, 1> gamma_theta11{
      (Eigen::Matrix<double, 5, 1>() << 48.0, 1200.0, 1200.0, 5.3, 2.4).finished()};
  Eigen::Vector3d gamma_theta12{0.16, 4.0, 4.0};
  Eigen::Vector3d gamma_theta13{0.16, 4.0, 4.0};
  Eigen::Matrix<double, 5, 1> gamma_theta21{
      (Eigen::Matrix<double, 5, 1>() << 700.0, 1600.0, 1600.0, 1600.0, 1600.0).finished()};
  Eigen::Vector4d gamma_theta22{700.0, 1600.0, 1600.0, 1600.0};
  double box_lo{0.75};                         // -, lower box factor on vartheta_hat(0)
  double box_hi{1.25};                         // -, upper box factor on vartheta_hat(0)
  Eigen::Vector3d gamma_d1{10.0, 0.03, 0.03};  // 1/s, fast-compensation rates of loop 1 (paper Gamma_1)
  Eigen::Vector2d gamma_d2{1.0, 1.0};          // 1/s, fast-compensation rates of loop 2 (paper Gamma_2)
  Eigen::Vector3d d_M1{10.0, 0.01, 0.01};      // N; m/s^2; m/s^2, bounds of d_hat_1
  Eigen::Vector2d d_M2{5.0, 5.0};              // N m, bounds of d_hat_2
  double rate_limit{0.3};                      // rad/s, |r_d|, |q_d| limit before the dirty derivative
  double T_f{0.05};                            // s, dirty-derivative time constant
  double u_floor{0.2};                         // m/s, u_s = max(u, u_floor)
  ActuatorLimits limits;                       // optional saturation of the outputs (off by default)

  /// Checks every field rule and box_lo <= 1 <= box_hi (throws ConfigError).
  void Validate() const;
  /// To another vehicle (gain_scaling.hpp): loop-1 surge gains, bounds and robust terms with m11,
  /// loop-2 ones with m55 (pitch) and m66 (yaw); each parameter's adaptation rate with the ratio of
  /// that parameter between the two vehicles (the same speed relative to its size); the clip at the
  /// actuators' authority.
  void Rescale(const GainScale& s);

  void VisitFields(FieldVisitor& v) {
    v.Field("k1", &k1, Positive(), "1/s", "K_1 in y_1 = R^T (eta_1_dot - eta_1d_dot + K_1 eta_1e)");
    v.Field("k_s1", &k_s1, NonNegative(), "N s/m; 1/s; 1/s", "linear feedback gains of loop 1");
    v.Field("k_s2", &k_s2, NonNegative(), "N m s/rad", "linear feedback gains of loop 2");
    v.Field("h1", &h1, NonNegative(), "-", "nonlinear robust gains h of loop 1 (adds h^2 / (4 eps) to k_s1; 0: off)");
    v.Field("h2", &h2, NonNegative(), "-", "nonlinear robust gains h of loop 2 (0: off)");
    v.Field("eps1", &eps1, Positive(), "-", "robust-term accuracy eps of loop 1");
    v.Field("eps2", &eps2, Positive(), "-", "robust-term accuracy eps of loop 2");
    v.Choice("regressor",
             &regressor,
             kRegressorNames,
             "desired: desired-compensation regressors psi^d | plain: ARC regressors psi from the measured state");
    v.Field("gamma_theta11", &gamma_theta11, NonNegative(), "-", "adaptation rates of [m11, m22, m33, Xu, Xuu]");
    v.Field(
        "gamma_theta12", &gamma_theta12, NonNegative(), "-", "adaptation rates of [p12, Yv/(m22-m11), Yvv/(m22-m11)]");
    v.Field(
        "gamma_theta13", &gamma_theta13, NonNegative(), "-", "adaptation rates of [p13, Zw/(m33-m11), Zww/(m33-m11)]");
    v.Field("gamma_theta21",
            &gamma_theta21,
            NonNegative(),
            "-",
            "adaptation rates of [m33-m11, Mq, Mqq, zG W - zB B, m55]");
    v.Field("gamma_theta22", &gamma_theta22, NonNegative(), "-", "adaptation rates of [m22-m11, Nr, Nrr, m66]");
    v.Field("box_lo", &box_lo, Closed(0.0, 1.0), "-", "projection box lower factor on the initial estimates");
    v.Field("box_hi", &box_hi, AtLeast(1.0), "-", "projection box upper factor on the initial estimates");
    v.Field("gamma_d1", &gamma_d1, NonNegative(), "1/s", "fast-compensation rates of d_hat_1");
    v.Field("gamma_d2", &gamma_d2, NonNegative(), "1/s", "fast-compensation rates of d_hat_2");
    v.Field("d_M1", &d_M1, NonNegative(), "N; m/s^2; m/s^2", "bounds |d_hat_1| <= d_M1");
    v.Field("d_M2", &d_M2, NonNegative(), "N m", "bounds |d_hat_2| <= d_M2");
    v.Field("rate_limit", &rate_limit, Positive(), "rad/s", "|r_d|, |q_d| limit applied before the dirty derivative");
    v.Field("T_f", &T_f, Positive(), "s", "time constant of the dirty derivative s / (T_f s + 1)");
    v.Field("u_floor", &u_floor, Positive(), "m/s", "u_s = max(u, u_floor) in r_d, q_d");
    limits.VisitFields(v);
  }
};

/// Parameter vectors of the extended linear-in-parameter loops (SPEC 5).
struct DcarcParameters {
  Eigen::Matrix<double, 5, 1> th11;  ///< [m11, m22, m33, Xu, Xuu]
  Eigen::Vector3d th12;              ///< [p12, Yv/(m22-m11), Yvv/(m22-m11)], p12 = m22/(m22-m11)
  Eigen::Vector3d th13;              ///< [p13, Zw/(m33-m11), Zww/(m33-m11)], p13 = m33/(m33-m11)
  Eigen::Matrix<double, 5, 1> th21;  ///< [m33-m11, Mq, Mqq, zG W - zB B, m55]
  Eigen::Vector4d th22;              ///< [m22-m11, Nr, Nrr, m66]

  /// vartheta of the vehicle `p` (requires m22 > m11, m33 > m11).
  static DcarcParameters FromVehicle(const VehicleParams& p);
};

/// The DCARC ("dcarc"). Sees only the Measurement: v and w in the regressors are the body
/// components of the ground velocity R^T eta_1_dot (equal to the water-relative ones without
/// current); u is the measured water-relative surge.
class DcarcController final : public Controller {
 public:
  /// `nominal` gives vartheta_hat(0) and the boxes. Validates gains and nominal parameters.
  DcarcController(const DcarcGains& gains, const VehicleParams& nominal, double period);

  std::string name() const override { return "dcarc"; }
  void Reset() override;
  /// CAUTION: hot loop.
  void Compute(double t, const Measurement& m, const Reference& ref, Input* tau) override;
  /// y1_1..3, y2_1..2, q_d, r_d, the 20 estimates th11_m11 ... th22_m66, dhat1_1..3, dhat2_1..2,
  /// qd_dot, rd_dot. Estimates are the values after this step's update; q_d, r_d after the rate limit.
  const std::vector<std::string>& signal_names() const override;
  void GetSignals(double* out) const override;
  /// The signals, once (controller.hpp).
  template <class V>
  void VisitSignals(V& v) const {
    v("y1", y1_);
    v("y2", y2_);
    v("q_d", q_d_);
    v("r_d", r_d_);
    v("th11", {"m11", "m22", "m33", "Xu", "Xuu"}, th_.th11);
    v("th12", {"p12", "Yv", "Yvv"}, th_.th12);
    v("th13", {"p13", "Zw", "Zww"}, th_.th13);
    v("th21", {"m33m11", "Mq", "Mqq", "restoring", "m55"}, th_.th21);
    v("th22", {"m22m11", "Nr", "Nrr", "m66"}, th_.th22);
    v("dhat1", dhat1_);
    v("dhat2", dhat2_);
    v("qd_dot", qd_dot_);
    v("rd_dot", rd_dot_);
  }

  const DcarcGains& gains() const { return gains_; }
  const DcarcParameters& estimates() const { return th_; }
  const DcarcParameters& lower_bounds() const { return lo_; }
  const DcarcParameters& upper_bounds() const { return hi_; }

 private:
  DcarcGains gains_;
  DcarcParameters th0_, lo_, hi_;  // initial estimates and box
  Eigen::Vector3d k1e_;            // k_s1 + h1^2 / (4 eps1)
  Eigen::Vector2d k2e_;            // k_s2 + h2^2 / (4 eps2)
  double alpha_{0.0};              // 1 - exp(-t_1 / T_f), the dirty-derivative filter's step
  // state
  DcarcParameters th_;
  Eigen::Vector3d dhat1_{Eigen::Vector3d::Zero()};
  Eigen::Vector2d dhat2_{Eigen::Vector2d::Zero()};
  double qd_filt_{0.0}, rd_filt_{0.0};  // rad/s, dirty-derivative filter states
  bool initialised_{false};
  // last signals
  Eigen::Vector3d y1_{Eigen::Vector3d::Zero()};
  Eigen::Vector2d y2_{Eigen::Vector2d::Zero()};
  double q_d_{0.0}, r_d_{0.0}, qd_dot_{0.0}, rd_dot_{0.0};
};

}  // namespace auv
