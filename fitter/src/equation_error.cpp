#include "equation_error.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace auv::fitter::internal {

std::array<double, kNumFitParams> EquationErrorEstimate(const std::vector<IdentLog>& logs,
                                                        const std::array<double, kNumFitParams>& initial,
                                                        const std::array<bool, kNumFitParams>& fixed,
                                                        double pitch_munk_sign,
                                                        double interval_s) {
  enum { m11, m22, m33, m55, m66, Xu, Xuu, Yv, Yvv, Zw, Zww, Mq, Mqq, Nr, Nrr, R, WB };
  std::vector<Eigen::Matrix<double, 1, kNumFitParams>> rows;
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
      Eigen::Matrix<double, 1, kNumFitParams> row;
      // surge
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
      rows.push_back(row);
      rhs.push_back(0.0);
      // heave
      row.setZero();
      row[m33] = xb[kW] - xa[kW];
      row[m11] = -I[gUQ];
      row[Zw] = I[gW];
      row[Zww] = I[gWW];
      row[WB] = -I[gCos];
      rows.push_back(row);
      rhs.push_back(0.0);
      // pitch
      row.setZero();
      row[m55] = xb[kQ] - xa[kQ];
      row[m33] = -pitch_munk_sign * I[gUW];
      row[m11] = pitch_munk_sign * I[gUW];
      row[Mq] = I[gQ];
      row[Mqq] = I[gQQ];
      row[R] = I[gSin];
      rows.push_back(row);
      rhs.push_back(I[gTau2]);
      // yaw
      row.setZero();
      row[m66] = xb[kR] - xa[kR];
      row[m22] = I[gUV];
      row[m11] = -I[gUV];
      row[Nr] = I[gR];
      row[Nrr] = I[gRR];
      rows.push_back(row);
      rhs.push_back(I[gTau3]);
    }
  }
  std::array<double, kNumFitParams> out = initial;
  std::vector<int> free_idx;
  for (int i = 0; i < kNumFitParams; ++i) {
    if (!fixed[i]) free_idx.push_back(i);
  }
  if (rows.size() < free_idx.size() || free_idx.empty()) return out;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(free_idx.size()));
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    double b = rhs[k];
    for (int i = 0; i < kNumFitParams; ++i) {
      if (fixed[i]) b -= rows[k][i] * initial[i];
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
    if (std::isfinite(v)) out[free_idx[j]] = v;
  }
  // bounds, with a margin that keeps the start well inside them: masses and drag positive, m22 and
  // m33 above m11; otherwise keep the initial value
  for (int i = 0; i < kNumFitParams; ++i) {
    if (i != R && i != WB && !(out[i] > 1e-3 * initial[i])) out[i] = initial[i];
  }
  if (!(out[m22] - out[m11] > 1e-3 * (initial[m22] - initial[m11])) ||
      !(out[m33] - out[m11] > 1e-3 * (initial[m33] - initial[m11]))) {
    for (int i : {m11, m22, m33}) out[i] = initial[i];
  }
  return out;
}

}  // namespace auv::fitter::internal
