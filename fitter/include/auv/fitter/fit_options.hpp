#pragma once
/// @file fit_options.hpp
/// Settings of `auvtune fit` (configs/fit/*.json) and the names of the fitted parameters.

#include <array>
#include <string>
#include <vector>

#include "auv/fields.hpp"
#include "auv/vehicle_params.hpp"

namespace auv::fitter {

/// The 17 identifiable parameters of SPEC 1.3, in this order. `restoring` is z_G W - z_B B (N m),
/// `w_minus_b` the buoyancy offset W - B (N): the heave force (W - B) cos(theta) and its surge
/// component -(W - B) sin(theta). A bias of the heave-velocity sensor is indistinguishable from
/// it; hold it with "fixed": ["w_minus_b"] when the vehicle is known to be trimmed.
constexpr int kNumFitParams = 17;
constexpr std::array<const char*, kNumFitParams> kFitParamNames{"m11",
                                                                "m22",
                                                                "m33",
                                                                "m55",
                                                                "m66",
                                                                "Xu",
                                                                "Xuu",
                                                                "Yv",
                                                                "Yvv",
                                                                "Zw",
                                                                "Zww",
                                                                "Mq",
                                                                "Mqq",
                                                                "Nr",
                                                                "Nrr",
                                                                "restoring",
                                                                "w_minus_b"};
/// Indices of the two unbounded parameters.
constexpr int kFitRestoring = 15;
constexpr int kFitBuoyancy = 16;

/// The state channels the fit compares (state indices 3..9): attitude and water-relative
/// velocities. Positions are not fitted: their kinematics add no parameter but the current.
constexpr int kNumFitChannels = 7;
constexpr std::array<const char*, kNumFitChannels> kFitChannelNames{"theta", "psi", "u", "v", "w", "q", "r"};

/// The parameters of a vehicle as the fitter's vector (kFitParamNames order).
std::array<double, kNumFitParams> FitVector(const VehicleParams& p);
/// `base` with the fitted values written back: the buoyancy offset as B = W - w_minus_b (the weight
/// W of `base` is kept: it is the vehicle's mass, weighed), then the restoring coefficient by z_G
/// (z_G = (restoring + z_B B) / W), so W and z_B stay those of `base`.
VehicleParams FromFitVector(const std::array<double, kNumFitParams>& v, const VehicleParams& base);

/// The start of a fit from a known vehicle: its masses, inertias and drag scaled by `factor`, its
/// W, B, z_G and z_B as given (weighed and measured quantities, not guesses to perturb).
VehicleParams ScaledStart(const VehicleParams& known, double factor);

/// Output-error fit by multiple shooting: the logs are cut into windows of `window_s`; in each
/// window the model is integrated by RK4 at the log step from a start state with the logged inputs
/// and compared with the logged states (residual (predicted - logged) / sigma per channel and sample).
struct FitOptions {
  /// Window start states: free (estimated, tied to the logged state by its own residual: robust
  /// to a noisy or outlying start sample) or the logged state itself (re-anchoring).
  enum class Anchor { kFree, kLog };
  static constexpr std::array<const char*, 2> kAnchorNames{"free", "log"};
  /// Robust loss rho(s) of each residual; "none" is plain least squares.
  enum class Loss { kNone, kHuber, kCauchy };
  static constexpr std::array<const char*, 3> kLossNames{"none", "huber", "cauchy"};
  /// schur: the window states eliminated window by window (the inverse of the reduced information
  /// matrix, on `threads` threads); ceres: ceres::Covariance (sparse QR of the whole Jacobian),
  /// the same matrix, slower.
  enum class CovarianceMethod { kSchur, kCeres };
  static constexpr std::array<const char*, 2> kCovarianceMethodNames{"schur", "ceres"};

