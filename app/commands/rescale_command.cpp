// `auvtune rescale GAINS --to SCENARIO`: moves a gains file to another vehicle by the rule of
// core/include/auv/gain_scaling.hpp (forces with m11, moments with m55 and m66, adaptation rates
// with the parameters they adapt, the controller's own clip at the target's actuator authority).

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "auv/config_io.hpp"
#include "auv/controller_registry.hpp"
#include "auv/gain_scaling.hpp"
#include "auv/io/files.hpp"
#include "auv/scenario.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

struct RescaleArgs {
  std::string gains;
  std::string to;
  std::string from{"vehicles/paper.json"};
  std::string out;
};

int Rescale(const RescaleArgs& a) {
  io::CheckOutputPath("--out", a.out);
  io::CheckDistinctPaths({{"--out", a.out}}, {{"GAINS", a.gains}, {"--to", a.to}, {"--from", a.from}});
  const ControllerType& type = ControllerOfGainsFile(a.gains);
  std::string source;
  const std::unique_ptr<Gains> gains = LoadGains(type, a.gains, &source);
  const VehicleParams from = LoadVehicle(a.from);
  const Scenario to = LoadScenario(a.to);
  const GainScale scale = GainScale::Between(from, to.vehicle, to.actuators, to.trajectory.speed, &to.sensors);
  const std::unique_ptr<Gains> moved = type.rescale(*gains, scale);
  moved->Validate();
  io::Json j = GainsJson(type, *moved);
  char ratios[160];
  std::snprintf(ratios,
                sizeof(ratios),
                "forces x %.4g (m11), pitch x %.4g (m55), yaw x %.4g (m66)",
                scale.force,
                scale.pitch,
                scale.yaw);
  std::string description = "Rescaled by `auvtune rescale` from " + source + " (made for " + a.from +
                            ") to the vehicle of " + to.name + ": " + ratios;
  if (scale.authority) {
    char clip[160];
    std::snprintf(clip,
                  sizeof(clip),
                  "; commands clipped at the actuators' authority (%.4g N, %.4g N m at %.4g m/s)",
                  scale.tau1_max,
                  scale.tau23_max,
                  to.trajectory.speed);
    description += clip;
  }
  if (scale.position_noise > 0.0 || scale.velocity_noise > 0.0) {
    char floor[200];
    std::snprintf(floor,
                  sizeof(floor),
                  "; envelope floors on y_1 no narrower than 3 (k1 sigma_p + sigma_v), sigma_p = %.4g m, sigma_v = "
                  "%.4g m/s (the sensors')",
                  scale.position_noise,
                  scale.velocity_noise);
    description += floor;
  }
  j["description"] = io::Json(description + ".");
  io::WriteOutput(a.out, j.Dump(2) + "\n");
  std::cerr << "rescale: " << type.name << " gains -> " << a.out << " (" << ratios << ")\n";
  return 0;
}

}  // namespace

Command AddRescaleCommand(CLI::App& app) {
  auto a = std::make_shared<RescaleArgs>();
  Arguments args =
      AddSubcommand(app,
                    "rescale",
                    "Move a gains file to another vehicle (forces with mass, moments with inertia, clip at actuators)");
  args.Positional("GAINS", &a->gains, "Gains file (its \"controller\" names the controller)", true)
      .Option("--to", &a->to, "Scenario of the target vehicle (its vehicle, actuators and path speed)", true)
      .Option("--from", &a->from, "Vehicle file the gains were made for")
      .Option("--out,-o", &a->out, "Gains file to write", true);
  return {args.app(), [a] { return Rescale(*a); }};
}

}  // namespace auv::app
