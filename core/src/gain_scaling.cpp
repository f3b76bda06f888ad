#include "auv/gain_scaling.hpp"

#include <algorithm>
#include <cmath>

#include "auv/angles.hpp"
#include "auv/sensors.hpp"

namespace auv {

GainScale GainScale::Between(const VehicleParams& from,
                             const VehicleParams& to,
                             const ActuatorParams& actuators,
                             double speed,
                             const SensorParams* sensors) {
  from.Validate();
  to.Validate();
  GainScale s;
  s.from = from;
  s.to = to;
  s.force = to.m11 / from.m11;
  s.pitch = to.m55 / from.m55;
  s.yaw = to.m66 / from.m66;
  if (actuators.enabled) {
    actuators.Validate();
    const double q = speed * speed * DegToRad(actuators.fin_max_deg);
    s.authority = true;
    s.tau1_max = std::max(std::abs(actuators.thrust_min), std::abs(actuators.thrust_max));
    s.pitch_moment_max = std::abs(actuators.fin_pitch_moment) * q;
    s.yaw_moment_max = std::abs(actuators.fin_yaw_moment) * q;
    s.tau23_max = std::min(s.pitch_moment_max, s.yaw_moment_max);
  }
  if (sensors != nullptr && sensors->enabled) {
    s.position_noise = sensors->position.sigma;
    s.velocity_noise = sensors->velocity.sigma;
  }
  return s;
}

}  // namespace auv
