#pragma once
/// @file prescribed_performance.hpp
/// GAPPC (SPEC 3) and its PPC baseline (SPEC 4): model-free prescribed-performance control on the
/// double-loop error system of SPEC 2. The two differ only in the first-loop envelope.
///
/// Symbols (SPEC 2, 3): eta_1e = eta_1 - eta_1d; R = R(theta, psi) body -> NED;
/// y_1 = R^T (eta_1_dot - eta_1d_dot + K_1 eta_1e) (m/s, body axes);
/// y_2 = [q - q_d, r - r_d] (rad/s); rho_1, rho_2 the envelopes (|y_ij| < rho_ij is required);
/// xi = y / rho, kappa = atanh(xi), q = 1 / (1 - xi^2) (the Q matrices, diagonal);
/// uhat_1, uhat_2 the fast dynamic compensation (Yao's d_hat), projected onto |uhat| <= d_M.

#include <Eigen/Core>
#include <array>

#include "auv/controller.hpp"
#include "auv/exponential_decay.hpp"
#include "auv/fields.hpp"
#include "auv/rotation.hpp"

namespace auv {

/// Gains shared by GAPPC and PPC: the first-loop control law, both loops' compensators and the
/// second-loop envelope (SPEC 3.1, 3.3, 3.4, 7.1; defaults are the paper's values).
///   tau_1 = -k_21 q_11 kappa_11 - uhat_11,
///   r_d   = (-k_22 q_12 kappa_12 - uhat_12) / u_s,   q_d = (k_23 q_13 kappa_13 + uhat_13) / u_s,
///   [tau_2, tau_3] = -k_3 o q_2 o kappa_2 - uhat_2,   u_s = max(u, u_floor),
///   uhat_1 <- clip(uhat_1 + t_1 Gamma_1 o q_1 o kappa_1, -d_M1, d_M1)   (likewise uhat_2, Gamma_2),
///   rho_2i(t) = (rho_2i,0 - rho_2i,inf) exp(-l_2i t) + rho_2i,inf,
///   rho_2i,0 = max(k0_rho2 |y_2i(0)|, rho_2i,inf).
struct PrescribedPerformanceLoopGains {
  Eigen::Vector3d k1{1.0, 1.0, 1.0};         // 1/s, K_1 of eq. (4)
  double k0_rho1{3.0};                       // -, rho_1,0 = k0_rho1 |y_1(t_0)| (> 1)
  Eigen::Vector3d l1{0.1, 0.2, 0.05};        // 1/s, decay rates of rho_1
  Eigen::Vector3d k2{900.0, 0.45, 0.45};     // N; m/s^2; m/s^2, first-loop gains
  Eigen::Vector3d Gamma1{10.0, 0.03, 0.03};  // rates of uhat_1 (per s)
  Eigen::Vector3d d_M1{10.0, 0.01, 0.01};    // N; m/s^2; m/s^2, bounds of uhat_1 (= u_U1)
  double k0_rho2{3.0};                       // -, rho_2,0 = max(k0_rho2 |y_2(0)|, rho_2,inf) (> 1)
  Eigen::Vector2d l2{0.25, 0.5};             // 1/s, decay rates of rho_2 (paper prints 3 entries)
  Eigen::Vector2d rho2_inf{0.52, 0.52};      // rad/s, final width of rho_2
  Eigen::Vector2d k3{1200.0, 2400.0};        // N m, second-loop gains
  double Gamma2{1.0};                        // rate of uhat_2 (scalar, per s)
  Eigen::Vector2d d_M2{5.0, 5.0};            // N m, bounds of uhat_2 (= u_U2)
  double xi_eps{1e-3};                       // -, |xi| is clipped to 1 - xi_eps
  double u_floor{0.2};                       // m/s, u_s = max(u, u_floor) when dividing by u
  ActuatorLimits limits;                     // optional saturation of the outputs (off by default)

  /// Checks every field rule (throws ConfigError).
  void Validate() const;
  /// To another vehicle (gain_scaling.hpp): k2[0], Gamma1[0], d_M1[0] with m11; k3, d_M2 per axis
  /// with m55, m66; Gamma2 with the smaller inertia ratio; the clip at the actuators' authority.
  void Rescale(const GainScale& s);

