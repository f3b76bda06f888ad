// The multiple-shooting output-error fit. Every Ceres template of the project is instantiated in
// this file (autodiff compile time).

#include "auv/fitter/fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "auv/angles.hpp"
#include "auv/integrator.hpp"
#include "auv/parallel.hpp"
#include "auv/plant.hpp"
#include "auv/vehicle_dynamics-inl.hpp"
#include "auv/vehicle_model.hpp"
#include "equation_error.hpp"

namespace auv::fitter {
namespace {

// free start state of a window: theta, psi, u, v, w, q, r (state indices 3..9)
constexpr int kStartSize = 7;
constexpr int kFirstChannel = kTheta;

inline double ScalarPart(double x) { return x; }
template <typename T, int N>
double ScalarPart(const ceres::Jet<T, N>& j) {
  return j.a;
}

struct ResidualSettings {
  std::array<double, kNumFitChannels> inv_sigma{};
  FitOptions::Loss loss{FitOptions::Loss::kNone};
  double scale{1.0};  // robust-loss scale (in residual units, i.e. sigmas)
  double pitch_munk_sign{1.0};
  FitLayout layout;       // which parameters the block holds
  double m_xg{0};         // kg m, the initial vehicle's m x_G (extended model)
  double restoring_x{0};  // N m, its x_G W - x_B B (extended model)
};

// the Ceres block: [m11, m22 - m11, m33 - m11, m55, m66, Xu, Xuu, Yv, Yvv, Zw, Zww, Mq, Mqq, Nr, Nrr, restoring,
// w_minus_b], so that m22, m33 > m11 are lower bounds; then the extended terms and the time
// actuators' parameters when the layout has them (FitLayout)
// the layouts by their block sizes (each size is one layout)
constexpr int kPaperSize = kNumFitParams;
constexpr int kActuatedSize = kNumFitParams + kNumActuatorFitParams;
constexpr int kExtendedSize = kNumFitParams + kNumExtendedFitParams;
constexpr int kExtendedActuatedSize = kNumFitParams + kNumExtendedFitParams + kNumActuatorFitParams;
constexpr bool HasExtended(int np) { return np == kExtendedSize || np == kExtendedActuatedSize; }
constexpr bool HasActuators(int np) { return np == kActuatedSize || np == kExtendedActuatedSize; }

// calls f(std::integral_constant<int, NP>()) with NP the layout's block size (autodiff needs it at
// compile time)
template <class F>
void ForBlockSize(const FitLayout& layout, F&& f) {
  switch (layout.size()) {
    case kPaperSize:
      f(std::integral_constant<int, kPaperSize>());
      return;
    case kActuatedSize:
      f(std::integral_constant<int, kActuatedSize>());
      return;
    case kExtendedSize:
      f(std::integral_constant<int, kExtendedSize>());
      return;
    case kExtendedActuatedSize:
      f(std::integral_constant<int, kExtendedActuatedSize>());
      return;
  }
  throw std::logic_error("fit: no model block of " + std::to_string(layout.size()) + " parameters");
}

template <int NP, typename T>
DynamicsCoefficients<T> Coefficients(const T* p, const ResidualSettings& s) {
  DynamicsCoefficients<T> c;
  c.m11 = p[0];
  c.m22 = p[0] + p[1];
  c.m33 = p[0] + p[2];
  c.m55 = p[3];
  c.m66 = p[4];
  c.Xu = p[5];
  c.Xuu = p[6];
  c.Yv = p[7];
  c.Yvv = p[8];
  c.Zw = p[9];
  c.Zww = p[10];
  c.Mq = p[11];
  c.Mqq = p[12];
  c.Nr = p[13];
  c.Nrr = p[14];
  c.restoring = p[kFitRestoring];
  c.w_minus_b = p[kFitBuoyancy];
  c.surge_buoyancy = true;  // with W - B free, the buoyancy's surge component -(W - B) sin(theta) too
  c.pitch_munk_sign = s.pitch_munk_sign;
  // the fins' side forces need the extended model's rows (with every extended term zero, they are
  // the paper model's with the buoyancy's surge component, which this fit always has)
  if constexpr (HasActuators(NP)) {
    c.extended = true;
    c.restoring_x = T(s.restoring_x);
    c.m_xg = T(s.m_xg);
  }
  if constexpr (HasExtended(NP)) {
    // the extended model: M nu_dot = ... with the 2x2 sway-yaw and heave-pitch blocks inverted
    const T* e = p + s.layout.extended_offset();
    c.extended = true;
    c.coupled_vr = true;
    c.coupled_wq = true;
    c.M26 = s.m_xg - e[0];
    c.M62 = s.m_xg - e[1];
    c.M35 = -s.m_xg - e[2];
    c.M53 = -s.m_xg - e[3];
    c.Yr = e[4];
    c.Nv = e[5];
    c.Zq = e[6];
    c.Mw = e[7];
    c.Yuv = e[8];
    c.Yur = e[9];
    c.Zuw = e[10];
    c.Zuq = e[11];
    c.Muw = e[12];
    c.Muq = e[13];
    c.Nuv = e[14];
    c.Nur = e[15];
    c.restoring_x = T(s.restoring_x);
    c.m_xg = T(s.m_xg);
  }
  if (c.extended) PrepareExtended(&c);
  return c;
}

// the lower bound of the bounded block entries: masses, inertias, drag, m22 - m11 and m33 - m11
constexpr double kBlockLowerBound = 1e-6;

// whether block entry i has the lower bound kBlockLowerBound: masses, inertias, drag, the two
// mass differences, the time constants (the restoring, buoyancy, extended terms and side forces are signed)
bool Bounded(int i, const FitLayout& layout) { return i < kFitRestoring || layout.IsTimeConstant(i); }

std::vector<double> ToBlock(const std::vector<double>& phys) {
  std::vector<double> b = phys;
  b[1] = phys[1] - phys[0];
  b[2] = phys[2] - phys[0];
  return b;
}

std::vector<double> FromBlock(const std::vector<double>& b) {
  std::vector<double> phys = b;
  phys[1] = b[0] + b[1];
  phys[2] = b[0] + b[2];
  return phys;
}

// one RK4 step at the log step with the logged input held: the simulator's Rk4Step, in T
template <typename T>
void ModelStep(const DynamicsCoefficients<T>& c, const double* tau, double h, T* x) {
  static const double kNoCurrent[3] = {0.0, 0.0, 0.0};
  const double force[5] = {tau[0], 0.0, 0.0, tau[1], tau[2]};  // the logged X, M, N; no side forces
  const auto f = [&c, &force](double, const T* xs, T* xdot) { CalcVehicleDerivatives(c, xs, force, kNoCurrent, xdot); };
  T k1[kStateSize], k2[kStateSize], k3[kStateSize], k4[kStateSize], tmp[kStateSize];
  auv::Rk4Step<T, kStateSize>(f, 0.0, h, x, k1, k2, k3, k4, tmp);
}

// one RK4 step with the applied input a (X, M, N) following the held command `cmd` by a
// first-order lag of time constant tc per channel, in closed form at the stages' times:
// a(s) = cmd + (a(0) - cmd) exp(-s / tc); the fins' heave and sway forces are side[0] M and
// side[1] N; a is advanced to the step's end
template <typename T>
void LaggedModelStep(
    const DynamicsCoefficients<T>& c, const double* cmd, const T* tc, const T* side, double h, T* a, T* x) {
  using std::exp;
  const T zero(0.0);
  const T no_current[3] = {zero, zero, zero};
  T f0[5], f_half[5], f_end[5];
  const int channel[3] = {0, 3, 4};  // X, M, N in the body force
  for (int i = 0; i < 3; ++i) {
    const T decay_half = exp(-0.5 * h / tc[i]);
    const T gap = a[i] - cmd[i];
    f0[channel[i]] = a[i];
    f_half[channel[i]] = cmd[i] + gap * decay_half;
    f_end[channel[i]] = cmd[i] + gap * decay_half * decay_half;
    a[i] = f_end[channel[i]];
  }
  for (T* f : {f0, f_half, f_end}) {
    f[1] = side[1] * f[4];  // Y = (Y_delta / N_delta) N
    f[2] = side[0] * f[3];  // Z = (Z_delta / M_delta) M
  }
  const auto f = [&](double s, const T* xs, T* xdot) {
    const T* force = s < 0.25 * h ? f0 : (s < 0.75 * h ? f_half : f_end);
    CalcVehicleDerivatives(c, xs, force, no_current, xdot);
  };
  T k1[kStateSize], k2[kStateSize], k3[kStateSize], k4[kStateSize], tmp[kStateSize];
  auv::Rk4Step<T, kStateSize>(f, 0.0, h, x, k1, k2, k3, k4, tmp);
}

// rho applied per residual: returns r~ with r~^2 = rho(r^2) (Huber: rho(s) = s for s <= c^2, else
// 2 c sqrt(s) - c^2; Cauchy: rho(s) = c^2 log(1 + s / c^2)). A Ceres LossFunction would act on a
// whole window's squared norm, but outliers are single samples.
template <typename T>
T Robustify(const T& r, FitOptions::Loss loss, double c) {
  using std::log;
  using std::sqrt;
  const double a = std::abs(ScalarPart(r));
  const bool neg = ScalarPart(r) < 0;
  switch (loss) {
    case FitOptions::Loss::kNone:
      return r;
    case FitOptions::Loss::kHuber: {
      if (a <= c) return r;
      const T abs_r = neg ? -r : r;
      const T out = sqrt(2.0 * c * abs_r - c * c);
      return neg ? -out : out;
    }
    case FitOptions::Loss::kCauchy: {
      if (a < 1e-8 * c) return r;
      const T out = c * sqrt(log(1.0 + r * r / (c * c)));
      return neg ? -out : out;
    }
  }
  return r;
}

// residuals of one shooting window: samples 0..steps of the window, 7 channels each; sample 0
// compares the start state with the log (zero when anchored). With the lags in the layout, the
// model is driven by the commands `cmd` through the lags, started at the applied input tau[0]
// (fit_actuators).
template <int NP>
class WindowResidual {
 public:
  WindowResidual(const State* x, const Input* tau, const Input* cmd, int steps, double h, const ResidualSettings* s)
      : x_(x), tau_(tau), cmd_(cmd), steps_(steps), h_(h), s_(s) {}

