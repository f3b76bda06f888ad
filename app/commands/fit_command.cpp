// `auvtune fit`: identification of the 5-DOF model's parameters from logs (Ceres), with standard
// errors, verdicts, residuals and a held-out validation; writes a vehicle file and a report.

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "auv/config_io.hpp"
#include "auv/fitter/fit.hpp"
#include "auv/fitter/fit_io.hpp"
#include "auv/fitter/ident_log.hpp"
#include "auv/io/files.hpp"
#include "auv/report/fit_report.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

using namespace auv::fitter;

struct FitArgs {
  std::vector<std::string> logs;
  std::string out;
  std::string report;
  std::string config;
  std::string initial;  // empty: the paper vehicle, said on stderr
  double initial_factor{1.0};
  std::string validate;
  int threads{0};
  bool verbose{false};
  bool progress{false};
  bool quiet{false};
};

int Run(const FitArgs& a) {
  io::CheckOutputPath("--out", a.out);
  io::CheckOutputPath("--report", a.report);
  std::vector<std::pair<std::string, std::string>> inputs = {
      {"--config", a.config}, {"--initial", a.initial}, {"--validate", a.validate}};
  for (const std::string& l : a.logs) inputs.emplace_back("a log", l);
  io::CheckDistinctPaths({{"--out", a.out}, {"--report", a.report}}, inputs);
  const auto t0 = std::chrono::steady_clock::now();
  FitOptions opt;
  if (!a.config.empty()) opt = LoadFitOptions(a.config);
  if (a.threads > 0) opt.threads = a.threads;
  if (a.verbose) opt.verbose = true;
  const std::string initial_path = a.initial.empty() ? "vehicles/paper.json" : a.initial;
  const VehicleParams initial = ScaledStart(LoadVehicle(initial_path), a.initial_factor);
  // a log must hold one window plus a sample; the exact window check is in FitVehicle
  std::vector<IdentLog> logs;
  for (const std::string& path : a.logs) logs.push_back(LoadIdentLog(path, 3));
  CheckLogsHoldTheInputs(logs, opt);
  if (a.initial.empty()) {  // said once the inputs are read, so a bad input still gets a one-line error
    std::cerr << "auvtune fit: NOTE no --initial given: starting from the paper's vehicle (vehicles/paper.json), "
                 "whose W, B, z_G and z_B are held or used as the start; give your vehicle's file with --initial\n";
  }
  // progress: the solver's iteration and cost, on one line of stderr
  const bool show = ShowProgress(a.progress, a.quiet);
  const auto on_iteration = [&opt](int k, double cost) {
    std::fprintf(stderr, "\rfit: iteration %d of at most %d, cost %.6g   ", k, opt.max_iterations, cost);
    std::fflush(stderr);
  };
  const FitResult res = FitVehicle(logs, initial, opt, show ? std::function<void(int, double)>(on_iteration) : nullptr);
  if (show) std::fprintf(stderr, "\n");
  PredictionError val;
  const bool validate = !a.validate.empty() && !res.failed;
  if (validate) {
    const std::vector<double> actuators = ActuatorEstimates(res);
    val = PredictLog(LoadIdentLog(a.validate, 2), res.vehicle, opt.window_s, opt.fit_actuators ? &actuators : nullptr);
  }

  report::FitReportInputs in;
  in.logs = a.logs;
  in.initial_vehicle = initial_path + " x " + FormatNumber(a.initial_factor);
  in.options = opt;
  in.validation = validate ? &val : nullptr;
  in.validation_log = a.validate;
  in.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string log_list;
  for (const std::string& l : a.logs) log_list += (log_list.empty() ? "" : ", ") + l;
  // a failed fit estimated nothing: no vehicle file, so none can be used by mistake
  if (!res.failed) {
    const std::string description = "Fitted by auvtune fit from " + log_list + " (initial: " + in.initial_vehicle + ")";
    io::WriteOutput(a.out, VehicleJson(res.vehicle, "fitted", description).Dump(2) + "\n");
  }
  if (!a.report.empty()) io::WriteOutput(a.report, report::FitReportJson(res, in).Dump(2) + "\n");
  std::cout << report::FitSummaryText(res, in);
  if (res.failed) {
    std::cout << "fit failed (" << res.termination << "): nothing was estimated and no vehicle file was written"
              << (a.report.empty() ? "" : "; the report says why") << " (exit code 1)\n";
    return kExitFailure;
  }
  if (!res.converged) {
    // the outputs are written: a fit stopped by the iteration limit is an outcome to look at
    std::cout << "fit did not converge (" << res.termination << "): exit code 1\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace

Command AddFitCommand(CLI::App& app) {
  auto a = std::make_shared<FitArgs>();
  Arguments args = AddSubcommand(app,
                                 "fit",
                                 "Identify the vehicle model's parameters from CSV logs (Ceres multiple shooting) and "
                                 "write a vehicle file; exit 1 (outputs still written) when the solver stops without "
                                 "converging");
  args.Positionals("logs", &a->logs, "CSV logs (standard format: t, states, tau1..3)")
      .Option("--out,-o", &a->out, "Write the fitted vehicle JSON here", true)
      .Option("--report", &a->report, "Write the fit report JSON here")
      .Option("--config", &a->config, "Fit JSON (configs/fit/*.json): windows, loss, weights, fixed parameters")
      .Option("--initial",
              &a->initial,
              "Vehicle file giving the start, the fixed values and W, B, z_G, z_B (default: the paper's "
              "vehicle, with a note on stderr)")
      .Option("--initial-factor",
              &a->initial_factor,
              "Scale the start's masses, inertias, drag and extended terms by this factor (> 0; default 1; "
              "W, B, z_G, z_B, x_G, x_B unscaled)")
      .Option("--validate", &a->validate, "Held-out CSV log: report the fitted model's prediction error on it")
      .Option("--threads", &a->threads, "Threads for the Jacobian (an integer in [1, 64]; overrides the config)")
      .Flag("--verbose", &a->verbose, "Let Ceres, glog and CHOLMOD print their messages (silent by default)");
  AddProgressFlags(&args, &a->progress, &a->quiet);
  return {args.app(), [a] {
            if (!(std::isfinite(a->initial_factor) && a->initial_factor > 0)) {
              throw ConfigError("", "--initial-factor", FormatNumber(a->initial_factor), "must be finite and > 0");
            }
            if (a->threads < 0 || a->threads > 64) {
              throw ConfigError("", "--threads", std::to_string(a->threads), "must be an integer in [1, 64]");
            }
            return Run(*a);
          }};
}

}  // namespace auv::app