  void VisitFields(FieldVisitor& v) {
    v.Field("k1", &k1, Positive(), "1/s", "K_1 in y_1 = R^T (eta_1_dot - eta_1d_dot + K_1 eta_1e)");
    v.Field("k0_rho1", &k0_rho1, GreaterThan(1.0), "-", "rho_1,0 = k0_rho1 |y_1(t_0)| at start and at each reset");
    v.Field("l1", &l1, Positive(), "1/s", "decay rates of the first-loop envelope rho_1");
    v.Field(
        "k2", &k2, Positive(), "N; m/s^2; m/s^2", "first-loop gains: tau_1, u r_d, -u q_d = -k_2 q_1 kappa_1 - uhat_1");
    v.Field("Gamma1", &Gamma1, NonNegative(), "1/s", "adaptation rates of uhat_1 (uhat_dot = Gamma_1 q_1 kappa_1)");
    v.Field("d_M1", &d_M1, NonNegative(), "N; m/s^2; m/s^2", "projection bounds |uhat_1| <= d_M1");
    v.Field("k0_rho2", &k0_rho2, GreaterThan(1.0), "-", "rho_2,0 = max(k0_rho2 |y_2(0)|, rho_2,inf)");
    v.Field("l2", &l2, Positive(), "1/s", "decay rates of the second-loop envelope rho_2");
    v.Field("rho2_inf", &rho2_inf, Positive(), "rad/s", "final width of rho_2");
    v.Field("k3", &k3, Positive(), "N m", "second-loop gains: [tau_2, tau_3] = -k_3 q_2 kappa_2 - uhat_2");
    v.Field("Gamma2", &Gamma2, NonNegative(), "1/s", "adaptation rate of uhat_2 (scalar)");
    v.Field("d_M2", &d_M2, NonNegative(), "N m", "projection bounds |uhat_2| <= d_M2");
    v.Field("xi_eps", &xi_eps, Open(0.0, 1.0), "-", "|xi| = |y / rho| is clipped to 1 - xi_eps before atanh");
    v.Field("u_floor", &u_floor, Positive(), "m/s", "u_s = max(u, u_floor) in r_d, q_d");
    limits.VisitFields(v);
  }
};

/// GAPPC gains: the shared loop gains plus the LOS "gaze" virtual vehicle (SPEC 3.2) and the
/// event-triggered first-loop envelope (SPEC 3.1):
///   psi_d = atan2(y_d - y, x_d - x),  theta_d = atan2(z - z_d, |(x - x_d, y - y_d)|),
///   psi_v, theta_v = the LOS angles reached with rate limits r_v t_1, q_v t_1,
///   eta_1v = eta_1 + R(theta_v, psi_v) [u_v, 0, 0] t_1,
///   y_v = R^T { R(theta_v, psi_v) [u_v, 0, 0] - eta_1d_dot + K_1 (eta_1v - eta_1d) },
///   rho_1,inf = max(k_rho o |y_v|, rho_d),
///   rho_1i(t) = (rho_1i,0 - rho_1i,inf(t)) exp(-l_1i (t - t_0)) + rho_1i,inf(t),
///   reset (t_0 = t, all components) when any |y_1i| >= rho_1i, with
///   rho_1i,0 = max(k0_rho1 |y_1i(t_0)|, rho_1i,inf(t_0), rho_d).
struct GappcGains : PrescribedPerformanceLoopGains {
  /// one_step: re-created at the real pose every step (SPEC D); persistent: integrated from the
  /// initial pose (SPEC 3.2 alternative reading).
  enum class VirtualVehicle { kOneStep, kPersistent };
  static constexpr std::array<const char*, 2> kVirtualVehicleNames{"one_step", "persistent"};