  double window_s{1.0};  // s, shooting window length
  Anchor anchor{Anchor::kFree};
  Loss loss{Loss::kHuber};
  double loss_scale{3.0};          // -, robust-loss scale in units of the channel sigma
  double attitude_sigma_deg{0.5};  // deg, expected noise on theta, psi (residual weight)
  double velocity_sigma{0.01};     // m/s, expected noise on u, v, w (residual weight)
  double rate_sigma{0.002};        // rad/s, expected noise on q, r (residual weight)
  int max_iterations{100};         // -, Levenberg-Marquardt iteration limit
  int threads{1};                  // -, threads for the solver and the covariance (1: bit-reproducible)
  bool equation_error_init{true};  // initialise by the integral equation-error regression
  bool covariance{true};           // compute standard errors and correlations
  CovarianceMethod covariance_method{CovarianceMethod::kSchur};
  bool verbose{false};  // let Ceres, glog and CHOLMOD print their messages
  double well_determined_rel_std{
      0.02};                        // -, relative standard error at or below which a parameter is "well determined"
  double strong_correlation{0.95};  // -, |correlation| from which a pair is listed as strongly correlated
  double inadequate_rms_ratio{
      2.0};  // -, residual robust spread / sigma above which (any channel) the model is inadequate
  std::vector<std::string> fixed;  // parameters held at the initial vehicle's values (kFitParamNames)

  /// Throws ConfigError for a broken rule or an unknown / unsupported fixed parameter.
  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Field("window_s", &window_s, Positive(), "s", "multiple-shooting window length");
    v.Choice("anchor", &anchor, kAnchorNames, "window start states: free (estimated) | log (re-anchored to the log)");
    v.Choice("loss", &loss, kLossNames, "robust loss per residual: none | huber | cauchy");
    v.Field("loss_scale", &loss_scale, Positive(), "-", "robust-loss scale in channel sigmas");
    v.Field("attitude_sigma_deg", &attitude_sigma_deg, Positive(), "deg", "expected noise on theta, psi (weight)");
    v.Field("velocity_sigma", &velocity_sigma, Positive(), "m/s", "expected noise on u, v, w (weight)");
    v.Field("rate_sigma", &rate_sigma, Positive(), "rad/s", "expected noise on q, r (weight)");
    v.Field("max_iterations", &max_iterations, Closed(1, 10000), "-", "Levenberg-Marquardt iteration limit");
    v.Field("threads",
            &threads,
            Closed(1, 64),
            "-",
            "threads for the solver and the covariance (> 1: Ceres sums in thread order, so results repeat to ~1e-14, "
            "not bit for bit)");
    v.Flag("equation_error_init", &equation_error_init, "initialise by the integral equation-error regression");
    v.Flag("covariance", &covariance, "compute standard errors and correlations");
    v.Choice("covariance_method",
             &covariance_method,
             kCovarianceMethodNames,
             "schur: window states eliminated window by window | ceres: ceres::Covariance, sparse QR (slower)");
    v.Flag("verbose", &verbose, "let Ceres, glog and CHOLMOD print their messages (default: silent)");
    v.Field("well_determined_rel_std",
            &well_determined_rel_std,
            Positive(),
            "-",
            "relative standard error at or below which a parameter is well determined");
    v.Field("strong_correlation",
            &strong_correlation,
            Open(0.0, 1.0),
            "-",
            "|correlation| from which a pair is reported as strongly correlated");
    v.Field("inadequate_rms_ratio",
            &inadequate_rms_ratio,
            Positive(),
            "-",
            "residuals' robust spread (1.4826 x median absolute deviation) over the channel's sigma above which, in "
            "any channel, the verdict is \"model structure inadequate\" (the sigmas must be the sensors' noise)");
    v.Texts("fixed",
            &fixed,
            "parameters held at the initial vehicle's values (names of kFitParamNames: m11 ... restoring)");
  }
};

/// A fit config file: a description and the options.
struct FitConfigFile {
  std::string description;
  FitOptions options;

  void Validate() const { options.Validate(); }
  void VisitFields(FieldVisitor& v) {
    v.Text("description", &description, "free text");
    options.VisitFields(v);
  }
};

}  // namespace auv::fitter
