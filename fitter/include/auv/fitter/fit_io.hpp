#pragma once
/// @file fit_io.hpp
/// JSON of the identification jobs: excitation and fit configs (strict, like config_io.hpp),
/// the fitted vehicle file and the fit report.

#include <string>

#include "auv/fitter/excitation.hpp"
#include "auv/fitter/fit.hpp"
#include "auv/fitter/fit_options.hpp"

namespace auv {

/// Reads {"manoeuvre": {...ExcitationParams}, "noise": {...SensorNoise}} (both optional, every
/// field optional; unknown fields, wrong types and broken rules throw ConfigError).
ExcitationConfig LoadExcitationConfig(const std::string& path);
/// Reads a fit config: FitOptions fields plus "fixed": [parameter names].
FitOptions LoadFitOptions(const std::string& path);

/// A vehicle file (configs/vehicles/ format, readable by LoadVehicle) with a description.
std::string VehicleJson(const VehicleParams& p, const std::string& name, const std::string& description);

/// Inputs of the fit report besides the result.
struct FitReportInputs {
  std::vector<std::string> logs;          // fitted log files
  std::string initial_vehicle;            // source of the initial / fixed values
  std::string options_json;               // resolved FitOptions (FitOptionsJson)
  const PredictionError* validation{nullptr};  // held-out log result, or nullptr
  std::string validation_log;
  double wall_time_s{0};
};

/// JSON text of the resolved options.
std::string FitOptionsJson(const FitOptions& options);
/// The stamped-ready fit report: parameters, correlations, residual_rms, validation, solver.
/// (The caller stamps it with StampReport("fit", ...).)
std::string FitReportJson(const FitResult& result, const FitReportInputs& inputs);

}  // namespace auv