  int num_residuals() const { return (steps_ + 1) * kNumFitChannels; }

  template <typename T>
  bool operator()(const T* p, const T* start, T* res) const {
    const DynamicsCoefficients<T> c = Coefficients<NP>(p, *s_);
    T x[10];
    for (int i = 0; i < kFirstChannel; ++i) x[i] = T(x_[0][i]);
    for (int i = 0; i < kStartSize; ++i) x[kFirstChannel + i] = start[i];
    Emit(0, x, res);
    if constexpr (HasActuators(NP)) {
      const T* tc = p + FitLayout{HasExtended(NP), true}.actuator_offset();
      const T* side = tc + kNumTimeConstants;
      T a[3] = {T(tau_[0][0]), T(tau_[0][1]), T(tau_[0][2])};
      for (int k = 0; k < steps_; ++k) {
        LaggedModelStep(c, cmd_[k].data(), tc, side, h_, a, x);
        Emit(k + 1, x, res);
      }
      return true;
    }
    for (int k = 0; k < steps_; ++k) {
      ModelStep(c, tau_[k].data(), h_, x);
      Emit(k + 1, x, res);
    }
    return true;
  }

 private:
  template <typename T>
  void Emit(int k, const T* x, T* res) const {
    for (int ch = 0; ch < kNumFitChannels; ++ch) {
      T d = x[kFirstChannel + ch] - x_[k][kFirstChannel + ch];
      if (kFirstChannel + ch == kPsi) d -= 2.0 * M_PI * std::round(ScalarPart(d) / (2.0 * M_PI));
      res[k * kNumFitChannels + ch] = Robustify(T(d * s_->inv_sigma[ch]), s_->loss, s_->scale);
    }
  }

