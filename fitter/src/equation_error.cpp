#include "equation_error.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace auv::fitter::internal {

std::vector<double> EquationErrorEstimate(const std::vector<IdentLog>& logs,
                                          const std::vector<double>& initial,
                                          const std::vector<bool>& fixed,
                                          const FitLayout& layout,
                                          double pitch_munk_sign,
                                          double m_xg,
                                          double restoring_x,
                                          double interval_s) {
  enum { m11, m22, m33, m55, m66, Xu, Xuu, Yv, Yvv, Zw, Zww, Mq, Mqq, Nr, Nrr, R, WB };
  // the extended terms, kExtendedFitParamNames order, from the layout's offset
  enum { eYrdot, eNvdot, eZqdot, eMwdot, eYr, eNv, eZq, eMw, eYuv, eYur, eZuw, eZuq, eMuw, eMuq, eNuv, eNur };
  const int np = layout.size();
  const int ext = layout.extended_offset();
  using Row = Eigen::Matrix<double, 1, Eigen::Dynamic>;
  std::vector<Row> rows;
  std::vector<double> rhs;
  for (const IdentLog& log : logs) {
    const long n = std::max(1L, std::lround(interval_s / log.dt));
    for (std::size_t a = 0; a + static_cast<std::size_t>(n) < log.rows(); a += static_cast<std::size_t>(n)) {
      const std::size_t b = a + static_cast<std::size_t>(n);
      // trapezoid integrals over [t_a, t_b] of every regressor
      enum {
        gVR,
        gWQ,
        gU,
        gUU,
        gTau1,
        gUR,
        gV,
        gVV,
        gUQ,
        gW,
        gWW,
        gCos,
        gUW,
        gQ,
        gQQ,
        gSin,
        gTau2,
        gUV,
        gR,
        gRR,
        gTau3,
        gN
      };
      double I[gN] = {};
      for (std::size_t k = a; k <= b; ++k) {
        const double wt = (k == a || k == b) ? 0.5 * log.dt : log.dt;
        const State& x = log.x[k];
        const double u = x[kU], v = x[kV], w = x[kW], q = x[kQ], r = x[kR], th = x[kTheta];
        // the input is held over [t_k, t_k+1]: integrate it by the rectangle rule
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
      const State& xa = log.x[a];
      const State& xb = log.x[b];
      Row row(np);
      // surge (the extended model's surge row has no further term)
      row.setZero();
      row[m11] = xb[kU] - xa[kU];
      row[m22] = -I[gVR];
      row[m33] = I[gWQ];
      row[Xu] = I[gU];
      row[Xuu] = I[gUU];
      row[WB] = I[gSin];
      rows.push_back(row);
      rhs.push_back(I[gTau1]);
      // sway
      row.setZero();
      row[m22] = xb[kV] - xa[kV];
      row[m11] = I[gUR];
      row[Yv] = I[gV];
      row[Yvv] = I[gVV];
      double rhs_sway = 0.0;
      if (layout.extended) {
        // M26 = m x_G - Y_rdot multiplies r_dot; lift and cross damping enter with +
        row[ext + eYrdot] = -(xb[kR] - xa[kR]);
        rhs_sway -= m_xg * (xb[kR] - xa[kR]);
        row[ext + eYuv] = -I[gUV];
        row[ext + eYur] = -I[gUR];
        row[ext + eYr] = -I[gR];
      }
      rows.push_back(row);
      rhs.push_back(rhs_sway);
      // heave
      row.setZero();
      row[m33] = xb[kW] - xa[kW];
      row[m11] = -I[gUQ];
      row[Zw] = I[gW];
      row[Zww] = I[gWW];
      row[WB] = -I[gCos];
      double rhs_heave = 0.0;
      if (layout.extended) {
        // M35 = -m x_G - Z_qdot multiplies q_dot
        row[ext + eZqdot] = -(xb[kQ] - xa[kQ]);
        rhs_heave += m_xg * (xb[kQ] - xa[kQ]);
        row[ext + eZuw] = -I[gUW];
        row[ext + eZuq] = -I[gUQ];
        row[ext + eZq] = -I[gQ];
      }
      rows.push_back(row);
      rhs.push_back(rhs_heave);
      // pitch
      row.setZero();
      row[m55] = xb[kQ] - xa[kQ];
      row[m33] = -pitch_munk_sign * I[gUW];
      row[m11] = pitch_munk_sign * I[gUW];
      row[Mq] = I[gQ];
      row[Mqq] = I[gQQ];
      row[R] = I[gSin];
      double rhs_pitch = I[gTau2];
      if (layout.extended) {
        // M53 = -m x_G - M_wdot multiplies w_dot; - (x_G W - x_B B) cos(theta) - m x_G u q, held
        row[ext + eMwdot] = -(xb[kW] - xa[kW]);
        rhs_pitch += m_xg * (xb[kW] - xa[kW]);
        rhs_pitch -= restoring_x * I[gCos] + m_xg * I[gUQ];
        row[ext + eMuw] = -I[gUW];
        row[ext + eMuq] = -I[gUQ];
        row[ext + eMw] = -I[gW];
      }
      rows.push_back(row);
      rhs.push_back(rhs_pitch);
      // yaw
      row.setZero();
      row[m66] = xb[kR] - xa[kR];
      row[m22] = I[gUV];
      row[m11] = -I[gUV];
      row[Nr] = I[gR];
      row[Nrr] = I[gRR];
      double rhs_yaw = I[gTau3];
      if (layout.extended) {
        // M62 = m x_G - N_vdot multiplies v_dot; - m x_G u r, held
        row[ext + eNvdot] = -(xb[kV] - xa[kV]);
        rhs_yaw -= m_xg * (xb[kV] - xa[kV]) + m_xg * I[gUR];
        row[ext + eNuv] = -I[gUV];
        row[ext + eNur] = -I[gUR];
        row[ext + eNv] = -I[gV];
      }
      rows.push_back(row);
      rhs.push_back(rhs_yaw);
    }
  }
  std::vector<double> out = initial;
  std::vector<int> free_idx;
  for (int i = 0; i < np; ++i) {
    if (!fixed[static_cast<std::size_t>(i)] && !layout.IsActuator(i)) free_idx.push_back(i);
  }
  if (rows.size() < free_idx.size() || free_idx.empty()) return out;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(free_idx.size()));
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    double b = rhs[k];
    for (int i = 0; i < np; ++i) {
      if (fixed[static_cast<std::size_t>(i)]) b -= rows[k][i] * initial[static_cast<std::size_t>(i)];
    }
    y[static_cast<Eigen::Index>(k)] = b;
    for (std::size_t j = 0; j < free_idx.size(); ++j) {
      A(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = rows[k][free_idx[j]];
    }
  }
  // column scaling keeps the normal equations well conditioned (masses ~100, rates ~0.1)
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j) {
    if (!(scale[j] > 0)) scale[j] = 1.0;
  }
  const Eigen::VectorXd z = (A * scale.cwiseInverse().asDiagonal()).colPivHouseholderQr().solve(y);
  for (std::size_t j = 0; j < free_idx.size(); ++j) {
    const double v = z[static_cast<Eigen::Index>(j)] / scale[static_cast<Eigen::Index>(j)];
    if (std::isfinite(v)) out[static_cast<std::size_t>(free_idx[j])] = v;
  }
  // bounds, with a margin that keeps the start well inside them: masses and drag positive, m22 and
  // m33 above m11; otherwise keep the initial value
  for (int i = 0; i < kFitRestoring; ++i) {
    if (!(out[static_cast<std::size_t>(i)] > 1e-3 * initial[static_cast<std::size_t>(i)])) {
      out[static_cast<std::size_t>(i)] = initial[static_cast<std::size_t>(i)];
    }
  }
  if (!(out[m22] - out[m11] > 1e-3 * (initial[m22] - initial[m11])) ||
      !(out[m33] - out[m11] > 1e-3 * (initial[m33] - initial[m11]))) {
    for (int i : {m11, m22, m33}) out[i] = initial[i];
  }
  return out;
}

}  // namespace auv::fitter::internal
