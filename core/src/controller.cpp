#include "auv/controller.hpp"

namespace auv {

Measurement Measure(const State& x, const State& xdot) { return Measure(x, Eigen::Vector3d(xdot.segment<3>(kX))); }

Measurement Measure(const State& x, const Eigen::Vector3d& ground_velocity) {
  Measurement m;
  m.eta1 = x.segment<3>(kX);
  m.theta = x[kTheta];
  m.psi = x[kPsi];
  m.eta1_dot = ground_velocity;
  m.u = x[kU];
  m.q = x[kQ];
  m.r = x[kR];
  return m;
}

const std::vector<std::string>& Controller::signal_names() const {
  static const std::vector<std::string> kNone;
  return kNone;
}

void Controller::GetSignals(double*) const {}

}  // namespace auv
