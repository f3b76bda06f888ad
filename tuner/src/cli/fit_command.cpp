// `auvtune fit`: identification of the 5-DOF model's parameters from logs (Ceres), with standard
// errors, verdicts, residuals and a held-out validation; writes a vehicle file and a report.

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "auv/config_io.hpp"
#include "auv/file_io.hpp"
#include "auv/fitter/fit.hpp"
#include "auv/fitter/fit_io.hpp"
#include "auv/fitter/ident_log.hpp"
#include "auv/tuner/report_stamp.hpp"
#include "cli/command.hpp"

namespace auv::cli {
namespace {

struct FitArgs {
  std::vector<std::string> logs;
  std::string out;
  std::string report;
  std::string config;
  std::string initial{"vehicles/paper.json"};
  double initial_factor{1.0};
  std::string validate;
  int threads{0};
};

int Run(const FitArgs& a) {
  CheckOutputPath("--out", a.out);
  CheckOutputPath("--report", a.report);
  const auto t0 = std::chrono::steady_clock::now();
  FitOptions opt;
  if (!a.config.empty()) opt = LoadFitOptions(a.config);
  if (a.threads > 0) opt.threads = a.threads;
  const VehicleParams initial = LoadVehicle(a.initial).Scaled(a.initial_factor);
  // a log must hold one window plus a sample; the exact window check is in FitVehicle
  std::vector<IdentLog> logs;
  for (const std::string& path : a.logs) logs.push_back(LoadIdentLog(path, 3));
  const FitResult res = FitVehicle(logs, initial, opt);
  PredictionError val;
  if (!a.validate.empty()) val = PredictLog(LoadIdentLog(a.validate, 2), res.vehicle, opt.window_s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string log_list;
  for (const std::string& l : a.logs) log_list += (log_list.empty() ? "" : ", ") + l;
  WriteFileAtomically(a.out, VehicleJson(res.vehicle, "fitted",
                                         "Fitted by auvtune fit from " + log_list + " (initial: " + a.initial +
                                             " x " + FormatNumber(a.initial_factor) + ")"));
  FitReportInputs in;
  in.logs = a.logs;
  in.initial_vehicle = a.initial + " x " + FormatNumber(a.initial_factor);
  in.options_json = FitOptionsJson(opt);
  in.validation = a.validate.empty() ? nullptr : &val;
  in.validation_log = a.validate;
  in.wall_time_s = wall;
  nlohmann::json report = nlohmann::json::parse(FitReportJson(res, in));
  StampReport("fit", in.options_json + "|" + log_list + "|" + in.initial_vehicle, wall, &report);
  if (!a.report.empty()) WriteFileAtomically(a.report, report.dump(2) + "\n");

  std::printf("fit: %d windows, %ld residuals, %d iterations, %s, %.2f s (solver %.2f s, covariance %.2f s)\n",
              res.windows, res.residuals, res.iterations, res.termination.c_str(), wall, res.solver_time_s,
              res.covariance_time_s);
  std::printf("| parameter | initial | estimate | std error | rel. std | verdict |\n|---|---:|---:|---:|---:|---|\n");
  for (const ParameterEstimate& p : res.parameters) {
    std::printf("| %s | %.6g | %.6g | %.3g | %.3g | %s |\n", p.name.c_str(), p.initial, p.estimate, p.std_error,
                p.relative_std_error, p.fixed ? "fixed" : p.well_determined ? "well determined" : "poorly excited");
  }
  std::printf("residual rms:");
  for (int ch = 0; ch < kNumFitChannels; ++ch) std::printf(" %s %.3g", kFitChannelNames[ch], res.residual_rms[ch]);
  std::printf("\n");
  if (!a.validate.empty()) {
    std::printf("validation (%s) open-loop prediction rms:", a.validate.c_str());
    for (int ch = 0; ch < kNumFitChannels; ++ch) std::printf(" %s %.3g", kFitChannelNames[ch], val.open_loop_rms[ch]);
    std::printf("\n");
  }
  if (!res.covariance_message.empty()) std::printf("covariance: %s\n", res.covariance_message.c_str());
  if (!res.converged) {
    // the outputs are written: a fit stopped by the iteration limit is an outcome to look at
    std::printf("fit did not converge (%s): exit code 1\n", res.termination.c_str());
    return kExitFailure;
  }
  return 0;
}

}  // namespace

Command AddFitCommand(CLI::App& app) {
  auto a = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fit",
      "Identify the vehicle model's parameters from CSV logs (Ceres multiple shooting) and write a vehicle file; "
      "exit 1 (outputs still written) when the solver stops without converging");
  cmd->add_option("logs", a->logs, "CSV logs (standard format: t, states, tau1..3)")->required();
  cmd->add_option("--out,-o", a->out, "Write the fitted vehicle JSON here")->required();
  cmd->add_option("--report", a->report, "Write the fit report JSON here");
  cmd->add_option("--config", a->config, "Fit JSON (configs/fit/*.json): windows, loss, weights, fixed parameters");
  cmd->add_option("--initial", a->initial, "Vehicle file giving the initial and the fixed values, W, B, z_B")
      ->capture_default_str();
  cmd->add_option("--initial-factor", a->initial_factor, "Scale the initial vehicle by this factor (VehicleParams::Scaled)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--validate", a->validate, "Held-out CSV log: report the fitted model's prediction error on it");
  cmd->add_option("--threads", a->threads, "Threads for the Jacobian (overrides the config)")->check(CLI::PositiveNumber);
  return {cmd, [a] { return Run(*a); }};
}

}  // namespace auv::cli