  const State* x_;
  const Input* tau_;
  const Input* cmd_;  // commanded inputs (fit_actuators only)
  int steps_;
  double h_;
  const ResidualSettings* s_;
};

struct Window {
  const IdentLog* log;
  std::size_t start;
  int steps;
  std::array<double, kStartSize> state;  // Ceres block
};

template <int NP>
WindowResidual<NP>* NewResidual(const Window& w, const ResidualSettings* s) {
  const Input* cmd = HasActuators(NP) ? &w.log->tau_cmd[w.start] : nullptr;
  return new WindowResidual<NP>(&w.log->x[w.start], &w.log->tau[w.start], cmd, w.steps, w.log->dt, s);
}

int WindowSteps(const IdentLog& log, double window_s) {
  return static_cast<int>(std::max(1L, std::lround(window_s / log.dt)));
}

// consecutive windows sharing their boundary samples; a trailing part shorter than a window is unused
std::vector<Window> MakeWindows(const std::vector<IdentLog>& logs, double window_s) {
  std::vector<Window> out;
  for (const IdentLog& log : logs) {
    const int n = WindowSteps(log, window_s);
    for (std::size_t a = 0; a + static_cast<std::size_t>(n) < log.rows(); a += static_cast<std::size_t>(n)) {
      Window w{&log, a, n, {}};
      for (int i = 0; i < kStartSize; ++i) w.state[i] = log.x[a][kFirstChannel + i];
      out.push_back(w);
    }
  }
  return out;
}

// the raw (unweighted, unrobustified) residuals of the predicted samples, channel by channel,
// window after window (sample 0 of a window is its start state itself, not a prediction)
struct RawResiduals {
  std::array<std::vector<double>, kNumFitChannels> e;
  std::vector<std::size_t> starts;  // where each window starts in e[ch], and one past the last

