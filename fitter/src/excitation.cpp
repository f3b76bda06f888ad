#include "auv/fitter/excitation.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "auv/angles.hpp"

namespace auv::fitter {

void ExcitationParams::Validate() const {
  ExcitationParams copy = *this;
  CheckFieldRules(copy, "manoeuvre");
  if (!(tau1_max >= tau1_min)) {
    throw ConfigError(
        "", "/tau1_max", FormatNumber(tau1_max), "must be >= tau1_min = " + FormatNumber(tau1_min), "manoeuvre");
  }
}

void SensorNoise::Validate() const {
  SensorNoise copy = *this;
  CheckFieldRules(copy, "noise");
}

void ExcitationConfig::Validate() const {
  try {
    manoeuvre.Validate();
  } catch (const ConfigError& e) {
    throw e.Within("", "/manoeuvre");
  }
  try {
    noise.Validate();
  } catch (const ConfigError& e) {
    throw e.Within("", "/noise");
  }
}

bool SensorNoise::active() const {
  return position_sigma > 0 || attitude_sigma_deg > 0 || velocity_sigma > 0 || rate_sigma > 0 || position_bias != 0 ||
         attitude_bias_deg != 0 || velocity_bias != 0 || rate_bias != 0 || outlier_fraction > 0;
}

ExcitationController::ExcitationController(const ExcitationParams& params, double period)
    : Controller(period), p_(params) {
  p_.Validate();
}

void ExcitationController::Reset() {
  first_ = true;
  yaw_sign_ = 1.0;
  pitch_sign_ = 1.0;
}

void ExcitationController::Compute(double t, const Measurement& m, const Reference&, Input* tau) {
  if (first_) {
    psi0_ = m.psi();
    first_ = false;
  }
  // surge: staircase through fixed fractions of [tau1_min, tau1_max]
  static constexpr double kLevels[5] = {0.5, 1.0, 0.0, 0.75, 0.25};
  const long step = static_cast<long>(std::floor(t / p_.surge_step_period));
  (*tau)[0] = p_.tau1_min + kLevels[step % 5] * (p_.tau1_max - p_.tau1_min);
  // zig-zags: reverse the moment when the angle passes the switch threshold
  const double dpsi = m.psi() - psi0_;
  if (dpsi > DegToRad(p_.yaw_switch_deg)) yaw_sign_ = -1.0;
  if (dpsi < -DegToRad(p_.yaw_switch_deg)) yaw_sign_ = 1.0;
  if (m.theta() > DegToRad(p_.pitch_switch_deg)) pitch_sign_ = -1.0;
  if (m.theta() < -DegToRad(p_.pitch_switch_deg)) pitch_sign_ = 1.0;
  // chirp: phase 2 pi (f0 s + (f1 - f0) s^2 / (2 T)) with s the time into the current sweep
  const double s = std::fmod(t, p_.chirp_period);
  const double phase = 2.0 * M_PI * (p_.chirp_f0 * s + 0.5 * (p_.chirp_f1 - p_.chirp_f0) * s * s / p_.chirp_period);
  (*tau)[1] = pitch_sign_ * p_.pitch_moment + p_.chirp_amplitude * std::sin(phase);
  (*tau)[2] = yaw_sign_ * p_.yaw_moment + p_.chirp_amplitude * std::cos(phase);
}

RolloutResult RunExcitation(const Scenario& scenario,
                            const ExcitationParams& params,
                            Log* log,
                            const std::function<void(double)>& progress) {
  params.Validate();
  SimConfig sim = scenario.sim;
  sim.duration = params.duration;
  sim.max_error = std::numeric_limits<double>::max();
  sim.Validate();
  ExcitationController controller(params, sim.control_period);
  Scenario run = scenario;
  run.sim = sim;
  SimOptions opt;
  opt.log = log;
  opt.progress = progress;
  return Simulate(run, &controller, opt);
}

long AddSensorNoise(const SensorNoise& noise, Log* log) {
  noise.Validate();
  struct Channel {
    const char* name;
    double sigma, bias;
  };
  const double att_sigma = DegToRad(noise.attitude_sigma_deg), att_bias = DegToRad(noise.attitude_bias_deg);
  const Channel channels[10] = {{"x", noise.position_sigma, noise.position_bias},
                                {"y", noise.position_sigma, noise.position_bias},
                                {"z", noise.position_sigma, noise.position_bias},
                                {"theta", att_sigma, att_bias},
                                {"psi", att_sigma, att_bias},
                                {"u", noise.velocity_sigma, noise.velocity_bias},
                                {"v", noise.velocity_sigma, noise.velocity_bias},
                                {"w", noise.velocity_sigma, noise.velocity_bias},
                                {"q", noise.rate_sigma, noise.rate_bias},
                                {"r", noise.rate_sigma, noise.rate_bias}};
  std::size_t col[10];
  for (int i = 0; i < 10; ++i) col[i] = log->column(channels[i].name);
  std::mt19937_64 rng(static_cast<std::uint64_t>(noise.seed));
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long outliers = 0;
  const std::size_t nc = log->columns.size();
  for (std::size_t r = 0; r < log->rows(); ++r) {
    for (int i = 0; i < 10; ++i) {
      // one normal and one uniform draw per cell, whatever the settings, so seeds stay comparable
      const double g = gauss(rng);
      const double o = unit(rng);
      double& cell = log->data[r * nc + col[i]];
      cell += channels[i].bias + channels[i].sigma * g;
      if (o < noise.outlier_fraction) {
        cell += (g >= 0 ? 1.0 : -1.0) * noise.outlier_size * channels[i].sigma;
        ++outliers;
      }
    }
  }
  return outliers;
}

}  // namespace auv::fitter
