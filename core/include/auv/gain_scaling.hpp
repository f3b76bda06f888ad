#pragma once
/// @file gain_scaling.hpp
/// Moving gains from one vehicle to another. The rule: a gain keeps the closed loop's
/// accelerations. A gain (or bound, or adaptation rate) in newtons scales with the surge mass
/// m11, one in newton metres with the pitch inertia m55 (pitch loop) or the yaw inertia m66 (yaw
/// loop); gains in accelerations, rates and lengths are kept. Where the controller has its own clip
/// (GAPPC, PPC, DCARC `saturate`), the target's actuator authority sets it: the thrust limit, and
/// the smaller of the stern planes' and rudders' moments at the mission's speed and full
/// deflection. Where the target has noisy sensors, a prescribed envelope may not be narrower than
/// the noise of the error it bounds (the error transform would chase the noise and saturate the
/// fins): PPC's constant first-loop floor rho1_inf is raised to at least 3 (k1 sigma_position +
/// sigma_velocity), the noise of y_1 = R^T (eta_1_dot - eta_1d_dot + K_1 eta_1e). Each
/// controller's gains apply this in their Rescale() (configs/gains/README.md lists, field by
/// field, what scales with what).

#include "auv/actuators.hpp"
#include "auv/vehicle_params.hpp"

namespace auv {

struct SensorParams;

struct GainScale {
  double force{1.0};  // target m11 / source m11
  double pitch{1.0};  // target m55 / source m55
  double yaw{1.0};    // target m66 / source m66

  bool authority{false};         // the target has actuators: clip at their authority
  double tau1_max{0.0};          // N, the thrust limit max(|thrust_min|, thrust_max)
  double tau23_max{0.0};         // N m, min over the fins of |coefficient| U^2 delta_max
  double pitch_moment_max{0.0};  // N m, the stern planes' |M_delta| U^2 delta_max
  double yaw_moment_max{0.0};    // N m, the rudders' |N_delta| U^2 delta_max
  VehicleParams from, to;        // the two vehicles (model-based gains scale with their parameters)
  double position_noise{0.0};    // m, the target's position-sensor sigma (0: perfect sensors)
  double velocity_noise{0.0};    // m/s, its ground-velocity sigma

  /// From the vehicle the gains were made for to the target vehicle with its actuators and
  /// sensors (each ignored unless enabled; no sensors given: perfect ones) at the mission speed `speed` (m/s).
  static GainScale Between(const VehicleParams& from,
                           const VehicleParams& to,
                           const ActuatorParams& actuators,
                           double speed,
                           const SensorParams* sensors = nullptr);

  /// The narrowest envelope floor for y_1 with first-loop gain k1: 3 (k1 sigma_p + sigma_v).
  double NoiseFloorY1(double k1) const { return 3.0 * (k1 * position_noise + velocity_noise); }

  double Pitch(double x) const { return x * pitch; }
  double Yaw(double x) const { return x * yaw; }
  double Force(double x) const { return x * force; }
};

}  // namespace auv