  double Rms(int ch) const {
    double sum_sq = 0;
    for (double d : e[ch]) sum_sq += d * d;
    return e[ch].empty() ? NAN : std::sqrt(sum_sq / static_cast<double>(e[ch].size()));
  }
};

RawResiduals RawResidualsOf(const std::vector<Window>& windows, const double* block, const ResidualSettings& weighted) {
  ResidualSettings raw = weighted;
  raw.inv_sigma.fill(1.0);
  raw.loss = FitOptions::Loss::kNone;
  RawResiduals out;
  std::vector<double> res;
  for (const Window& w : windows) {
    ForBlockSize(raw.layout, [&](auto np) {
      const std::unique_ptr<WindowResidual<decltype(np)::value>> f(NewResidual<decltype(np)::value>(w, &raw));
      res.resize(static_cast<std::size_t>(f->num_residuals()));
      (*f)(block, w.state.data(), res.data());
    });
    out.starts.push_back(out.e[0].size());
    for (int k = 1; k <= w.steps; ++k) {
      for (int ch = 0; ch < kNumFitChannels; ++ch)
        out.e[ch].push_back(res[static_cast<std::size_t>(k * kNumFitChannels + ch)]);
    }
  }
  out.starts.push_back(out.e[0].size());
  return out;
}

// the model-adequacy figures from the raw residuals: rms and robust spread against sigma, and
// whiteness by autocorrelations pooled over the windows (no lag pair crosses a window boundary)
ModelAdequacy Adequacy(const RawResiduals& raw, const ResidualSettings& weighted, double rms_ratio_limit) {
  constexpr int kLags = ModelAdequacy::kLjungBoxLags;
  const auto& e = raw.e;
  const std::vector<std::size_t>& starts = raw.starts;
  ModelAdequacy out;
  out.computed = true;
  const double n = static_cast<double>(e[0].size());
  for (int ch = 0; ch < kNumFitChannels; ++ch) {
    out.rms_over_sigma[ch] = raw.Rms(ch) * weighted.inv_sigma[ch];
    double sum = 0;
    for (double d : e[ch]) sum += d;
    const double mean = sum / n;
    double c0 = 0;
    for (double d : e[ch]) c0 += (d - mean) * (d - mean);
    double q = 0;
    for (int lag = 1; lag <= kLags; ++lag) {
      double c = 0;
      for (std::size_t w = 0; w + 1 < starts.size(); ++w) {
        for (std::size_t t = starts[w]; t + static_cast<std::size_t>(lag) < starts[w + 1]; ++t) {
          c += (e[ch][t] - mean) * (e[ch][t + static_cast<std::size_t>(lag)] - mean);
        }
      }
      const double r = c0 > 0 ? c / c0 : 0.0;
      if (lag == 1) out.lag1_autocorrelation[ch] = r;
      q += r * r / (n - lag);
    }
    out.ljung_box_q[ch] = n * (n + 2.0) * q;
    out.white[ch] = out.ljung_box_q[ch] <= ModelAdequacy::kLjungBoxCritical;
    // robust spread: 1.4826 x the median absolute deviation from the median
    std::vector<double> dev = e[ch];
    const auto mid = dev.begin() + static_cast<std::ptrdiff_t>(dev.size() / 2);
    std::nth_element(dev.begin(), mid, dev.end());
    const double median = *mid;
    for (double& d : dev) d = std::abs(d - median);
    std::nth_element(dev.begin(), mid, dev.end());
    out.robust_over_sigma[ch] = 1.4826 * *mid * weighted.inv_sigma[ch];
    if (!(out.robust_over_sigma[ch] <= out.worst_spread_over_sigma)) {
      out.worst_spread_over_sigma = out.robust_over_sigma[ch];
      out.worst_channel = kFitChannelNames[ch];
    }
  }
  out.adequate = out.worst_spread_over_sigma <= rms_ratio_limit;
  return out;
}

// what to try next, from the outcome
std::string Advice(const FitResult& r, const FitOptions& options) {
  std::string out;
  if (r.failed) {
    out +=
        "the solver failed: check that the log is the vehicle's (units, sample period, input columns), start "
        "nearer (--initial from a better guess, equation_error_init true) or fix the parameters the log does "
        "not excite (\"fixed\"). ";
  } else if (!r.converged) {
    out += "the solver stopped before converging (" + r.termination + " after " + std::to_string(r.iterations) +
           " iterations): raise max_iterations (now " + std::to_string(options.max_iterations) +
           "), start nearer (--initial from a better guess, equation_error_init true), fix the poorly excited or "
           "at-bound parameters (\"fixed\"), or log a richer manoeuvre. ";
  }
  if (r.model.computed && !r.model.adequate) {
    char ratio[32];
    std::snprintf(ratio, sizeof(ratio), "%.3g", r.model.worst_spread_over_sigma);
    out += "model structure inadequate: the residuals' robust spread stays at " + std::string(ratio) + " sigma in " +
           r.model.worst_channel + " (limit " + FormatNumber(options.inadequate_rms_ratio) +
           "); the vehicle has dynamics this model leaves out (lift or coupling terms, actuator lag, a current), or "
           "the configured sigmas understate the sensors' noise. The parameters absorb the missing terms: do not "
           "trust their values or standard errors. ";
  }
  if (r.model.computed && r.model.adequate) {
    // correlation matters where the residuals are at the noise level (a noise-free log's residuals
    // are integration error: correlated, and negligible)
    int correlated = 0;
    for (int ch = 0; ch < kNumFitChannels; ++ch) {
      correlated += !r.model.white[ch] && r.model.robust_over_sigma[ch] >= 0.5 ? 1 : 0;
    }
    if (2 * correlated > kNumFitChannels) {
      out += "the residuals are at the noise level but correlated in " + std::to_string(correlated) + " of " +
             std::to_string(kNumFitChannels) +
             " channels (Ljung-Box): the model may still leave out dynamics; compare with model \"extended\" or "
             "fit_actuators, and judge the parameters by a held-out log (--validate). ";
    }
  }
  for (const ParameterEstimate& p : r.parameters) {
    if (p.at_bound && p.name.find("time_constant") != std::string::npos) {
      out += p.name +
             " ended at its bound (0 s): the log shows no lag in that channel, or one shorter than its sample "
             "period; fix it (\"fixed\") or log faster. ";
    } else if (p.at_bound) {
      out += p.name +
             " ended at its bound: the data push it past physical values (a sign of missing terms) or do not "
             "excite it; fix it from another source. ";
    }
  }
  if (!out.empty()) out.pop_back();
  return out;
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// covariance (J^T J)^+ of the model block from every window's Jacobian, the window start states
// eliminated by the Schur complement when they are free; parameters with a component along a null
// direction get an infinite variance and are listed in `unidentifiable`
RowMatrix SchurCovariance(const std::vector<Window>& windows,
                          const std::vector<const ceres::CostFunction*>& costs,
                          const double* block,
                          const std::vector<bool>& fixed,
                          FitOptions::Anchor anchor,
                          int threads,
                          std::vector<int>* unidentifiable) {
  const auto np = static_cast<Eigen::Index>(fixed.size());
  // each window's share of the reduced information J_p^T J_p - J_p^T J_e (J_e^T J_e)^-1 J_e^T J_p,
  // on `threads` threads, summed in window order (the same sum for any thread count)
  std::vector<Eigen::MatrixXd> share(windows.size());
  ParallelFor(static_cast<int>(windows.size()), threads, [&](int k) {
    const int m = costs[static_cast<std::size_t>(k)]->num_residuals();
    std::vector<double> res(static_cast<std::size_t>(m)), jp(static_cast<std::size_t>(m * np)),
        je(static_cast<std::size_t>(m) * kStartSize);
    const double* params[2] = {block, windows[static_cast<std::size_t>(k)].state.data()};
    double* jac[2] = {jp.data(), je.data()};
    costs[static_cast<std::size_t>(k)]->Evaluate(params, res.data(), jac);
    const Eigen::Map<const RowMatrix> Jp(jp.data(), m, np);
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, kStartSize, Eigen::RowMajor>> Je(
        je.data(), m, kStartSize);
    Eigen::MatrixXd& info = share[static_cast<std::size_t>(k)];
    info = Jp.transpose() * Jp;
    if (anchor == FitOptions::Anchor::kFree) {
      const Eigen::Matrix<double, Eigen::Dynamic, kStartSize> Hpe = Jp.transpose() * Je;
      const Eigen::Matrix<double, kStartSize, kStartSize> Hee = Je.transpose() * Je;
      info -= Hpe * Hee.ldlt().solve(Hpe.transpose());
    }
  });
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(np, np);
  for (const Eigen::MatrixXd& w : share) info += w;
  std::vector<int> free_idx;
  for (int i = 0; i < np; ++i) {
    if (!fixed[static_cast<std::size_t>(i)]) free_idx.push_back(i);
  }
  const auto n = static_cast<Eigen::Index>(free_idx.size());
  Eigen::MatrixXd f(n, n);
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) f(a, b) = info(free_idx[a], free_idx[b]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(f);
  const double tol = 1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff();
  Eigen::MatrixXd cf = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd null_weight = Eigen::VectorXd::Zero(n);
  for (Eigen::Index e = 0; e < n; ++e) {
    const Eigen::VectorXd v = eig.eigenvectors().col(e);
    if (eig.eigenvalues()[e] > tol) {
      cf += v * v.transpose() / eig.eigenvalues()[e];
    } else {
      null_weight += v.cwiseAbs2();
    }
  }
  RowMatrix cov = RowMatrix::Zero(np, np);
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) cov(free_idx[a], free_idx[b]) = cf(a, b);
  }
  for (Eigen::Index a = 0; a < n; ++a) {
    if (null_weight[a] > 1e-6) {
      cov(free_idx[a], free_idx[a]) = std::numeric_limits<double>::infinity();
      unidentifiable->push_back(free_idx[a]);
    }
  }
  return cov;
}

}  // namespace

