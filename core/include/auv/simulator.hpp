#pragma once
/// @file simulator.hpp
/// The closed loop: the only place where plant, integrator, controller and reference meet.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "auv/controller.hpp"
#include "auv/fields.hpp"
#include "auv/integrator.hpp"
#include "auv/log.hpp"
#include "auv/metrics.hpp"
#include "auv/plant.hpp"
#include "auv/sensors.hpp"
#include "auv/trajectory.hpp"

namespace auv {

/// Run settings: horizon, control period, plant substeps and divergence bounds.
struct SimConfig {
  double duration{2200.0};      // s, simulated time
  double control_period{0.01};  // s, controller period t_1 (zero-order hold)
  int substeps{1};              // RK4 steps of the plant per control period
  double max_error{1000.0};     // m, position-error norm beyond which the run is declared diverged
  double max_pitch_deg{80.0};   // deg, |theta| beyond which the run stops (psi_dot = r / cos(theta))

  /// Throws ConfigError unless the horizon holds at least one period.
  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Field("duration", &duration, Positive(), "s", "simulated time", Presence::kRequired);
    v.Field("control_period", &control_period, Positive(), "s", "controller period t_1 (zero-order hold)");
    v.Field("substeps", &substeps, Closed(1, 1000), "-", "RK4 plant steps per control period");
    v.Field("max_error", &max_error, Positive(), "m", "divergence bound on |eta_1 - eta_1d|");
    v.Field("max_pitch_deg", &max_pitch_deg, Open(0.0, 90.0), "deg", "divergence bound on |theta|");
  }
};

/// Initial plant state (SPEC D defaults: eta_1 = [-10, -10, 0] m, u = 1 m/s, the rest 0).
struct InitialState {
  Eigen::Vector3d position{-10.0, -10.0, 0.0};  // m, NED
  double theta_deg{0.0};                        // deg, pitch
  double psi_deg{0.0};                          // deg, yaw
  double u{1.0};                                // m/s, water-relative surge
  double v{0.0};                                // m/s, water-relative sway
  double w{0.0};                                // m/s, water-relative heave
  double q{0.0};                                // rad/s, pitch rate
  double r{0.0};                                // rad/s, yaw rate

  State ToState() const;

  void VisitFields(FieldVisitor& vis) {
    vis.Field("position", &position, AnyFinite(), "m", "eta_1(0), NED");
    vis.Field("theta_deg", &theta_deg, Open(-90.0, 90.0), "deg", "pitch theta(0)");
    vis.Field("psi_deg", &psi_deg, AnyFinite(), "deg", "yaw psi(0)");
    vis.Field("u", &u, AnyFinite(), "m/s", "surge u(0), water-relative");
    vis.Field("v", &v, AnyFinite(), "m/s", "sway v(0), water-relative");
    vis.Field("w", &w, AnyFinite(), "m/s", "heave w(0), water-relative");
    vis.Field("q", &q, AnyFinite(), "rad/s", "pitch rate q(0)");
    vis.Field("r", &r, AnyFinite(), "rad/s", "yaw rate r(0)");
  }
};

/// How a run ended. Anything but kCompleted is a divergence, reported as data.
enum class Outcome { kCompleted, kNonFiniteState, kNonFiniteInput, kPitchLimit, kErrorBound };
/// The outcomes' names in files and reports, in enum order (the one list: readers, writers and
/// the schema take them from here).
constexpr std::array<const char*, 5> kOutcomeNames{"completed",
                                                   "diverged_non_finite_state",
                                                   "diverged_non_finite_input",
                                                   "diverged_pitch_limit",
                                                   "diverged_error_bound"};
const char* OutcomeName(Outcome o);
/// The outcome of that name; false when there is none.
bool ParseOutcome(const std::string& name, Outcome* o);

struct SimOptions {
  LogSink* log{nullptr};  // receives the log rows (e.g. a Log in memory, or a CSV file as it grows)
  int log_every{1};       // one row every `log_every` control steps (the last row always)
  /// Called about every 5 % of the run with the fraction done (outside the hot path); may be empty.
  std::function<void(double)> progress;
};

struct RolloutResult {
  Outcome outcome{Outcome::kCompleted};
  std::string message;           // human-readable reason for a divergence
  double t_end{0};               // s, time of the last sample
  long steps{0};                 // control steps taken
  Metrics metrics;               // over the samples taken (also after a divergence)
  std::vector<LegMetrics> legs;  // the track metrics of each leg of the trajectory
  bool diverged() const { return outcome != Outcome::kCompleted; }
};

/// Runs the closed loop from x0 for config.duration: at every control step t_k = k t_1,
/// measure, evaluate the reference, compute tau_k, record the sample, then integrate the plant
/// over [t_k, t_{k+1}] with tau_k held. Samples k = 0..N, N = duration / t_1; the controller's period
/// must equal config.control_period. Stops early, as an outcome, on a non-finite state or input,
/// |theta| > max_pitch_deg, or |e| > max_error.
RolloutResult Simulate(const Plant& plant,
                       Controller* controller,
                       const Trajectory& trajectory,
                       const SimConfig& config,
                       const State& x0,
                       const MetricsConfig& metrics,
                       const SimOptions& options = {},
                       const SensorParams& sensors = {});

/// The log columns a run adds after the fixed ones, before the controller's signals: with
/// actuators the commanded input (tau_cmd1..3) and the actuator states (thrust, delta_s, delta_r),
/// with sensors what the controller measured (meas_x .. meas_r).
std::vector<std::string> PlantLogColumns(const Plant& plant, const SensorParams& sensors);

struct Scenario;
/// Runs `controller` on `scenario`: its vehicle and current as the plant, its trajectory, run
/// settings, initial state and metric windows (the controller must have been built for it).
RolloutResult Simulate(const Scenario& scenario, Controller* controller, const SimOptions& options = {});

}  // namespace auv
