#pragma once
/// @file fit.hpp
/// Identification of the 5-DOF model from logs (`auvtune fit`): equation-error initialisation,
/// robust multiple-shooting output-error fit with Ceres, covariance and validation.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "auv/fitter/fit_options.hpp"
#include "auv/fitter/ident_log.hpp"
#include "auv/vehicle_params.hpp"

namespace auv::fitter {

/// One parameter of the fit.
struct ParameterEstimate {
  std::string name;
  double initial{0};             // value of the initial vehicle
  double equation_error{0};      // value after the equation-error pass (= initial when skipped or fixed)
  double estimate{0};            // fitted value
  double std_error{0};           // standard error (NaN when not computable; 0 when fixed)
  double relative_std_error{0};  // std_error / |estimate| (w_minus_b: std_error / W, its estimate may be 0)
  bool fixed{false};
  bool at_bound{false};         // free and ended on its lower bound (a mass or drag at zero, m22 or m33 at m11)
  bool well_determined{false};  // free, not at a bound, and relative_std_error <= well_determined_rel_std
  bool estimated{true};         // false when the fit failed (the verdict is then "not estimated")
};

/// Whether the model explains the logs, judged from the fit's raw residuals (predicted samples of
/// every window): their RMS against the configured noise sigma of each channel, and their
/// whiteness (lag-1 autocorrelation and the Ljung-Box statistic over kLjungBoxLags lags, pooled
/// over the windows without crossing a window's boundary). A model with the vehicle's structure
/// leaves residuals at the noise level; residuals "well above" it mean terms are missing, whatever
/// the parameters' standard errors say. The verdict uses the robust spread (1.4826 x the median
/// absolute deviation, which is sigma for Gaussian noise and ignores a few outliers) over sigma:
/// above FitOptions::inadequate_rms_ratio in any channel, the model is inadequate.
struct ModelAdequacy {
  static constexpr int kLjungBoxLags = 10;
  static constexpr double kLjungBoxCritical = 23.209;       // chi^2 with 10 degrees of freedom, 99th percentile
  std::array<double, kNumFitChannels> rms_over_sigma{};     // raw rms / sigma (outliers included)
  std::array<double, kNumFitChannels> robust_over_sigma{};  // 1.4826 MAD / sigma: the verdict's figure
  std::array<double, kNumFitChannels> lag1_autocorrelation{};
  std::array<double, kNumFitChannels> ljung_box_q{};
  std::array<bool, kNumFitChannels> white{};  // ljung_box_q <= kLjungBoxCritical
  double worst_spread_over_sigma{0};          // the largest robust_over_sigma
  std::string worst_channel;
  bool adequate{false};  // worst_spread_over_sigma <= the limit
  bool computed{false};  // false when the fit failed
};

/// Outcome of a fit, as data (a fit that did not converge is reported, not thrown).
struct FitResult {
  VehicleParams vehicle;                      // the fitted vehicle
  std::vector<ParameterEstimate> parameters;  // kFitParamNames order
  Eigen::MatrixXd correlation;                // kNumFitParams square (NaN rows and columns for fixed parameters)
  bool covariance_ok{false};
  std::string covariance_message;  // why the covariance is missing, if it is
  double sigma_scale{0};           // sqrt(2 cost / (residuals - free parameters)), scales the covariance
  std::array<double, kNumFitChannels> residual_rms{};  // per channel, raw units (rad, m/s, rad/s)
  ModelAdequacy model;
  /// What to try when the fit did not converge, failed, or its model is inadequate (empty otherwise).
  std::string advice;
  int windows{0};
  long residuals{0};
  int free_parameters{0};  // model parameters fitted
  // solver
  int iterations{0};
  std::string termination;
  bool converged{false};
  /// The solver failed (Ceres FAILURE, or a non-finite cost, e.g. a log the model cannot follow):
  /// nothing was estimated, and no vehicle should be written from this result.
  bool failed{false};
  double initial_cost{0}, final_cost{0};
  double solver_time_s{0};
  double covariance_time_s{0};
  std::string solver_brief;
};

/// Throws ConfigError naming the first log without the commanded input (tau_cmd1..3) when the
/// options fit the actuators (FitVehicle checks it too; a caller can check before any other work).
void CheckLogsHoldTheInputs(const std::vector<IdentLog>& logs, const FitOptions& options);

/// Fits the free parameters of `initial` to the logs (all with the same sample period).
/// Fixed parameters keep the initial values. W and z_B are never fitted (the fitted restoring
/// coefficient and buoyancy offset are realised through B and z_G); neither is the pitch-Munk option.
/// Throws ConfigError for unusable options (e.g. m22 fixed while m11 is fitted) or logs too short
/// for one window.
/// `on_iteration`, when given, is called after every solver iteration with its number and cost.
FitResult FitVehicle(const std::vector<IdentLog>& logs,
                     const VehicleParams& initial,
                     const FitOptions& options,
                     const std::function<void(int iteration, double cost)>& on_iteration = {});

/// Prediction error of a model on a (held-out) log, per channel (kFitChannelNames).
struct PredictionError {
  std::array<double, kNumFitChannels> open_loop_rms{};  // one simulation over the whole log from its first row
  std::array<double, kNumFitChannels> window_rms{};     // windows of window_s re-anchored at the logged state
  double window_s{0};
  double duration_s{0};
};

/// Simulates `vehicle` on the log's inputs (RK4 at the log step, no current: the velocities are
/// water-relative) and compares with the logged states. With `actuators` (the 5 values of
/// kActuatorFitParamNames, as a fit_actuators fit estimates them) the model is driven by the
/// commanded input (the log must hold tau_cmd1..3) through the lags, with the fins' side forces.
PredictionError PredictLog(const IdentLog& log,
                           const VehicleParams& vehicle,
                           double window_s,
                           const std::vector<double>* actuators = nullptr);

/// The actuators' estimates of a fit_actuators fit (kActuatorFitParamNames order); empty otherwise.
std::vector<double> ActuatorEstimates(const FitResult& fit);

}  // namespace auv::fitter