// ---------------------------------------------------------------- the steps of FitVehicle

namespace {

// the fixed-parameter mask (layout order), after checking the options and that every log holds a
// window (and, to fit the actuators, the commanded input)
std::vector<bool> CheckInputs(const std::vector<IdentLog>& logs,
                              const VehicleParams& initial,
                              const FitOptions& options) {
  options.Validate();
  initial.Validate();
  if (logs.empty()) throw ConfigError("", "", "", "fit: no logs given");
  for (const IdentLog& log : logs) {
    if (std::abs(log.dt - logs[0].dt) > 1e-9 * logs[0].dt) {
      throw ConfigError(log.name,
                        "row 2, column t",
                        FormatNumber(log.dt) + " s step",
                        "every log must have the sample period of the first (" + FormatNumber(logs[0].dt) + " s)");
    }
    if (log.rows() <= static_cast<std::size_t>(WindowSteps(log, options.window_s))) {
      throw ConfigError(log.name,
                        "row " + std::to_string(log.rows()),
                        FormatNumber(log.duration()) + " s",
                        "too short to fit: a log must hold at least one window of " + FormatNumber(options.window_s) +
                            " s plus one sample");
    }
  }
  CheckLogsHoldTheInputs(logs, options);
  const std::vector<std::string> names = options.layout().names();
  std::vector<bool> fixed(names.size(), false);
  for (const std::string& f : options.fixed) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (f == names[i]) fixed[i] = true;
    }
  }
  return fixed;
}

// residual weights (1 / sigma per channel), robust loss, the layout and the terms the fit holds fixed
ResidualSettings SettingsOf(const VehicleParams& initial, const FitOptions& options) {
  ResidualSettings settings;
  const double att = DegToRad(options.attitude_sigma_deg);
  settings.inv_sigma = {1.0 / att,
                        1.0 / att,
                        1.0 / options.velocity_sigma,
                        1.0 / options.velocity_sigma,
                        1.0 / options.velocity_sigma,
                        1.0 / options.rate_sigma,
                        1.0 / options.rate_sigma};
  settings.loss = options.loss;
  settings.scale = options.loss_scale;
  const DynamicsCoefficients<double> c = CoefficientsOf(initial);
  settings.pitch_munk_sign = c.pitch_munk_sign;
  settings.layout = options.layout();
  settings.m_xg = c.m_xg;
  settings.restoring_x = c.restoring_x;
  return settings;
}

// the window's cost with the model block's size known at compile time (autodiff)
template <int NP>
const ceres::CostFunction* AddWindow(Window* w,
                                     const ResidualSettings& settings,
                                     double* block,
                                     ceres::Problem* problem) {
  WindowResidual<NP>* functor = NewResidual<NP>(*w, &settings);
  auto* cost = new ceres::AutoDiffCostFunction<WindowResidual<NP>, ceres::DYNAMIC, NP, kStartSize>(
      functor, functor->num_residuals());
  problem->AddResidualBlock(cost, nullptr, block, w->state.data());
  return cost;
}

