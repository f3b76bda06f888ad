#pragma once
/// @file controller.hpp
/// The interface every trajectory-tracking controller implements.

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <initializer_list>
#include <string>
#include <vector>

#include "auv/fields.hpp"
#include "auv/gain_scaling.hpp"
#include "auv/rotation.hpp"
#include "auv/state.hpp"
#include "auv/trajectory.hpp"

namespace auv {

/// What a controller may measure (SPEC D): position, attitude, ground velocity, the water-relative
/// surge speed and the body rates. Sway, heave and the current are not measured.
/// The attitude is set through SetAttitude, which keeps its sines and cosines, so controllers build
/// R(theta, psi) from them (R()) without trigonometric calls of their own.
struct Measurement {
  Eigen::Vector3d eta1{Eigen::Vector3d::Zero()};      // m, NED position
  Eigen::Vector3d eta1_dot{Eigen::Vector3d::Zero()};  // m/s, NED ground velocity
  double u{0.0};                                      // m/s, water-relative surge speed
  double q{0.0};                                      // rad/s, pitch rate
  double r{0.0};                                      // rad/s, yaw rate

  /// Sets pitch theta (rad, nose-up positive) and yaw psi (rad).
  void SetAttitude(double theta, double psi) { SetAttitude(theta, psi, TrigOf(theta, psi)); }
  /// The same when their sines and cosines are at hand (`trig` must be TrigOf(theta, psi)).
  void SetAttitude(double theta, double psi, const AttitudeTrig& trig) {
    theta_ = theta;
    psi_ = psi;
    trig_ = trig;
  }
  double theta() const { return theta_; }
  double psi() const { return psi_; }
  const AttitudeTrig& trig() const { return trig_; }
  /// R(theta, psi), body -> NED.
  Eigen::Matrix3d R() const { return BodyToNed(trig_); }

 private:
  double theta_{0.0};
  double psi_{0.0};
  AttitudeTrig trig_;
};

/// Measurements are made from the plant by the sensors (sensors.hpp).

/// Optional actuator limits (SPEC 3.5 step 6, 9 #19; the paper states none, so off by default).
/// Its fields sit flat in a controller's gains ("saturate", "tau1_max", "tau23_max").
struct ActuatorLimits {
  bool saturate{false};     // clip the outputs to the limits below
  double tau1_max{1000.0};  // N, |tau_1| limit
  double tau23_max{300.0};  // N m, |tau_2|, |tau_3| limit

  /// CAUTION: hot loop. Clips tau in place when `saturate`.
  void Apply(Input* tau) const {
    if (!saturate) return;
    (*tau)[0] = std::clamp((*tau)[0], -tau1_max, tau1_max);
    (*tau)[1] = std::clamp((*tau)[1], -tau23_max, tau23_max);
    (*tau)[2] = std::clamp((*tau)[2], -tau23_max, tau23_max);
  }

  /// To another vehicle (gain_scaling.hpp): the target's actuator authority when it has actuators,
  /// else the limits scaled like forces and moments.
  void Rescale(const GainScale& s) {
    if (s.authority) {
      saturate = true;
      tau1_max = s.tau1_max;
      tau23_max = s.tau23_max;
    } else {
      tau1_max = s.Force(tau1_max);
      tau23_max *= std::min(s.pitch, s.yaw);
    }
  }

  void VisitFields(FieldVisitor& v) {
    v.Flag("saturate", &saturate, "clip tau_1 to tau1_max and tau_2, tau_3 to tau23_max");
    v.Field("tau1_max", &tau1_max, Positive(), "N", "surge force limit (with saturate)");
    v.Field("tau23_max", &tau23_max, Positive(), "N m", "pitch and yaw moment limit (with saturate)");
  }
};

/// A controller's internal signals as one list: a controller that has signals lists them once, in a
/// `template <class V> void VisitSignals(V& v) const` member, as v("trigger", scalar),
/// v("y1", vector) (logged as y1_1 .. y1_n) or v("th11", {"m11", ...}, vector) (th11_m11 ...);
/// its signal_names() and GetSignals() are SignalNamesOf(*this) and WriteSignals(*this, out), so
/// a signal cannot be named but not written, or written in another order.
namespace signals {
class Names {
 public:
  void operator()(const char* name, double) { names.emplace_back(name); }
  template <int N>
  void operator()(const char* stem, const Eigen::Matrix<double, N, 1>&) {
    for (int i = 0; i < N; ++i) names.push_back(std::string(stem) + "_" + std::to_string(i + 1));
  }
  template <int N>
  void operator()(const char* stem, std::initializer_list<const char*> parts, const Eigen::Matrix<double, N, 1>&) {
    assert(parts.size() == static_cast<std::size_t>(N) && "one name per component");
    for (const char* p : parts) names.push_back(std::string(stem) + "_" + p);
  }
  std::vector<std::string> names;
};
class Writer {
 public:
  explicit Writer(double* out) : out_(out) {}
  void operator()(const char*, double x) { *out_++ = x; }
  template <int N>
  void operator()(const char*, const Eigen::Matrix<double, N, 1>& v) {
    for (int i = 0; i < N; ++i) *out_++ = v[i];
  }
  template <int N>
  void operator()(const char*, std::initializer_list<const char*>, const Eigen::Matrix<double, N, 1>& v) {
    for (int i = 0; i < N; ++i) *out_++ = v[i];
  }

 private:
  double* out_;
};
}  // namespace signals

/// The names C::VisitSignals lists, in order.
template <class C>
std::vector<std::string> SignalNamesOf(const C& controller) {
  signals::Names n;
  controller.VisitSignals(n);
  return n.names;
}
/// CAUTION: hot loop (allocation-free). Writes the values C::VisitSignals lists, in order, to `out`.
template <class C>
void WriteSignals(const C& controller, double* out) {
  signals::Writer w(out);
  controller.VisitSignals(w);
}

/// A discrete-time controller running at a fixed period with a zero-order hold on its output.
/// Compute() is called once per control period, at t = 0, period, 2 period, ...; it may update
/// internal state (envelopes, integrators, estimates) and must not allocate. Internal signals
/// are exposed for logging through signal_names() / GetSignals().
class Controller {
 public:
  explicit Controller(double period) : period_(period) {}
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Short identifier, e.g. "los_pid".
  virtual std::string name() const = 0;
  /// Returns the controller to its freshly constructed state (the next Compute is a first call).
  virtual void Reset() = 0;
  /// CAUTION: hot loop. Control input for the period starting at t.
  virtual void Compute(double t, const Measurement& m, const Reference& ref, Input* tau) = 0;
  /// Names of the internal signals, in the order GetSignals() writes them (stable per instance).
  virtual const std::vector<std::string>& signal_names() const;
  /// Writes signal_names().size() values describing the last Compute() into `out`.
  virtual void GetSignals(double* out) const;

  double period() const { return period_; }

 private:
  double period_;
};

}  // namespace auv
