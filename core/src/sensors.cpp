#include "auv/sensors.hpp"

#include <cmath>

#include "auv/angles.hpp"

namespace auv {

Measurement Measure(const State& x, const State& xdot) { return Measure(x, Eigen::Vector3d(xdot.segment<3>(kX))); }

Measurement Measure(const State& x, const Eigen::Vector3d& ground_velocity) {
  Measurement m;
  m.eta1 = x.segment<3>(kX);
  m.SetAttitude(x[kTheta], x[kPsi]);
  m.eta1_dot = ground_velocity;
  m.u = x[kU];
  m.q = x[kQ];
  m.r = x[kR];
  return m;
}

Measurement Measure(const State& x, const PlantDrift& drift) {
  Measurement m;
  m.eta1 = x.segment<3>(kX);
  m.SetAttitude(x[kTheta], x[kPsi], drift.trig);
  m.eta1_dot = drift.GroundVelocity();
  m.u = x[kU];
  m.q = x[kQ];
  m.r = x[kR];
  return m;
}

void SensorParams::Validate(double control_period) const {
  SensorParams copy = *this;
  CheckFieldRules(copy, "sensors");
  if (position_fix_period > 0.0) {
    const double n = position_fix_period / control_period;
    if (n < 1.0 - 1e-9 || std::abs(n - std::round(n)) > 1e-6 * n) {
      throw ConfigError("",
                        "/position_fix_period",
                        FormatNumber(position_fix_period),
                        "must be a whole number of control periods (" + FormatNumber(control_period) + " s)",
                        "sensors");
    }
  }
}

Sensors::Sensors(const SensorParams& params, double control_period) : p_(params) {
  p_.Validate(control_period);
  if (p_.position_fix_period > 0.0) fix_every_ = std::lround(p_.position_fix_period / control_period);
  ring_.resize(static_cast<std::size_t>(p_.latency_steps) + 1);
  position_ = ErrorOf(p_.position, 1.0);
  attitude_ = ErrorOf(p_.attitude_deg, DegToRad(1.0));
  velocity_ = ErrorOf(p_.velocity, 1.0);
  surge_ = ErrorOf(p_.surge, 1.0);
  rates_ = ErrorOf(p_.rates, 1.0);
  Reset();
}

void Sensors::Reset() {
  rng_.Seed(static_cast<std::uint64_t>(p_.seed));
  step_ = 0;
  last_fix_.setZero();
}

Sensors::ChannelError Sensors::ErrorOf(const ChannelNoise& n, double scale) {
  ChannelError c;
  c.active = n.sigma != 0.0 || n.bias != 0.0 || n.outlier_rate != 0.0;
  c.bias = scale * n.bias;
  c.sigma = scale * n.sigma;
  c.outlier_rate = n.outlier_rate;
  c.outlier = scale * n.outlier_size * n.sigma;
  return c;
}

// inlined into Read: eight calls per control step
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline double
Sensors::Error(const ChannelError& c) {
  if (!c.active) return 0.0;
  double out = c.bias + c.sigma * rng_.Normal();
  if (c.outlier_rate > 0.0 && rng_.Uniform01() < c.outlier_rate) out += rng_.Uniform01() < 0.5 ? -c.outlier : c.outlier;
  return out;
}

namespace {

// cos and sin of a small angle error d: the Taylor series to the d^8 and d^7 terms below 0.02 rad
// (the next terms are under 1e-20), the library functions above
void SmallAngleCosSin(double d, double* c, double* s) {
  if (std::abs(d) < 0.02) {
    const double d2 = d * d;
    *c = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0 * (1.0 - d2 / 56.0)));
    *s = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)));
  } else {
    *c = std::cos(d);
    *s = std::sin(d);
  }
}

// the sines and cosines of theta + d_theta and psi + d_psi from those of theta and psi (the
// plant's, at hand) by the angle-addition formulas: no trigonometric call for sensor-sized errors
AttitudeTrig PerturbedTrig(const AttitudeTrig& a, double d_theta, double d_psi) {
  double c, s;
  AttitudeTrig out;
  SmallAngleCosSin(d_theta, &c, &s);
  out.ct = a.ct * c - a.st * s;
  out.st = a.st * c + a.ct * s;
  SmallAngleCosSin(d_psi, &c, &s);
  out.cp = a.cp * c - a.sp * s;
  out.sp = a.sp * c + a.cp * s;
  return out;
}

}  // namespace

const Measurement& Sensors::Read(const State& x, const PlantDrift& drift) {
  // this step's reading, into its slot of the ring
  const std::size_t n = ring_.size();
  Measurement& m = ring_[static_cast<std::size_t>(step_) % n];
  if (step_ % fix_every_ == 0) {
    for (int i = 0; i < 3; ++i) last_fix_[i] = x[kX + i] + Error(position_);
  }
  m.eta1 = last_fix_;
  const double d_theta = Error(attitude_), d_psi = Error(attitude_);
  m.SetAttitude(x[kTheta] + d_theta, x[kPsi] + d_psi, PerturbedTrig(drift.trig, d_theta, d_psi));
  const Eigen::Vector3d v = drift.GroundVelocity();
  for (int i = 0; i < 3; ++i) m.eta1_dot[i] = v[i] + Error(velocity_);
  m.u = x[kU] + Error(surge_);
  m.q = x[kQ] + Error(rates_);
  m.r = x[kR] + Error(rates_);
  // the one the controller gets: latency_steps old (the first reading until there is one)
  const long lag = std::min<long>(step_, p_.latency_steps);
  const Measurement& used = ring_[static_cast<std::size_t>(step_ - lag) % n];
  ++step_;
  return used;
}

}  // namespace auv