  VirtualVehicle virtual_vehicle{VirtualVehicle::kOneStep};
  double u_v{1.0};                       // m/s, virtual vehicle surge speed
  double q_v{0.17};                      // rad/s, virtual vehicle pitch-rate limit
  double r_v{0.17};                      // rad/s, virtual vehicle yaw-rate limit
  Eigen::Vector3d k_rho{0.4, 0.1, 0.2};  // -, rho_1,inf = max(k_rho |y_v|, rho_d)
  double rho_d{0.001};                   // m/s, floor of rho_1,inf
  bool event_trigger{true};              // reset rho_1 when y_1 leaves it
  bool reset_floor{true};                // rho_1,0 = max(k0 |y_1|, rho_1,inf, rho_d) (off: k0 |y_1|)
  double los_tangent_distance{0.0};      // m, below this target distance use the path-tangent angles (0: never)

  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    PrescribedPerformanceLoopGains::VisitFields(v);
    v.Choice("virtual_vehicle",
             &virtual_vehicle,
             kVirtualVehicleNames,
             "one_step: LOS virtual vehicle re-created at the real pose each step | persistent: integrated from t = 0");
    v.Field("u_v", &u_v, Positive(), "m/s", "virtual vehicle surge speed");
    v.Field("q_v", &q_v, Positive(), "rad/s", "virtual vehicle pitch-rate limit");
    v.Field("r_v", &r_v, Positive(), "rad/s", "virtual vehicle yaw-rate limit");
    v.Field("k_rho", &k_rho, NonNegative(), "-", "rho_1,inf = max(k_rho |y_v|, rho_d) (0: constant rho_d)");
    v.Field("rho_d", &rho_d, Positive(), "m/s", "floor of rho_1,inf and of the reset value rho_1,0");
    v.Flag("event_trigger", &event_trigger, "restart rho_1 (all components) whenever some |y_1i| >= rho_1i");
    v.Flag(
        "reset_floor", &reset_floor, "rho_1,0 = max(k0_rho1 |y_1|, rho_1,inf, rho_d); false: k0_rho1 |y_1| (>= 1e-9)");
    v.Field("los_tangent_distance",
            &los_tangent_distance,
            NonNegative(),
            "m",
            "use the path-tangent angles when |eta_1d - eta_1| is below this (0: never)");
  }
};

/// PPC gains (SPEC 4): the shared loop gains with a time-only first-loop envelope
///   rho_1i(t) = (rho_1i,0 - rho_1i,inf) exp(-l_1i t) + rho_1i,inf,
///   rho_1i,0 = max(k0_rho1 |y_1i(0)|, rho_1i,inf), no reset (xi is clipped instead).
struct PpcGains : PrescribedPerformanceLoopGains {
  Eigen::Vector3d rho1_inf{0.05, 0.05, 0.05};  // m/s, constant final width of rho_1

  void Validate() const;
  /// The loop gains' rule, and rho1_inf no narrower than the target's noise on y_1 (gain_scaling.hpp).
  void Rescale(const GainScale& s);

  void VisitFields(FieldVisitor& v) {
    PrescribedPerformanceLoopGains::VisitFields(v);
    v.Field("rho1_inf", &rho1_inf, Positive(), "m/s", "constant final width of the first-loop envelope");
  }
};

/// The error transformation of SPEC 3.3 for one component.
struct TransformedError {
  double xi;     ///< y / rho clipped to [-(1 - eps), 1 - eps]
  double kappa;  ///< atanh(xi)
  double q;      ///< 1 / (1 - xi^2) = d kappa / d xi
};

/// xi = clip(y / rho, +-(1 - xi_eps)), kappa = atanh(xi), q = 1 / (1 - xi^2). Requires rho > 0.
TransformedError TransformError(double y, double rho, double xi_eps);

/// Discrete projection of SPEC 3.4: clip(x + step, -bound, bound). At the bound an outward step
/// leaves x there and an inward step moves it.
double ProjectedStep(double x, double step, double bound);

/// GAPPC ("gappc") or PPC ("ppc") on the double loop of SPEC 2. Uses no model parameters.
/// The first Compute() after construction or Reset() initialises the envelopes from y_1(0), y_2(0).
class PrescribedPerformanceController final : public Controller {
 public:
  enum class Envelope { kGaze, kTimeOnly };

  /// GAPPC. Validates the gains; `period` is the control period t_1 (s).
  PrescribedPerformanceController(const GappcGains& gains, double period);
  /// PPC. Validates the gains; `period` is the control period t_1 (s).
  PrescribedPerformanceController(const PpcGains& gains, double period);