// the output-error problem: one residual block per window, bounds on the free entries of the
// model block, the fixed entries held by a subset manifold; returns the number of free entries
int BuildProblem(std::vector<Window>* windows,
                 const ResidualSettings& settings,
                 const std::vector<bool>& fixed,
                 FitOptions::Anchor anchor,
                 std::vector<double>* block,
                 ceres::Problem* problem,
                 std::vector<const ceres::CostFunction*>* costs) {
  const int np = static_cast<int>(block->size());
  problem->AddParameterBlock(block->data(), np);
  for (Window& w : *windows) {
    ForBlockSize(settings.layout, [&](auto size) {
      costs->push_back(AddWindow<decltype(size)::value>(&w, settings, block->data(), problem));
    });
    if (anchor == FitOptions::Anchor::kLog) problem->SetParameterBlockConstant(w.state.data());
  }
  // masses, inertias, drag, m22 - m11, m33 - m11 and time constants positive; the rest signed
  for (int i = 0; i < np; ++i) {
    if (fixed[static_cast<std::size_t>(i)] || !Bounded(i, settings.layout)) continue;
    (*block)[static_cast<std::size_t>(i)] = std::max((*block)[static_cast<std::size_t>(i)], 2.0 * kBlockLowerBound);
    problem->SetParameterLowerBound(block->data(), i, kBlockLowerBound);
  }
  std::vector<int> fixed_idx;
  for (int i = 0; i < np; ++i) {
    if (fixed[static_cast<std::size_t>(i)]) fixed_idx.push_back(i);
  }
  const int n_free = np - static_cast<int>(fixed_idx.size());
  if (n_free == 0) {
    problem->SetParameterBlockConstant(block->data());
  } else if (n_free < np) {
    problem->SetManifold(block->data(), new ceres::SubsetManifold(np, fixed_idx));
  }
  return n_free;
}

ceres::Solver::Options SolverOptions(const FitOptions& options,
                                     int n_free,
                                     std::vector<Window>* windows,
                                     double* block) {
  ceres::Solver::Options sopt;
  sopt.minimizer_type = ceres::TRUST_REGION;
  sopt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  sopt.max_num_iterations = options.max_iterations;
  sopt.num_threads = options.threads;
  sopt.function_tolerance = 1e-12;
  sopt.gradient_tolerance = 1e-14;
  sopt.parameter_tolerance = 1e-12;
  sopt.logging_type = ceres::SILENT;
  if (options.anchor == FitOptions::Anchor::kFree && n_free > 0) {
    // eliminate the window start states (Schur complement): the reduced system is the model's parameters
    sopt.linear_solver_type = ceres::DENSE_SCHUR;
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (Window& w : *windows) ordering->AddElementToGroup(w.state.data(), 0);
    ordering->AddElementToGroup(block, 1);
    sopt.linear_solver_ordering = ordering;
  } else {
    sopt.linear_solver_type = ceres::DENSE_QR;
  }
  return sopt;
}

// the covariance of the model block (window states marginalised), unscaled; rank-deficient
// problems fall back to the pseudo-inverse of the reduced information matrix
RowMatrix BlockCovariance(const std::vector<Window>& windows,
                          const std::vector<const ceres::CostFunction*>& costs,
                          const std::vector<bool>& fixed,
                          const std::vector<std::string>& names,
                          const FitOptions& options,
                          double* block,
                          ceres::Problem* problem,
                          FitResult* out) {
  const auto np = static_cast<Eigen::Index>(fixed.size());
  RowMatrix cov_block = RowMatrix::Constant(np, np, NAN);
  if (out->free_parameters == 0 || !options.covariance) {
    out->covariance_message =
        out->free_parameters > 0 ? "not requested (covariance: false)" : "every parameter is fixed";
    return cov_block;
  }
  std::vector<int> unidentifiable;
  if (options.covariance_method == FitOptions::CovarianceMethod::kCeres) {
    ceres::Covariance::Options copt;
    copt.num_threads = options.threads;
    copt.algorithm_type = ceres::SPARSE_QR;
    ceres::Covariance covariance(copt);
    const std::vector<std::pair<const double*, const double*>> pairs = {{block, block}};
    if (covariance.Compute(pairs, problem) && covariance.GetCovarianceBlock(block, block, cov_block.data())) {
      out->covariance_ok = true;
      return cov_block;
    }
  }
  cov_block = SchurCovariance(windows, costs, block, fixed, options.anchor, options.threads, &unidentifiable);
  out->covariance_ok = true;
  if (unidentifiable.empty()) return cov_block;
  std::string list;
  for (int i : unidentifiable) list += (list.empty() ? "" : ", ") + names[static_cast<std::size_t>(i)];
  out->covariance_message =
      "the reduced information matrix is singular; standard errors from its pseudo-inverse; not identifiable "
      "from these logs: " +
      list;
  return cov_block;
}

// the covariance of the physical parameters (m22 = m11 + d22, m33 = m11 + d33), scaled by the
// residual variance; unidentifiable entries get an infinite variance and NaN correlations
Eigen::MatrixXd PhysicalCovariance(RowMatrix cov_block, double sigma_scale) {
  const Eigen::Index np = cov_block.rows();
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(np, np);
  J(1, 0) = 1.0;
  J(2, 0) = 1.0;
  // unidentifiable directions (infinite variance) are carried separately: inf * 0 would be NaN
  std::vector<bool> infinite(static_cast<std::size_t>(np), false);
  for (Eigen::Index i = 0; i < np; ++i) {
    if (std::isinf(cov_block(i, i))) {
      infinite[static_cast<std::size_t>(i)] = true;
      cov_block.row(i).setZero();
      cov_block.col(i).setZero();
    }
  }
  Eigen::MatrixXd cov = J * cov_block * J.transpose() * (sigma_scale * sigma_scale);
  for (Eigen::Index i = 0; i < np; ++i) {
    if (infinite[static_cast<std::size_t>(i)] || ((i == 1 || i == 2) && infinite[0])) {
      cov.row(i).setConstant(NAN);
      cov.col(i).setConstant(NAN);
      cov(i, i) = std::numeric_limits<double>::infinity();
    }
  }
  return cov;
}

