#include "equation_error.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace auv::fitter::internal {
namespace {

// the parameters, kFitParamNames order
enum { m11, m22, m33, m55, m66, Xu, Xuu, Yv, Yvv, Zw, Zww, Mq, Mqq, Nr, Nrr, R, WB };
// the extended terms, kExtendedFitParamNames order, from the layout's offset
enum { eYrdot, eNvdot, eZqdot, eMwdot, eYr, eNv, eZq, eMw, eYuv, eYur, eZuw, eZuq, eMuw, eMuq, eNuv, eNur };
// the regressors integrated over a window
enum { gVR, gWQ, gU, gUU, gTau1, gUR, gV, gVV, gUQ, gW, gWW, gCos, gUW, gQ, gQQ, gSin, gTau2, gUV, gR, gRR, gTau3, gN };

using Row = Eigen::Matrix<double, 1, Eigen::Dynamic>;

// the constants of the model that move to the right-hand side
struct KnownTerms {
  double pitch_munk_sign;  // - : sign of the Munk moment's mass difference
  double m_xg;             // kg m
  double restoring_x;      // N m, x_G W - x_B B
};

// one window [t_a, t_b] of a log: the state at its ends and the integrals of every regressor
struct Window {
  const State& xa;
  const State& xb;
  double I[gN];

