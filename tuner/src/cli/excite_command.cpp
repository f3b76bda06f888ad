// `auvtune excite`: an identification manoeuvre on a scenario's plant, logged in the standard CSV
// format with optional seeded sensor noise and outliers.

#include <iostream>
#include <memory>
#include <string>

#include "auv/config_io.hpp"
#include "auv/file_io.hpp"
#include "auv/fitter/excitation.hpp"
#include "auv/fitter/fit_io.hpp"
#include "cli/command.hpp"

namespace auv::cli {
namespace {

struct ExciteArgs {
  std::string scenario{"table1"};
  std::string config;
  std::string out;
  std::string truth;
  int seed{-1};
  double duration{0};
};

int Run(const ExciteArgs& a) {
  CheckOutputPath("--out", a.out);
  CheckOutputPath("--truth", a.truth);
  const Scenario sc = LoadScenario(a.scenario);
  ExcitationConfig cfg;
  if (!a.config.empty()) cfg = LoadExcitationConfig(a.config);
  if (a.seed >= 0) cfg.noise.seed = a.seed;
  if (a.duration > 0) cfg.manoeuvre.duration = a.duration;
  RolloutResult res = RunExcitation(sc, cfg.manoeuvre);
  if (!a.truth.empty()) WriteFileAtomically(a.truth, LogToCsv(res.log));
  const long outliers = AddSensorNoise(cfg.noise, &res.log);
  WriteFileAtomically(a.out, LogToCsv(res.log));
  std::cout << "excite: " << sc.name << ", " << res.log.rows() << " rows over " << FormatNumber(res.t_end) << " s at "
            << FormatNumber(sc.sim.control_period) << " s, noise " << (cfg.noise.active() ? "on" : "off") << " (seed "
            << cfg.noise.seed << ", " << outliers << " outlier cells) -> " << a.out << "\n";
  if (res.diverged()) {
    std::cout << "diverged: " << res.message << "\n";
    return kExitDiverged;
  }
  return 0;
}

}  // namespace

Command AddExciteCommand(CLI::App& app) {
  auto a = std::make_shared<ExciteArgs>();
  CLI::App* cmd = app.add_subcommand(
      "excite", "Run an identification manoeuvre (speed steps, yaw/pitch zig-zags, chirps) and log it as CSV");
  cmd->add_option("scenario", a->scenario,
                  "Scenario whose plant (vehicle, current, initial state, control period) is excited")
      ->capture_default_str();
  cmd->add_option("--config", a->config, "Excitation JSON (configs/excite/*.json): manoeuvre and sensor noise");
  cmd->add_option("--out,-o", a->out, "Write the (noisy) log to this CSV file")->required();
  cmd->add_option("--truth", a->truth, "Also write the noise-free log to this CSV file");
  cmd->add_option("--seed", a->seed, "Override the noise seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", a->duration, "Override the manoeuvre duration (s)")->check(CLI::PositiveNumber);
  return {cmd, [a] { return Run(*a); }};
}

}  // namespace auv::cli