// estimates, standard errors, verdicts and correlations of every parameter
void ParameterTable(const std::vector<double>& init_phys,
                    const std::vector<double>& ee_phys,
                    const std::vector<double>& est,
                    const std::vector<bool>& fixed,
                    const Eigen::MatrixXd& cov,
                    const std::vector<double>& block,
                    double weight,
                    const FitOptions& options,
                    FitResult* out) {
  const std::vector<std::string> names = options.layout().names();
  const FitLayout layout = options.layout();
  const int np = static_cast<int>(names.size());
  out->correlation = Eigen::MatrixXd::Constant(np, np, NAN);
  for (int i = 0; i < np; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    ParameterEstimate pe;
    pe.name = names[ui];
    pe.initial = init_phys[ui];
    pe.equation_error = ee_phys[ui];
    pe.estimate = est[ui];
    pe.fixed = fixed[ui];
    if (pe.fixed) {
      pe.std_error = 0.0;
    } else {
      pe.std_error = out->covariance_ok ? std::sqrt(std::max(0.0, cov(i, i))) : NAN;  // inf: not identifiable
    }
    // the buoyancy offset is zero on a trimmed vehicle: its standard error relative to the weight
    pe.relative_std_error = pe.std_error / (i == kFitBuoyancy ? weight : std::abs(pe.estimate));
    // the lower bound of the block entries (BuildProblem), with a margin for the solver's last step
    pe.at_bound = !pe.fixed && Bounded(i, layout) && block[ui] <= 1.5 * kBlockLowerBound;
    pe.well_determined = !pe.fixed && !pe.at_bound && std::isfinite(pe.relative_std_error) &&
                         pe.relative_std_error <= options.well_determined_rel_std;
    out->parameters.push_back(pe);
    for (int j = 0; j < np; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (out->covariance_ok && !fixed[ui] && !fixed[uj] && std::isfinite(cov(i, i)) && std::isfinite(cov(j, j))) {
        out->correlation(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
      }
    }
  }
}

// Ceres logs through glog, its sparse covariance through CHOLMOD: both print to stderr unless asked
class QuietSolver {
 public:
  explicit QuietSolver(bool quiet) : previous_(FLAGS_minloglevel) {
    if (quiet) FLAGS_minloglevel = google::GLOG_FATAL;
  }
  ~QuietSolver() { FLAGS_minloglevel = previous_; }

 private:
  int previous_;
};

// a fit that failed: the parameters are reported "not estimated" (no standard error, no
// correlation, no residual), so nothing looks usable
FitResult FailedFit(const std::vector<double>& init_phys,
                    const std::vector<double>& ee_phys,
                    const std::vector<double>& est,
                    const std::vector<bool>& fixed,
                    const std::vector<std::string>& names,
                    FitResult out) {
  out.covariance_ok = false;
  out.covariance_message = "not computed: the solver failed (" + out.termination + ")";
  out.sigma_scale = NAN;
  const auto np = static_cast<Eigen::Index>(names.size());
  out.correlation = Eigen::MatrixXd::Constant(np, np, NAN);
  for (std::size_t i = 0; i < names.size(); ++i) {
    ParameterEstimate pe;
    pe.name = names[i];
    pe.initial = init_phys[i];
    pe.equation_error = ee_phys[i];
    pe.estimate = est[i];
    pe.fixed = fixed[i];
    pe.estimated = fixed[i];
    pe.std_error = fixed[i] ? 0.0 : NAN;
    pe.relative_std_error = fixed[i] ? 0.0 : NAN;
    out.parameters.push_back(pe);
  }
  out.residual_rms.fill(NAN);
  return out;
}

}  // namespace

void CheckLogsHoldTheInputs(const std::vector<IdentLog>& logs, const FitOptions& options) {
  for (const IdentLog& log : logs) {
    if (options.fit_actuators && log.tau_cmd.empty()) {
      throw ConfigError(
          log.name,
          "row header, column tau_cmd1",
          "",
          "fit_actuators needs the commanded input (columns tau_cmd1..3, as `auvtune run --log` writes them "
          "with actuators on) beside the applied tau1..3");
    }
  }
}

// reports each solver iteration to the caller
class IterationReporter final : public ceres::IterationCallback {
 public:
  explicit IterationReporter(const std::function<void(int, double)>& f) : f_(f) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    f_(s.iteration, s.cost);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(int, double)>& f_;
};

