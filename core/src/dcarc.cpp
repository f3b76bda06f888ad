#include "auv/dcarc.hpp"

#include <algorithm>
#include <cmath>

#include "auv/error_system.hpp"
#include "auv/state.hpp"

namespace auv {

namespace {

// regressors psi_11 .. psi_22 of SPEC 5 at the motion (u, v, w, q, r, theta)
struct Regressors {
  Eigen::Matrix<double, 5, 1> r11;
  Eigen::Vector3d r12, r13;
  Eigen::Matrix<double, 5, 1> r21;
  Eigen::Vector4d r22;
};

// `tt`, `st`: tan and sin of the pitch angle theta
void EvalRegressors(double u,
                    double v,
                    double w,
                    double q,
                    double r,
                    double tt,
                    double st,
                    const Eigen::Vector3d& sigma,
                    double qd_dot,
                    double rd_dot,
                    Regressors* out) {
  out->r11 << -r * v + q * w - sigma[0], v * r, -w * q, -u, -std::abs(u) * u;
  out->r12 << r * w * tt - sigma[1], -v, -std::abs(v) * v;
  out->r13 << -r * v * tt - sigma[2], -w, -std::abs(w) * w;
  out->r21 << u * w, -q, -std::abs(q) * q, -st, -qd_dot;
  out->r22 << -u * v, -r, -std::abs(r) * r, -rd_dot;
}

// componentwise discrete projection x <- clip(x + step, lo, hi)
template <class V>
void ProjectInto(const V& step, const V& lo, const V& hi, V* x) {
  *x = (*x + step).cwiseMax(lo).cwiseMin(hi);
}

}  // namespace

void DcarcGains::Rescale(const GainScale& s) {
  k_s1[0] = s.Force(k_s1[0]);
  h1[0] = s.Force(h1[0]);
  eps1[0] = s.Force(eps1[0]);  // h^2 / (4 eps) then scales with m11 as well
  k_s2[0] = s.Pitch(k_s2[0]);
  k_s2[1] = s.Yaw(k_s2[1]);
  h2[0] = s.Pitch(h2[0]);
  h2[1] = s.Yaw(h2[1]);
  eps2[0] = s.Pitch(eps2[0]);
  eps2[1] = s.Yaw(eps2[1]);
  gamma_d1[0] = s.Force(gamma_d1[0]);
  gamma_d2[0] = s.Pitch(gamma_d2[0]);
  gamma_d2[1] = s.Yaw(gamma_d2[1]);
  d_M1[0] = s.Force(d_M1[0]);
  d_M2[0] = s.Pitch(d_M2[0]);
  d_M2[1] = s.Yaw(d_M2[1]);
  const DcarcParameters a = DcarcParameters::FromVehicle(s.from), b = DcarcParameters::FromVehicle(s.to);
  auto rates = [](const auto& from, const auto& to, auto* gamma) {
    for (int i = 0; i < gamma->size(); ++i) {
      if (from[i] != 0.0) (*gamma)[i] *= std::abs(to[i] / from[i]);
    }
  };
  rates(a.th11, b.th11, &gamma_theta11);
  rates(a.th12, b.th12, &gamma_theta12);
  rates(a.th13, b.th13, &gamma_theta13);
  rates(a.th21, b.th21, &gamma_theta21);
  rates(a.th22, b.th22, &gamma_theta22);
  limits.Rescale(s);
}

void DcarcGains::Validate() const {
  DcarcGains copy = *this;
  CheckFieldRules(copy, "dcarc gains");
}

DcarcParameters DcarcParameters::FromVehicle(const VehicleParams& p) {
  DcarcParameters th;
  const double d2 = p.m22 - p.m11, d3 = p.m33 - p.m11;
  th.th11 << p.m11, p.m22, p.m33, p.Xu, p.Xuu;
  th.th12 << p.m22 / d2, p.Yv / d2, p.Yvv / d2;
  th.th13 << p.m33 / d3, p.Zw / d3, p.Zww / d3;
  th.th21 << d3, p.Mq, p.Mqq, p.restoring(), p.m55;
  th.th22 << d2, p.Nr, p.Nrr, p.m66;
  return th;
}

DcarcController::DcarcController(const DcarcGains& gains, const VehicleParams& nominal, double period)
    : Controller(period), gains_(gains) {
  gains_.Validate();
  nominal.Validate();
  th0_ = DcarcParameters::FromVehicle(nominal);
  // boxes [box_lo, box_hi] x vartheta_hat(0), ordered for negative entries
  auto box = [this](const auto& x0, auto* lo, auto* hi) {
    *lo = (gains_.box_lo * x0).cwiseMin(gains_.box_hi * x0);
    *hi = (gains_.box_lo * x0).cwiseMax(gains_.box_hi * x0);
  };
  box(th0_.th11, &lo_.th11, &hi_.th11);
  box(th0_.th12, &lo_.th12, &hi_.th12);
  box(th0_.th13, &lo_.th13, &hi_.th13);
  box(th0_.th21, &lo_.th21, &hi_.th21);
  box(th0_.th22, &lo_.th22, &hi_.th22);
  k1e_ = gains_.k_s1 + gains_.h1.cwiseProduct(gains_.h1).cwiseQuotient(4.0 * gains_.eps1);
  k2e_ = gains_.k_s2 + gains_.h2.cwiseProduct(gains_.h2).cwiseQuotient(4.0 * gains_.eps2);
  alpha_ = 1.0 - std::exp(-period / gains_.T_f);
  Reset();
}

void DcarcController::Reset() {
  th_ = th0_;
  dhat1_.setZero();
  dhat2_.setZero();
  qd_filt_ = rd_filt_ = 0.0;
  initialised_ = false;
  y1_.setZero();
  y2_.setZero();
  q_d_ = r_d_ = qd_dot_ = rd_dot_ = 0.0;
}

void DcarcController::Compute(double, const Measurement& m, const Reference& ref, Input* tau) {
  const DcarcGains& g = gains_;
  const double dt = period();

  // first-loop error and sigma = beta + S_1 y_1 (SPEC 2.1)
  const Eigen::Matrix3d R = m.R();
  const Eigen::Vector3d e_dot = m.eta1_dot - ref.velocity;
  y1_ = FirstLoopError(R, m, ref, g.k1);
  const Eigen::Vector3d beta = R.transpose() * (ref.acceleration - g.k1.cwiseProduct(e_dot));
  const AttitudeTrig& a = m.trig();
  const Eigen::Vector3d sigma = beta + RotationRateMatrixFromTan(a.st / a.ct, m.q, m.r) * y1_;

  // body components of the ground velocity stand in for the unmeasured v, w
  const Eigen::Vector3d nu_g = R.transpose() * m.eta1_dot;

  // reference motion along the path tangent: U_d, theta_r, q_r = theta_r_dot, r_r = psi_r_dot cos(theta_r)
  const Eigen::Vector3d& vd = ref.velocity;
  const Eigen::Vector3d& ad = ref.acceleration;
  const double h_sq = vd.x() * vd.x() + vd.y() * vd.y();
  const double hh = std::sqrt(h_sq);
  const double u_d = vd.norm();
  // theta_r = -atan2(vd_z, hh), from its sine and cosine (level when the reference stands still)
  const double cos_theta_r = u_d > 0.0 ? hh / u_d : 1.0;
  const double sin_theta_r = u_d > 0.0 ? -vd.z() / u_d : 0.0;
  double psi_r_dot = 0.0, theta_r_dot = 0.0;
  if (h_sq > 1e-12) {
    psi_r_dot = (vd.x() * ad.y() - vd.y() * ad.x()) / h_sq;
    const double h_dot = (vd.x() * ad.x() + vd.y() * ad.y()) / hh;
    theta_r_dot = -(hh * ad.z() - vd.z() * h_dot) / (h_sq + vd.z() * vd.z());
  }
  const double q_r = theta_r_dot;
  const double r_r = psi_r_dot * cos_theta_r;

  // robust-feedback gains k_s + h^2 / (4 eps) (constant: computed at construction)
  const Eigen::Vector3d& k1e = k1e_;
  const Eigen::Vector2d& k2e = k2e_;
  const bool desired = g.regressor == DcarcGains::Regressor::kDesired;

  // loop-1 regressors (the q_d, r_d derivative entries are filled in below)
  Regressors psi;
  if (desired) {
    EvalRegressors(u_d, 0.0, 0.0, q_r, r_r, sin_theta_r / cos_theta_r, sin_theta_r, sigma, 0.0, 0.0, &psi);
  } else {
    EvalRegressors(m.u, nu_g[1], nu_g[2], m.q, m.r, a.st / a.ct, a.st, sigma, 0.0, 0.0, &psi);
  }

  // loop-1 laws: tau_1, u_s r_d, -u_s q_d
  const double u_s = std::max(m.u, g.u_floor);
  const double tau1 = -psi.r11.dot(th_.th11) - dhat1_[0] - k1e[0] * y1_[0];
  const double us_rd = -psi.r12.dot(th_.th12) - dhat1_[1] - k1e[1] * y1_[1];
  const double us_mqd = -psi.r13.dot(th_.th13) - dhat1_[2] - k1e[2] * y1_[2];
  r_d_ = std::clamp(us_rd / u_s, -g.rate_limit, g.rate_limit);
  q_d_ = std::clamp(-us_mqd / u_s, -g.rate_limit, g.rate_limit);

  // dirty derivative s / (T_f s + 1) of the saturated commands (exact zero-order-hold filter)
  if (!initialised_) {
    qd_filt_ = q_d_;
    rd_filt_ = r_d_;
  }
  qd_dot_ = (q_d_ - qd_filt_) / g.T_f;
  rd_dot_ = (r_d_ - rd_filt_) / g.T_f;
  const double alpha = alpha_;  // 1 - exp(-t_1 / T_f)
  qd_filt_ += alpha * (q_d_ - qd_filt_);
  rd_filt_ += alpha * (r_d_ - rd_filt_);
  psi.r21[4] = -qd_dot_;
  psi.r22[3] = -rd_dot_;

  // loop 2 with the cross terms +u y_13, -u y_12 that cancel c_1 in V_dot
  y2_ = Eigen::Vector2d(m.q - q_d_, m.r - r_d_);
  const double tau2 = -psi.r21.dot(th_.th21) - dhat2_[0] - k2e[0] * y2_[0] + m.u * y1_[2];
  const double tau3 = -psi.r22.dot(th_.th22) - dhat2_[1] - k2e[1] * y2_[1] - m.u * y1_[1];

  // adaptation with discontinuous projection onto the boxes
  ProjectInto<Eigen::Matrix<double, 5, 1>>(
      dt * y1_[0] * g.gamma_theta11.cwiseProduct(psi.r11), lo_.th11, hi_.th11, &th_.th11);
  ProjectInto<Eigen::Vector3d>(dt * y1_[1] * g.gamma_theta12.cwiseProduct(psi.r12), lo_.th12, hi_.th12, &th_.th12);
  ProjectInto<Eigen::Vector3d>(dt * y1_[2] * g.gamma_theta13.cwiseProduct(psi.r13), lo_.th13, hi_.th13, &th_.th13);
  ProjectInto<Eigen::Matrix<double, 5, 1>>(
      dt * y2_[0] * g.gamma_theta21.cwiseProduct(psi.r21), lo_.th21, hi_.th21, &th_.th21);
  ProjectInto<Eigen::Vector4d>(dt * y2_[1] * g.gamma_theta22.cwiseProduct(psi.r22), lo_.th22, hi_.th22, &th_.th22);
  // fast dynamic compensation |d_hat| <= d_M
  ProjectInto<Eigen::Vector3d>(dt * g.gamma_d1.cwiseProduct(y1_), -g.d_M1, g.d_M1, &dhat1_);
  ProjectInto<Eigen::Vector2d>(dt * g.gamma_d2.cwiseProduct(y2_), -g.d_M2, g.d_M2, &dhat2_);

  *tau = Input(tau1, tau2, tau3);
  g.limits.Apply(tau);
  initialised_ = true;
}

const std::vector<std::string>& DcarcController::signal_names() const {
  static const std::vector<std::string> kNames = SignalNamesOf(*this);
  return kNames;
}

void DcarcController::GetSignals(double* out) const { WriteSignals(*this, out); }

}  // namespace auv