  // the change of state component i over the window
  double Change(int i) const { return xb[i] - xa[i]; }
};

// the equations of the window, stacked
struct Equations {
  std::vector<Row> rows;
  std::vector<double> rhs;
};

// trapezoid integrals over [t_a, t_b] of every regressor; the input is held over [t_k, t_k+1]
// and integrated by the rectangle rule
void IntegrateWindow(const IdentLog& log, std::size_t a, std::size_t b, double (&I)[gN]) {
  for (int i = 0; i < gN; ++i) I[i] = 0.0;
  for (std::size_t k = a; k <= b; ++k) {
    const double wt = (k == a || k == b) ? 0.5 * log.dt : log.dt;
    const State& x = log.x[k];
    const double u = x[kU], v = x[kV], w = x[kW], q = x[kQ], r = x[kR], th = x[kTheta];
    const Input& tau = log.tau[k];
    const double g[gN] = {v * r,
                          w * q,
                          u,
                          std::abs(u) * u,
                          0,
                          u * r,
                          v,
                          std::abs(v) * v,
                          u * q,
                          w,
                          std::abs(w) * w,
                          std::cos(th),
                          u * w,
                          q,
                          std::abs(q) * q,
                          std::sin(th),
                          0,
                          u * v,
                          r,
                          std::abs(r) * r,
                          0};
    for (int i = 0; i < gN; ++i) I[i] += wt * g[i];
    if (k < b) {
      I[gTau1] += log.dt * tau[0];
      I[gTau2] += log.dt * tau[1];
      I[gTau3] += log.dt * tau[2];
    }
  }
}

// surge: m11 du - m22 \int v r + m33 \int w q + X_u \int u + X_uu \int |u| u + (W - B) \int sin theta
// = \int tau_1 (the extended model's surge row has no further term)
void SurgeRow(const Window& w, Row* row, double* rhs) {
  row->setZero();
  (*row)[m11] = w.Change(kU);
  (*row)[m22] = -w.I[gVR];
  (*row)[m33] = w.I[gWQ];
  (*row)[Xu] = w.I[gU];
  (*row)[Xuu] = w.I[gUU];
  (*row)[WB] = w.I[gSin];
  *rhs = w.I[gTau1];
}

// sway: m22 dv + m11 \int u r + Y_v \int v + Y_vv \int |v| v = 0; extended: M26 = m x_G - Y_rdot
// multiplies r_dot; lift and cross damping enter with +
void SwayRow(const Window& w, const FitLayout& layout, const KnownTerms& c, Row* row, double* rhs) {
  const int ext = layout.extended_offset();
  row->setZero();
  (*row)[m22] = w.Change(kV);
  (*row)[m11] = w.I[gUR];
  (*row)[Yv] = w.I[gV];
  (*row)[Yvv] = w.I[gVV];
  double b = 0.0;
  if (layout.extended) {
    (*row)[ext + eYrdot] = -w.Change(kR);
    b -= c.m_xg * w.Change(kR);
    (*row)[ext + eYuv] = -w.I[gUV];
    (*row)[ext + eYur] = -w.I[gUR];
    (*row)[ext + eYr] = -w.I[gR];
  }
  *rhs = b;
}

// heave: m33 dw - m11 \int u q + Z_w \int w + Z_ww \int |w| w - (W - B) \int cos theta = 0;
// extended: M35 = -m x_G - Z_qdot multiplies q_dot
void HeaveRow(const Window& w, const FitLayout& layout, const KnownTerms& c, Row* row, double* rhs) {
  const int ext = layout.extended_offset();
  row->setZero();
  (*row)[m33] = w.Change(kW);
  (*row)[m11] = -w.I[gUQ];
  (*row)[Zw] = w.I[gW];
  (*row)[Zww] = w.I[gWW];
  (*row)[WB] = -w.I[gCos];
  double b = 0.0;
  if (layout.extended) {
    (*row)[ext + eZqdot] = -w.Change(kQ);
    b += c.m_xg * w.Change(kQ);
    (*row)[ext + eZuw] = -w.I[gUW];
    (*row)[ext + eZuq] = -w.I[gUQ];
    (*row)[ext + eZq] = -w.I[gQ];
  }
  *rhs = b;
}

// pitch: m55 dq - s (m33 - m11) \int u w + M_q \int q + M_qq \int |q| q + restoring \int sin theta
// = \int tau_2; extended: M53 = -m x_G - M_wdot multiplies w_dot; - (x_G W - x_B B) cos(theta)
// - m x_G u q, held
void PitchRow(const Window& w, const FitLayout& layout, const KnownTerms& c, Row* row, double* rhs) {
  const int ext = layout.extended_offset();
  row->setZero();
  (*row)[m55] = w.Change(kQ);
  (*row)[m33] = -c.pitch_munk_sign * w.I[gUW];
  (*row)[m11] = c.pitch_munk_sign * w.I[gUW];
  (*row)[Mq] = w.I[gQ];
  (*row)[Mqq] = w.I[gQQ];
  (*row)[R] = w.I[gSin];
  double b = w.I[gTau2];
  if (layout.extended) {
    (*row)[ext + eMwdot] = -w.Change(kW);
    b += c.m_xg * w.Change(kW);
    b -= c.restoring_x * w.I[gCos] + c.m_xg * w.I[gUQ];
    (*row)[ext + eMuw] = -w.I[gUW];
    (*row)[ext + eMuq] = -w.I[gUQ];
    (*row)[ext + eMw] = -w.I[gW];
  }
  *rhs = b;
}

// yaw: m66 dr + (m22 - m11) \int u v + N_r \int r + N_rr \int |r| r = \int tau_3; extended:
// M62 = m x_G - N_vdot multiplies v_dot; - m x_G u r, held
void YawRow(const Window& w, const FitLayout& layout, const KnownTerms& c, Row* row, double* rhs) {
  const int ext = layout.extended_offset();
  row->setZero();
  (*row)[m66] = w.Change(kR);
  (*row)[m22] = w.I[gUV];
  (*row)[m11] = -w.I[gUV];
  (*row)[Nr] = w.I[gR];
  (*row)[Nrr] = w.I[gRR];
  double b = w.I[gTau3];
  if (layout.extended) {
    (*row)[ext + eNvdot] = -w.Change(kV);
    b -= c.m_xg * w.Change(kV) + c.m_xg * w.I[gUR];
    (*row)[ext + eNuv] = -w.I[gUV];
    (*row)[ext + eNur] = -w.I[gUR];
    (*row)[ext + eNv] = -w.I[gV];
  }
  *rhs = b;
}

// the five equations of every window of `interval_s` of every log, in log, window, channel order
Equations StackEquations(const std::vector<IdentLog>& logs,
                         const FitLayout& layout,
                         const KnownTerms& c,
                         double interval_s) {
  Equations eq;
  Row row(layout.size());
  double rhs = 0.0;
  const auto push = [&eq, &row, &rhs] {
    eq.rows.push_back(row);
    eq.rhs.push_back(rhs);
  };
  for (const IdentLog& log : logs) {
    const long n = std::max(1L, std::lround(interval_s / log.dt));
    for (std::size_t a = 0; a + static_cast<std::size_t>(n) < log.rows(); a += static_cast<std::size_t>(n)) {
      const std::size_t b = a + static_cast<std::size_t>(n);
      Window w{log.x[a], log.x[b], {}};
      IntegrateWindow(log, a, b, w.I);
      SurgeRow(w, &row, &rhs);
      push();
      SwayRow(w, layout, c, &row, &rhs);
      push();
      HeaveRow(w, layout, c, &row, &rhs);
      push();
      PitchRow(w, layout, c, &row, &rhs);
      push();
      YawRow(w, layout, c, &row, &rhs);
      push();
    }
  }
  return eq;
}

// the parameters the regression estimates: neither fixed nor the actuators'
std::vector<int> FreeParameters(const std::vector<bool>& fixed, const FitLayout& layout) {
  std::vector<int> free_idx;
  for (int i = 0; i < layout.size(); ++i) {
    if (!fixed[static_cast<std::size_t>(i)] && !layout.IsActuator(i)) free_idx.push_back(i);
  }
  return free_idx;
}

// least squares A z = y on the free columns, the fixed parameters' terms moved to y, columns
// scaled to unit norm (masses ~100, rates ~0.1) so the problem stays well conditioned; finite
// estimates replace the entries of *out
void SolveFree(const Equations& eq,
               int np,
               const std::vector<double>& initial,
               const std::vector<bool>& fixed,
               const std::vector<int>& free_idx,
               std::vector<double>* out) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(eq.rows.size()), static_cast<Eigen::Index>(free_idx.size()));
  Eigen::VectorXd y(static_cast<Eigen::Index>(eq.rows.size()));
  for (std::size_t k = 0; k < eq.rows.size(); ++k) {
    double b = eq.rhs[k];
    for (int i = 0; i < np; ++i) {
      if (fixed[static_cast<std::size_t>(i)]) b -= eq.rows[k][i] * initial[static_cast<std::size_t>(i)];
    }
    y[static_cast<Eigen::Index>(k)] = b;
    for (std::size_t j = 0; j < free_idx.size(); ++j) {
      A(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = eq.rows[k][free_idx[j]];
    }
  }
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j) {
    if (!(scale[j] > 0)) scale[j] = 1.0;
  }
  const Eigen::VectorXd z = (A * scale.cwiseInverse().asDiagonal()).colPivHouseholderQr().solve(y);
  for (std::size_t j = 0; j < free_idx.size(); ++j) {
    const double v = z[static_cast<Eigen::Index>(j)] / scale[static_cast<Eigen::Index>(j)];
    if (std::isfinite(v)) (*out)[static_cast<std::size_t>(free_idx[j])] = v;
  }
}

