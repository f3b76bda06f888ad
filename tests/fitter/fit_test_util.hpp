#pragma once
// Shared synthetic logs for the fitter tests: a short identification manoeuvre on the paper vehicle.

#include <string>

#include "auv/config_io.hpp"
#include "auv/fitter/excitation.hpp"
#include "auv/fitter/ident_log.hpp"

namespace auv::fitter::testing {

/// A manoeuvre short enough for the test suite (surge levels every 6 s so that a 30 s log holds five).
inline ExcitationParams ShortManoeuvre(double duration) {
  ExcitationParams p;
  p.duration = duration;
  p.surge_step_period = 6.0;
  p.chirp_period = 15.0;
  return p;
}

/// The log of `manoeuvre` on the table1 plant (paper vehicle, no current), with `noise` applied,
/// sampled at 50 Hz (half the scenario's rate, to keep the sanitizer build of the suite fast; the
/// fitter integrates at the log step, as the simulator did, so recovery stays exact).
inline IdentLog SyntheticLog(const ExcitationParams& manoeuvre,
                             const SensorNoise& noise,
                             const std::string& name,
                             const VehicleParams& vehicle = VehicleParams{}) {
  Scenario sc = LoadScenario("table1");
  sc.vehicle = vehicle;
  sc.sim.control_period = 0.02;
  Log log;
  RunExcitation(sc, manoeuvre, &log);
  AddSensorNoise(noise, &log);
  return ToIdentLog(log, name, 3);
}

/// The realistic sensor of the issue: 0.05 m, 0.5 deg, 0.01 m/s, 0.002 rad/s.
inline SensorNoise RealisticNoise(int seed, double outlier_fraction) {
  SensorNoise n;
  n.position_sigma = 0.05;
  n.attitude_sigma_deg = 0.5;
  n.velocity_sigma = 0.01;
  n.rate_sigma = 0.002;
  n.outlier_fraction = outlier_fraction;
  n.outlier_size = 20.0;
  n.seed = seed;
  return n;
}

}  // namespace auv::fitter::testing
