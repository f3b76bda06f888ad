#include "auv/scenario.hpp"

#include <cmath>

namespace auv {

void Scenario::Validate() const {
  vehicle.Validate();
  if (nominal.explicit_vehicle) nominal.vehicle.Validate();
  current.Validate();
  trajectory.Validate();
  sim.Validate();
  metrics.Validate();
  try {
    if (!metrics.track_legs.empty()) CheckTrackLegs(metrics, Trajectory(trajectory).legs());
  } catch (const ConfigError& e) {
    throw e.Within("", "/metrics");
  }
  actuators.Validate();
  sensors.Validate(sim.control_period);
  if (!(std::abs(initial.theta_deg) < sim.max_pitch_deg)) {
    throw ConfigError("",
                      "/initial_state/theta_deg",
                      FormatNumber(initial.theta_deg),
                      "|theta(0)| must be below sim/max_pitch_deg = " + FormatNumber(sim.max_pitch_deg),
                      "scenario");
  }
  for (const auto& [w, key] :
       {std::pair{metrics.e_l_window, "/metrics/e_l_window"}, std::pair{metrics.e_b_window, "/metrics/e_b_window"}}) {
    if (w[1] > sim.duration + 1e-9) {
      throw ConfigError("",
                        key,
                        "[" + FormatNumber(w[0]) + ", " + FormatNumber(w[1]) + "]",
                        "window must end within the run (sim/duration = " + FormatNumber(sim.duration) + " s)",
                        "scenario");
    }
  }
}

}  // namespace auv