  std::string name() const override { return envelope_ == Envelope::kGaze ? "gappc" : "ppc"; }
  void Reset() override;
  /// CAUTION: hot loop. One step of SPEC 3.5 (PPC: steps 2 and the trigger of 3 are skipped).
  void Compute(double t, const Measurement& m, const Reference& ref, Input* tau) override;
  /// y1_1..3, rho1_1..3, rho1_inf_1..3, xi1_1..3, kappa1_1..3, trigger, y2_1..2, rho2_1..2,
  /// xi2_1..2, kappa2_1..2, uhat1_1..3, uhat2_1..2, q_d, r_d. `trigger` is 1 when rho_1 was
  /// (re)started this step from the floored rho_1,0 (the initialisation call and every reset).
  /// uhat are the values after this step's update; xi the clipped values.
  const std::vector<std::string>& signal_names() const override;
  void GetSignals(double* out) const override;
  /// The signals, once (controller.hpp).
  template <class V>
  void VisitSignals(V& v) const {
    v("y1", y1_);
    v("rho1", rho1_);
    v("rho1_inf", rho1_inf_);
    v("xi1", xi1_);
    v("kappa1", kappa1_);
    v("trigger", trigger_);
    v("y2", y2_);
    v("rho2", rho2_);
    v("xi2", xi2_);
    v("kappa2", kappa2_);
    v("uhat1", uhat1_);
    v("uhat2", uhat2_);
    v("q_d", q_d_);
    v("r_d", r_d_);
  }

  Envelope envelope() const { return envelope_; }
  /// The gains in use (for PPC the gaze fields are unused).
  const GappcGains& gains() const { return gains_; }

 private:
  // the constants of Compute: decay factors, cos and sin of the virtual vehicle's rate limits
  void Precompute();
  // one LOS virtual-vehicle step from the pose (p, theta, psi), with `a` = TrigOf(theta, psi),
  // toward the reference
  void VirtualStep(const Eigen::Vector3d& p,
                   double theta,
                   double psi,
                   const AttitudeTrig& a,
                   const Reference& ref,
                   Eigen::Vector3d* p_v,
                   double* theta_v,
                   double* psi_v,
                   Eigen::Vector3d* forward) const;
  // rho_1,0 from y_1 and rho_1,inf (with or without the floor)
  Eigen::Vector3d RhoZero(const Eigen::Vector3d& y1, const Eigen::Vector3d& rho_inf) const;

  Envelope envelope_;
  GappcGains gains_;
  Eigen::Vector3d rho1_inf_fixed_{Eigen::Vector3d::Zero()};  // m/s, PPC only
  double cos_r_step_{1.0}, sin_r_step_{0.0};                 // of r_v t_1
  double cos_q_step_{1.0}, sin_q_step_{0.0};                 // of q_v t_1

  // state
  bool initialised_{false};
  ExponentialDecay<3> decay1_;  // e^{-l_1 (t - t_0)}, t_0 the start of the current rho_1
  ExponentialDecay<2> decay2_;  // e^{-l_2 (t - t_init)}, t_init the first call
  Eigen::Vector3d rho1_0_{Eigen::Vector3d::Zero()};
  Eigen::Vector2d rho2_0_{Eigen::Vector2d::Zero()};
  Eigen::Vector3d uhat1_{Eigen::Vector3d::Zero()};
  Eigen::Vector2d uhat2_{Eigen::Vector2d::Zero()};
  Eigen::Vector3d p_v_{Eigen::Vector3d::Zero()};  // persistent virtual vehicle: position (m)
  double theta_v_{0.0}, psi_v_{0.0};              // and attitude (rad)

  // last signals
  Eigen::Vector3d y1_{Eigen::Vector3d::Zero()}, rho1_{Eigen::Vector3d::Zero()}, rho1_inf_{Eigen::Vector3d::Zero()},
      xi1_{Eigen::Vector3d::Zero()}, kappa1_{Eigen::Vector3d::Zero()};
  Eigen::Vector2d y2_{Eigen::Vector2d::Zero()}, rho2_{Eigen::Vector2d::Zero()}, xi2_{Eigen::Vector2d::Zero()},
      kappa2_{Eigen::Vector2d::Zero()};
  double trigger_{0.0}, q_d_{0.0}, r_d_{0.0};
};

}  // namespace auv
