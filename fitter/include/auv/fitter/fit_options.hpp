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

/// The 16 terms of a real torpedo that the "extended" model estimates beyond kFitParamNames
/// (VehicleParams' fields of the same names: couplings, cross damping, lift). x_G, x_B and the
/// rigid-body m x_G they imply are taken from the initial vehicle.
constexpr int kNumExtendedFitParams = 16;
constexpr std::array<const char*, kNumExtendedFitParams> kExtendedFitParamNames{
    "Yrdot", "Nvdot", "Zqdot", "Mwdot", "Yr", "Nv", "Zq", "Mw", "Yuv", "Yur", "Zuw", "Zuq", "Muw", "Muq", "Nuv", "Nur"};

/// The actuators' parameters that fit_actuators estimates: the first-order time constant (s) of
/// each input channel (applied_dot = (commanded - applied) / T for the thrust, the pitch moment and
/// the yaw moment), and the fins' side forces per moment (1/m): stern planes and rudders make
/// Z = (Z_delta / M_delta) M and Y = (Y_delta / N_delta) N at every instant, whatever the speed.
constexpr int kNumActuatorFitParams = 5;
constexpr int kNumTimeConstants = 3;  // the first three
constexpr std::array<const char*, kNumActuatorFitParams> kActuatorFitParamNames{"thrust_time_constant",
                                                                                "pitch_time_constant",
                                                                                "yaw_time_constant",
                                                                                "heave_force_per_pitch_moment",
                                                                                "sway_force_per_yaw_moment"};

/// Which parameters a fit estimates, and where they sit in its vector: the 17 of kFitParamNames,
/// then (model "extended") the 16 of kExtendedFitParamNames, then (fit_actuators) the 5 of
/// kActuatorFitParamNames.
struct FitLayout {
  bool extended{false};
  bool actuators{false};
  int size() const {
    return kNumFitParams + (extended ? kNumExtendedFitParams : 0) + (actuators ? kNumActuatorFitParams : 0);
  }
  int extended_offset() const { return kNumFitParams; }  // meaningful when `extended`
  int actuator_offset() const { return kNumFitParams + (extended ? kNumExtendedFitParams : 0); }
  bool IsActuator(int i) const { return actuators && i >= actuator_offset(); }
  bool IsTimeConstant(int i) const { return IsActuator(i) && i < actuator_offset() + kNumTimeConstants; }
  std::vector<std::string> names() const;
};

/// The state channels the fit compares (state indices 3..9): attitude and water-relative
/// velocities. Positions are not fitted: their kinematics add no parameter but the current.
constexpr int kNumFitChannels = 7;
constexpr std::array<const char*, kNumFitChannels> kFitChannelNames{"theta", "psi", "u", "v", "w", "q", "r"};

/// The parameters of a vehicle as the fitter's vector (kFitParamNames order).
std::array<double, kNumFitParams> FitVector(const VehicleParams& p);
/// The same in `layout`: then the extended terms, then the actuators' (`time_constant` each, no
/// side forces).
std::vector<double> FitVector(const VehicleParams& p, const FitLayout& layout, double time_constant);
/// `base` with the fitted values written back: the buoyancy offset as B = W - w_minus_b (the weight
/// W of `base` is kept: it is the vehicle's mass, weighed), then the restoring coefficient by z_G
/// (z_G = (restoring + z_B B) / W), so W and z_B stay those of `base`; the extended terms when the
/// layout has them (the actuators' parameters are not the vehicle's).
VehicleParams FromFitVector(const std::vector<double>& v, const FitLayout& layout, const VehicleParams& base);

/// The start of a fit from a known vehicle: its masses, inertias, drag and extended terms
/// (couplings, cross damping, lift) scaled by `factor`, its W, B, z_G, z_B, x_G and x_B as given
/// (weighed and measured quantities, not guesses to perturb).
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
  /// The model structure fitted: the paper's (kFitParamNames) or with the terms of a real torpedo
  /// as well (kExtendedFitParamNames).
  enum class Model { kPaper, kExtended };
  static constexpr std::array<const char*, 2> kModelNames{"paper", "extended"};

  Model model{Model::kPaper};
  /// Estimate the actuators (kActuatorFitParamNames): the model is driven by the commanded input
  /// (log columns tau_cmd1..3) through a first-order lag per channel, started in each window from
  /// the applied input logged at its start (tau1..3), and the fins' side forces follow the moments.
  bool fit_actuators{false};
  double initial_time_constant_s{0.1};  // s, start of every time constant (fit_actuators)
  double window_s{1.0};                 // s, shooting window length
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
  FitLayout layout() const { return FitLayout{model == Model::kExtended, fit_actuators}; }

  void VisitFields(FieldVisitor& v) {
    v.Choice("model",
             &model,
             kModelNames,
             "model structure: paper (17 parameters) | extended (and the 16 coupling, cross-damping and lift terms)",
             Presence::kExtension);
    v.Flag("fit_actuators",
           &fit_actuators,
           "estimate the actuators' time constants and the fins' side forces per moment from the commanded input "
           "(columns tau_cmd1..3)",
           Presence::kExtension);
    v.Field("initial_time_constant_s",
            &initial_time_constant_s,
            Positive(),
            "s",
            "start of each time constant when fit_actuators is on",
            Presence::kExtension);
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
            "parameters held at the initial values (names of the fitted model's parameters: m11 ... w_minus_b, "
            "the extended terms, the actuators')");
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