// bounds, with a margin that keeps the start well inside them: masses and drag positive, m22 and
// m33 above m11; otherwise keep the initial value
void KeepInsideBounds(const std::vector<double>& initial, std::vector<double>* out) {
  std::vector<double>& o = *out;
  for (int i = 0; i < kFitRestoring; ++i) {
    if (!(o[static_cast<std::size_t>(i)] > 1e-3 * initial[static_cast<std::size_t>(i)])) {
      o[static_cast<std::size_t>(i)] = initial[static_cast<std::size_t>(i)];
    }
  }
  if (!(o[m22] - o[m11] > 1e-3 * (initial[m22] - initial[m11])) ||
      !(o[m33] - o[m11] > 1e-3 * (initial[m33] - initial[m11]))) {
    for (int i : {m11, m22, m33}) o[i] = initial[i];
  }
}

}  // namespace

std::vector<double> EquationErrorEstimate(const std::vector<IdentLog>& logs,
                                          const std::vector<double>& initial,
                                          const std::vector<bool>& fixed,
                                          const FitLayout& layout,
                                          double pitch_munk_sign,
                                          double m_xg,
                                          double restoring_x,
                                          double interval_s) {
  const Equations eq = StackEquations(logs, layout, KnownTerms{pitch_munk_sign, m_xg, restoring_x}, interval_s);
  std::vector<double> out = initial;
  const std::vector<int> free_idx = FreeParameters(fixed, layout);
  if (eq.rows.size() < free_idx.size() || free_idx.empty()) return out;
  SolveFree(eq, layout.size(), initial, fixed, free_idx, &out);
  KeepInsideBounds(initial, &out);
  return out;
}

}  // namespace auv::fitter::internal
