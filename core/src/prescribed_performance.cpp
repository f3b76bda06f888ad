#include "auv/prescribed_performance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "auv/angles.hpp"
#include "auv/error_system.hpp"
#include "auv/rotation.hpp"
#include "auv/state.hpp"

namespace auv {

namespace {

// absolute floor of rho_1,0 when the reset floor is switched off (avoids 0/0 in xi)
constexpr double kRhoMin = 1e-9;

double Sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

void PrescribedPerformanceLoopGains::Validate() const {
  PrescribedPerformanceLoopGains copy = *this;
  CheckFieldRules(copy, "gains");
}

void PrescribedPerformanceLoopGains::Rescale(const GainScale& s) {
  k2[0] = s.Force(k2[0]);
  Gamma1[0] = s.Force(Gamma1[0]);
  d_M1[0] = s.Force(d_M1[0]);
  k3[0] = s.Pitch(k3[0]);
  k3[1] = s.Yaw(k3[1]);
  d_M2[0] = s.Pitch(d_M2[0]);
  d_M2[1] = s.Yaw(d_M2[1]);
  Gamma2 *= std::min(s.pitch, s.yaw);
  limits.Rescale(s);
}

void PpcGains::Rescale(const GainScale& s) {
  PrescribedPerformanceLoopGains::Rescale(s);
  for (int i = 0; i < 3; ++i) rho1_inf[i] = std::max(rho1_inf[i], s.NoiseFloorY1(k1[i]));
}

void GappcGains::Validate() const {
  GappcGains copy = *this;
  CheckFieldRules(copy, "gappc gains");
}

void PpcGains::Validate() const {
  PpcGains copy = *this;
  CheckFieldRules(copy, "ppc gains");
}

TransformedError TransformError(double y, double rho, double xi_eps) {
  assert(rho > 0 && xi_eps > 0 && xi_eps < 1);
  const double lim = 1.0 - xi_eps;
  TransformedError e;
  e.xi = std::clamp(y / rho, -lim, lim);
  e.kappa = 0.5 * std::log((1.0 + e.xi) / (1.0 - e.xi));  // atanh(xi)
  e.q = 1.0 / (1.0 - e.xi * e.xi);
  return e;
}

double ProjectedStep(double x, double step, double bound) {
  assert(bound >= 0);
  return std::clamp(x + step, -bound, bound);
}

PrescribedPerformanceController::PrescribedPerformanceController(const GappcGains& gains, double period)
    : Controller(period), envelope_(Envelope::kGaze), gains_(gains) {
  gains_.Validate();
  Precompute();
}

PrescribedPerformanceController::PrescribedPerformanceController(const PpcGains& gains, double period)
    : Controller(period), envelope_(Envelope::kTimeOnly) {
  gains.Validate();
  static_cast<PrescribedPerformanceLoopGains&>(gains_) = gains;
  gains_.event_trigger = false;
  gains_.reset_floor = true;
  rho1_inf_fixed_ = gains.rho1_inf;
  Precompute();
}

void PrescribedPerformanceController::Precompute() {
  const double dt = period();
  decay1_ = ExponentialDecay<3>(gains_.l1.array(), dt);
  decay2_ = ExponentialDecay<2>(gains_.l2.array(), dt);
  cos_r_step_ = std::cos(gains_.r_v * dt);
  sin_r_step_ = std::sin(gains_.r_v * dt);
  cos_q_step_ = std::cos(gains_.q_v * dt);
  sin_q_step_ = std::sin(gains_.q_v * dt);
}

void PrescribedPerformanceController::Reset() {
  initialised_ = false;
  rho1_0_.setZero();
  rho2_0_.setZero();
  uhat1_.setZero();
  uhat2_.setZero();
  p_v_.setZero();
  theta_v_ = psi_v_ = 0.0;
  y1_.setZero();
  rho1_.setZero();
  rho1_inf_.setZero();
  xi1_.setZero();
  kappa1_.setZero();
  y2_.setZero();
  rho2_.setZero();
  xi2_.setZero();
  kappa2_.setZero();
  trigger_ = q_d_ = r_d_ = 0.0;
}

void PrescribedPerformanceController::VirtualStep(const Eigen::Vector3d& p,
                                                  double theta,
                                                  double psi,
                                                  const AttitudeTrig& a,
                                                  const Reference& ref,
                                                  Eigen::Vector3d* p_v,
                                                  double* theta_v,
                                                  double* psi_v,
                                                  Eigen::Vector3d* forward) const {
  const GappcGains& g = gains_;
  const double dt = period();
  // los direction toward eta_1d (SPEC 3.2: psi_d = atan2(y_d - y, x_d - x), theta_d = atan2(z - z_d,
  // |(x_d - x, y_d - y)|)); the path tangent instead when the target is closer than los_tangent_distance
  Eigen::Vector3d dir = ref.position - p;
  if (g.los_tangent_distance > 0.0 && dir.norm() < g.los_tangent_distance) dir = ref.velocity;
  const double horiz = std::sqrt(dir.x() * dir.x() + dir.y() * dir.y());
  const double dist = std::sqrt(horiz * horiz + dir.z() * dir.z());
  // cos, sin of psi_d and theta_d from the direction itself (psi_d = 0 straight above or below,
  // theta_d = 0 on the target)
  const double cpd = horiz > 0.0 ? dir.x() / horiz : 1.0, spd = horiz > 0.0 ? dir.y() / horiz : 0.0;
  const double ctd = dist > 0.0 ? horiz / dist : 1.0, std_ = dist > 0.0 ? -dir.z() / dist : 0.0;
  // the heading error WrapPi(psi_d - psi) as the angle from (cos psi, sin psi) to (cos psi_d, sin psi_d)
  const double e_psi = std::atan2(spd * a.cp - cpd * a.sp, cpd * a.cp + spd * a.sp);
  const double theta_d = std::atan2(-dir.z(), horiz);
  const double e_theta = theta_d - theta;

  // attainable angles under the rate limits r_v t_1, q_v t_1; their cos and sin by the angle sum
  double cpv = cpd, spv = spd, ctv = ctd, stv = std_;
  if (std::abs(e_psi) < g.r_v * dt) {
    *psi_v = psi + e_psi;
  } else {
    const double s = Sign(e_psi);
    *psi_v = psi + s * g.r_v * dt;
    cpv = a.cp * cos_r_step_ - s * a.sp * sin_r_step_;
    spv = a.sp * cos_r_step_ + s * a.cp * sin_r_step_;
  }
  if (std::abs(e_theta) < g.q_v * dt) {
    *theta_v = theta_d;
  } else {
    const double s = Sign(e_theta);
    *theta_v = theta + s * g.q_v * dt;
    ctv = a.ct * cos_q_step_ - s * a.st * sin_q_step_;
    stv = a.st * cos_q_step_ + s * a.ct * sin_q_step_;
  }
  // one step of the virtual vehicle at surge speed u_v along its body x axis R(theta_v, psi_v) e_1
  *forward = Eigen::Vector3d(cpv * ctv, spv * ctv, -stv);
  *p_v = p + (g.u_v * dt) * *forward;
}

Eigen::Vector3d PrescribedPerformanceController::RhoZero(const Eigen::Vector3d& y1,
                                                         const Eigen::Vector3d& rho_inf) const {
  const Eigen::Vector3d k0y = gains_.k0_rho1 * y1.cwiseAbs();
  if (envelope_ == Envelope::kTimeOnly) return k0y.cwiseMax(rho_inf);
  if (!gains_.reset_floor) return k0y.cwiseMax(kRhoMin);
  return k0y.cwiseMax(rho_inf).cwiseMax(gains_.rho_d);
}

void PrescribedPerformanceController::Compute(double t, const Measurement& m, const Reference& ref, Input* tau) {
  const GappcGains& g = gains_;
  const double dt = period();
  const bool first = !initialised_;

  // first-loop error y_1 = R^T (eta_1_dot - eta_1d_dot + K_1 eta_1e)  (eq. 4)
  const Eigen::Matrix3d R = m.R();
  y1_ = FirstLoopError(R, m, ref, g.k1);

  // final envelope width: gaze virtual vehicle (GAPPC) or constant (PPC)
  if (envelope_ == Envelope::kGaze) {
    if (first) {
      p_v_ = m.eta1;
      theta_v_ = m.theta();
      psi_v_ = m.psi();
    }
    Eigen::Vector3d p_v, forward;
    double theta_v = 0.0, psi_v = 0.0;
    if (g.virtual_vehicle == GappcGains::VirtualVehicle::kOneStep) {
      VirtualStep(m.eta1, m.theta(), m.psi(), m.trig(), ref, &p_v, &theta_v, &psi_v, &forward);
    } else {
      VirtualStep(p_v_, theta_v_, psi_v_, TrigOf(theta_v_, psi_v_), ref, &p_v, &theta_v, &psi_v, &forward);
      p_v_ = p_v;
      theta_v_ = theta_v;
      psi_v_ = psi_v;
    }
    // y_v = R^T { R(eta_2v) v_vir - eta_1d_dot + K_1 (eta_1v - eta_1d) }
    const Eigen::Vector3d v_vir = g.u_v * forward;
    const Eigen::Vector3d y_v = R.transpose() * (v_vir - ref.velocity + g.k1.cwiseProduct(p_v - ref.position));
    rho1_inf_ = g.k_rho.cwiseProduct(y_v.cwiseAbs()).cwiseMax(g.rho_d);
  } else {
    rho1_inf_ = rho1_inf_fixed_;
  }

  // first-loop envelope; initialise it on the first call
  trigger_ = 0.0;
  if (first) {
    decay1_.Restart(t);
    decay2_.Restart(t);
    rho1_0_ = RhoZero(y1_, rho1_inf_);
    trigger_ = 1.0;
  }
  const ExponentialDecay<3>::Array& decay1 = decay1_.At(t);  // e^{-l_1 (t - t_0)}
  for (int i = 0; i < 3; ++i) {
    rho1_[i] = (rho1_0_[i] - rho1_inf_[i]) * decay1[i] + rho1_inf_[i];
  }
  // event trigger, checked before the transformation: restart all components from the floored rho_0
  if (g.event_trigger && !first && (y1_.cwiseAbs().array() >= rho1_.array()).any()) {
    decay1_.Restart(t);
    rho1_0_ = RhoZero(y1_, rho1_inf_);
    rho1_ = rho1_0_;
    trigger_ = 1.0;
  }

  // error transformation and the first-loop laws
  Eigen::Vector3d q1;
  for (int i = 0; i < 3; ++i) {
    const TransformedError te = TransformError(y1_[i], rho1_[i], g.xi_eps);
    xi1_[i] = te.xi;
    kappa1_[i] = te.kappa;
    q1[i] = te.q;
  }
  const Eigen::Vector3d law = g.k2.cwiseProduct(q1).cwiseProduct(kappa1_);
  const double u_s = std::max(m.u, g.u_floor);
  const double tau1 = -law[0] - uhat1_[0];
  r_d_ = (-law[1] - uhat1_[1]) / u_s;
  q_d_ = (law[2] + uhat1_[2]) / u_s;

  // fast dynamic compensation, discrete projection onto |uhat_1| <= d_M1
  for (int i = 0; i < 3; ++i) {
    uhat1_[i] = ProjectedStep(uhat1_[i], dt * g.Gamma1[i] * q1[i] * kappa1_[i], g.d_M1[i]);
  }

  // second loop: y_2 = [q - q_d, r - r_d] inside a plain exponential envelope
  y2_ = Eigen::Vector2d(m.q - q_d_, m.r - r_d_);
  if (first) rho2_0_ = (g.k0_rho2 * y2_.cwiseAbs()).cwiseMax(g.rho2_inf);
  Eigen::Vector2d q2;
  const ExponentialDecay<2>::Array& decay2 = decay2_.At(t);  // e^{-l_2 t}
  for (int i = 0; i < 2; ++i) {
    rho2_[i] = (rho2_0_[i] - g.rho2_inf[i]) * decay2[i] + g.rho2_inf[i];
    const TransformedError te = TransformError(y2_[i], rho2_[i], g.xi_eps);
    xi2_[i] = te.xi;
    kappa2_[i] = te.kappa;
    q2[i] = te.q;
  }
  const Eigen::Vector2d tau23 = -g.k3.cwiseProduct(q2).cwiseProduct(kappa2_) - uhat2_;
  for (int i = 0; i < 2; ++i) {
    uhat2_[i] = ProjectedStep(uhat2_[i], dt * g.Gamma2 * q2[i] * kappa2_[i], g.d_M2[i]);
  }

  // optional actuator limits (SPEC 3.5 step 6)
  *tau = Input(tau1, tau23[0], tau23[1]);
  g.limits.Apply(tau);
  initialised_ = true;
}

const std::vector<std::string>& PrescribedPerformanceController::signal_names() const {
  static const std::vector<std::string> kNames = SignalNamesOf(*this);
  return kNames;
}

void PrescribedPerformanceController::GetSignals(double* out) const { WriteSignals(*this, out); }

}  // namespace auv