FitResult FitVehicle(const std::vector<IdentLog>& logs,
                     const VehicleParams& initial,
                     const FitOptions& options,
                     const std::function<void(int iteration, double cost)>& on_iteration) {
  const std::vector<bool> fixed = CheckInputs(logs, initial, options);
  const ResidualSettings settings = SettingsOf(initial, options);
  const FitLayout layout = options.layout();
  const std::vector<std::string> names = layout.names();
  std::vector<Window> windows = MakeWindows(logs, options.window_s);

  // equation-error pass, then the output-error problem
  const std::vector<double> init_phys = FitVector(initial, layout, options.initial_time_constant_s);
  const std::vector<double> ee_phys = options.equation_error_init
                                          ? internal::EquationErrorEstimate(logs,
                                                                            init_phys,
                                                                            fixed,
                                                                            layout,
                                                                            settings.pitch_munk_sign,
                                                                            settings.m_xg,
                                                                            settings.restoring_x,
                                                                            options.window_s)
                                          : init_phys;
  std::vector<double> block = ToBlock(ee_phys);
  ceres::Problem problem;
  std::vector<const ceres::CostFunction*> costs;
  FitResult out;
  out.free_parameters = BuildProblem(&windows, settings, fixed, options.anchor, &block, &problem, &costs);
  ceres::Solver::Options sopt = SolverOptions(options, out.free_parameters, &windows, block.data());
  IterationReporter reporter(on_iteration);
  if (on_iteration) sopt.callbacks.push_back(&reporter);
  ceres::Solver::Summary summary;
  {
    const QuietSolver quiet(!options.verbose);
    ceres::Solve(sopt, &problem, &summary);
  }

  out.windows = static_cast<int>(windows.size());
  out.residuals = problem.NumResiduals();
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.termination = ceres::TerminationTypeToString(summary.termination_type);
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.solver_time_s = summary.total_time_in_seconds;
  out.solver_brief = summary.BriefReport();
  out.failed = summary.termination_type == ceres::FAILURE || !std::isfinite(summary.final_cost);
  const std::vector<double> est = FromBlock(block);
  out.vehicle = FromFitVector(est, layout, initial);
  if (out.failed) {
    out = FailedFit(init_phys, ee_phys, est, fixed, names, std::move(out));
    out.advice = Advice(out, options);
    return out;
  }

  // standard errors: the block covariance scaled by the residual variance
  const auto c0 = std::chrono::steady_clock::now();
  const long free_count =
      out.free_parameters + (options.anchor == FitOptions::Anchor::kFree ? kStartSize * out.windows : 0);
  const long redundancy = out.residuals - free_count;
  out.sigma_scale = redundancy > 0 ? std::sqrt(2.0 * summary.final_cost / static_cast<double>(redundancy)) : NAN;
  const RowMatrix cov_block = [&] {
    const QuietSolver quiet(!options.verbose);
    return BlockCovariance(windows, costs, fixed, names, options, block.data(), &problem, &out);
  }();
  out.covariance_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  ParameterTable(
      init_phys, ee_phys, est, fixed, PhysicalCovariance(cov_block, out.sigma_scale), block, initial.W, options, &out);
  const RawResiduals raw = RawResidualsOf(windows, block.data(), settings);
  for (int ch = 0; ch < kNumFitChannels; ++ch) out.residual_rms[ch] = raw.Rms(ch);
  out.model = Adequacy(raw, settings, options.inadequate_rms_ratio);
  out.advice = Advice(out, options);
  return out;
}

PredictionError PredictLog(const IdentLog& log,
                           const VehicleParams& vehicle,
                           double window_s,
                           const std::vector<double>* actuators) {
  PredictionError out;
  out.window_s = window_s;
  out.duration_s = log.duration();
  // the model structure the vehicle has (and the actuators, when given)
  FitOptions structure;
  structure.model = vehicle.HasExtendedTerms() ? FitOptions::Model::kExtended : FitOptions::Model::kPaper;
  structure.fit_actuators = actuators != nullptr;
  if (actuators != nullptr && (actuators->size() != kNumActuatorFitParams || log.tau_cmd.empty())) {
    throw ConfigError(log.name,
                      "row header, column tau_cmd1",
                      "",
                      "validating a model with actuators needs a log with the commanded input (tau_cmd1..3)");
  }
  const ResidualSettings s = SettingsOf(vehicle, structure);
  std::vector<double> block = ToBlock(FitVector(vehicle, structure.layout(), 0.0));
  if (actuators != nullptr) std::copy(actuators->begin(), actuators->end(), block.end() - kNumActuatorFitParams);
  const std::vector<IdentLog> one = {log};
  if (actuators == nullptr) {
    // open loop over the whole log, by the simulator's plant
    const Plant plant(VehicleModel(vehicle), Current(CurrentParams{}));
    Rk4Integrator rk4;
    State x = log.x[0];
    std::array<double, kNumFitChannels> sum_sq{};
    for (std::size_t k = 1; k < log.rows(); ++k) {
      rk4.Step(plant, log.t[k - 1], log.dt, log.tau[k - 1], &x);
      for (int ch = 0; ch < kNumFitChannels; ++ch) {
        double d = x[kFirstChannel + ch] - log.x[k][kFirstChannel + ch];
        if (kFirstChannel + ch == kPsi) d -= 2.0 * M_PI * std::round(d / (2.0 * M_PI));
        sum_sq[ch] += d * d;
      }
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, log.rows() - 1));
    for (int ch = 0; ch < kNumFitChannels; ++ch) out.open_loop_rms[ch] = std::sqrt(sum_sq[ch] / n);
  } else {
    // open loop over the whole log: one window from its first row, through the lags
    Window whole{&log, 0, static_cast<int>(log.rows() - 1), {}};
    for (int i = 0; i < kStartSize; ++i) whole.state[i] = log.x[0][kFirstChannel + i];
    const RawResiduals raw = RawResidualsOf({whole}, block.data(), s);
    for (int ch = 0; ch < kNumFitChannels; ++ch) out.open_loop_rms[ch] = raw.Rms(ch);
  }
  // re-anchored windows
  const std::vector<Window> windows = MakeWindows(one, window_s);
  const RawResiduals raw = RawResidualsOf(windows, block.data(), s);
  for (int ch = 0; ch < kNumFitChannels; ++ch) out.window_rms[ch] = raw.Rms(ch);
  return out;
}

std::vector<double> ActuatorEstimates(const FitResult& fit) {
  std::vector<double> out;
  for (const ParameterEstimate& p : fit.parameters) {
    if (std::find(kActuatorFitParamNames.begin(), kActuatorFitParamNames.end(), p.name) !=
        kActuatorFitParamNames.end()) {
      out.push_back(p.estimate);
    }
  }
  return out;
}

}  // namespace auv::fitter
