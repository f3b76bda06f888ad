// `auvtune excite`: an identification manoeuvre on a scenario's plant, logged in the standard CSV
// format with optional seeded sensor noise and outliers.

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "auv/config_io.hpp"
#include "auv/fitter/excitation.hpp"
#include "auv/fitter/fit_io.hpp"
#include "auv/io/files.hpp"
#include "auv/log_csv.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

struct ExciteArgs {
  std::string scenario{"table1"};
  std::string config;
  std::string out;
  std::string truth;
  long long seed{-1};
  std::string duration;  // text: "nan" and "inf" are refused, not taken for "not given"
  bool progress{false};
  bool quiet{false};
};

// the --duration override: "" (none), or a finite duration > 0 in seconds
double DurationFlag(const std::string& text) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(d) || !(d > 0)) {
    throw ConfigError("", "--duration", text, "must be finite and > 0 (s)");
  }
  return d;
}

int Run(const ExciteArgs& a) {
  io::CheckOutputPath("--out", a.out);
  io::CheckOutputPath("--truth", a.truth);
  io::CheckDistinctPaths({{"--out", a.out}, {"--truth", a.truth}}, {{"scenario", a.scenario}, {"--config", a.config}});
  const Scenario sc = LoadScenario(a.scenario);
  fitter::ExcitationConfig cfg;
  if (!a.config.empty()) cfg = fitter::LoadExcitationConfig(a.config);
  if (a.seed >= 0) cfg.noise.seed = static_cast<int>(a.seed);
  if (!a.duration.empty()) cfg.manoeuvre.duration = DurationFlag(a.duration);
  // the manoeuvre's length must fit the scenario's control period: named where it was given
  SimConfig sim = sc.sim;
  sim.duration = cfg.manoeuvre.duration;
  try {
    sim.Validate();
  } catch (const ConfigError& e) {
    if (!a.duration.empty()) throw ConfigError("", "--duration", e.value(), e.rule());
    throw ConfigError(
        a.config.empty() ? "the default manoeuvre" : a.config, "/manoeuvre/duration", e.value(), e.rule());
  }
  Log log;
  const Progress progress("excite/" + sc.name, ShowProgress(a.progress, a.quiet));
  const RolloutResult res = fitter::RunExcitation(
      sc, cfg.manoeuvre, &log, progress.enabled() ? std::function<void(double)>(progress) : nullptr);
  if (!a.truth.empty()) io::WriteOutput(a.truth, LogToCsv(log));
  const long outliers = fitter::AddSensorNoise(cfg.noise, &log);
  io::WriteOutput(a.out, LogToCsv(log));
  std::cout << "excite: " << sc.name << ", " << log.rows() << " rows over " << FormatNumber(res.t_end) << " s at "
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
  Arguments args = AddSubcommand(
      app, "excite", "Run an identification manoeuvre (speed steps, yaw/pitch zig-zags, chirps) and log it as CSV");
  args.Positional(
          "scenario", &a->scenario, "Scenario whose plant (vehicle, current, initial state, control period) is excited")
      .Option("--config", &a->config, "Excitation JSON (configs/excite/*.json): manoeuvre and sensor noise")
      .Option("--out,-o", &a->out, "Write the (noisy) log to this CSV file", true)
      .Option("--truth", &a->truth, "Also write the noise-free log to this CSV file")
      .Option("--seed", &a->seed, "Override the noise seed (an integer in [0, 2147483647])")
      .Option("--duration", &a->duration, "Override the manoeuvre duration (s, > 0)");
  AddProgressFlags(&args, &a->progress, &a->quiet);
  const CLI::App* cmd = args.app();
  return {args.app(), [a, cmd] {
            // -1 is "not given" (the excitation file's seed): a -1 given is refused like any other
            if (Given(cmd, "--seed") && (a->seed < 0 || a->seed > 2147483647)) {
              throw ConfigError("", "--seed", std::to_string(a->seed), "must be an integer in [0, 2147483647]");
            }
            if (!a->duration.empty()) DurationFlag(a->duration);
            return Run(*a);
          }};
}

}  // namespace auv::app
