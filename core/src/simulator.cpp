#include "auv/simulator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "auv/angles.hpp"
#include "auv/scenario.hpp"
#include "auv/sensors.hpp"

namespace auv {

// the log row copies the state, the input and the reference position as blocks
static_assert(kLog_r == kLog_x + 9 && kLog_tau3 == kLog_tau1 + 2 && kLog_z_d == kLog_x_d + 2,
              "log.hpp: the state, input and reference columns are contiguous, in State order");

void SimConfig::Validate() const {
  SimConfig copy = *this;
  CheckFieldRules(copy, "sim");
  if (duration < control_period) {
    throw ConfigError(
        "", "/duration", FormatNumber(duration), "must be >= control_period = " + FormatNumber(control_period), "sim");
  }
  const double n = duration / control_period;
  if (!(n <= 1e9)) {
    throw ConfigError("",
                      "/duration",
                      FormatNumber(duration),
                      "exceeds the limit of a run, 1e9 control periods of " + FormatNumber(control_period) + " s",
                      "sim");
  }
  if (std::abs(n - std::round(n)) > 1e-6 * n) {
    throw ConfigError("",
                      "/duration",
                      FormatNumber(duration),
                      "must be a whole number of control periods (" + FormatNumber(control_period) + " s)",
                      "sim");
  }
}

State InitialState::ToState() const {
  State x;
  x << position, DegToRad(theta_deg), DegToRad(psi_deg), u, v, w, q, r;
  return x;
}

const char* OutcomeName(Outcome o) { return kOutcomeNames[static_cast<std::size_t>(o)]; }

bool ParseOutcome(const std::string& name, Outcome* o) {
  for (std::size_t i = 0; i < kOutcomeNames.size(); ++i) {
    if (name == kOutcomeNames[i]) {
      *o = static_cast<Outcome>(i);
      return true;
    }
  }
  return false;
}

std::vector<std::string> PlantLogColumns(const Plant& plant, const SensorParams& sensors) {
  std::vector<std::string> c;
  if (plant.actuators().enabled) c = {"tau_cmd1", "tau_cmd2", "tau_cmd3", "thrust", "delta_s", "delta_r"};
  if (sensors.enabled) {
    for (const char* n : {"meas_x", "meas_y", "meas_z", "meas_theta", "meas_psi", "meas_u", "meas_q", "meas_r"}) {
      c.push_back(n);
    }
  }
  return c;
}

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// what a run flies, apart from the plant and the controller
struct Run {
  const Trajectory& trajectory;
  const SimConfig& config;
  const State& x0;
  const MetricsConfig& metrics;
  const SensorParams& sensors;
};

// the loop's mutable data (MuJoCo's mjData): the true state and what each stage made of it at t_k
struct LoopData {
  State x;
  PlantDrift drift;               // f(t, x) without the input: the sensors' ground velocity, then RK4's k1
  Reference ref;                  // eta_1d and its derivatives at t_k
  const Measurement* m{nullptr};  // what the controller read at t_k (set before it computes)
  Input tau{Input::Zero()};       // tau_k, the controller's command
  Input applied{Input::Zero()};   // X, M, N applied at t_k (the command, without actuators)
};

// the actuators, a stage of the plant: the command tau_k becomes the force over [t_k, t_k+1].
// Off, the do-nothing form: the command is applied as it is, held over the period.
class ActuatorStage {
 public:
  explicit ActuatorStage(const ActuatorParams& params) : enabled_(params.enabled), actuators_(params) {}

  void Reset() { actuators_.Reset(); }

  // CAUTION: hot loop. takes the command at t_k (u_measured: the surge speed the controller read;
  // u: the true one); *applied = X, M, N at t_k
  void Command(const Input& tau, double u_measured, double u, double period, Input* applied) {
    if (!enabled_) {
      *applied = tau;
      return;
    }
    actuators_.Command(tau, u_measured, period);
    f0_ = actuators_.ForceAt(0.0, u);
    *applied = Input(f0_[kForceX], f0_[kMomentM], f0_[kMomentN]);
  }

  // whether each actuator saturated on the last command (never, when off)
  void AddSaturation(MetricsAccumulator* acc) const {
    if (enabled_) {
      acc->AddSaturation(
          actuators_.thrust_saturated(), actuators_.pitch_fin_saturated(), actuators_.yaw_fin_saturated());
    } else {
      acc->AddSaturation(false, false, false);
    }
  }

  // CAUTION: hot loop. x(t_k) -> x(t_k+1) under the last command; `drift` is f at (t_k, x)
  void Integrate(const Plant& plant,
                 double t,
                 double period,
                 int substeps,
                 const Input& tau,
                 Rk4Integrator* integrator,
                 State* x,
                 const PlantDrift* drift) {
    if (!enabled_) {
      integrator->Advance(plant, t, period, substeps, tau, x, drift);
      return;
    }
    // the period's start is x itself: the force applied there is f0
    integrator->AdvanceWith(
        plant,
        t,
        period,
        substeps,
        [this](double s, double u) { return s <= 0.0 ? f0_ : actuators_.ForceAt(s, u); },
        x,
        drift);
    actuators_.Advance();
  }

  // log columns: the command tau_cmd1..3 (NaN when not computed), thrust, delta_s, delta_r; none when off
  double* Write(const Input& tau, bool computed, double* c) const {
    if (!enabled_) return c;
    for (int i = 0; i < 3; ++i) *c++ = computed ? tau[i] : kNan;
    *c++ = actuators_.thrust();
    *c++ = actuators_.delta_s();
    *c++ = actuators_.delta_r();
    return c;
  }

 private:
  bool enabled_;
  Actuators actuators_;
  BodyForce f0_{BodyForce::Zero()};  // the force at the start of the period
};

// the sensors, a stage of the loop: the true state becomes what the controller reads. Off, the
// do-nothing form: the perfect measurement of the true state.
class SensorStage {
 public:
  SensorStage(const SensorParams& params, double period) : enabled_(params.enabled), sensors_(params, period) {}

  void Reset() { sensors_.Reset(); }

  // CAUTION: hot loop. the measurement at t_k from x and the plant's drift at it (valid until the
  // next Read)
  const Measurement& Read(const State& x, const PlantDrift& drift) {
    if (enabled_) return sensors_.Read(x, drift);
    perfect_ = Measure(x, drift);
    return perfect_;
  }

  // log columns meas_x .. meas_r (NaN when not computed, and then m is not read); none when off
  double* Write(const Measurement* m, bool computed, double* c) const {
    if (!enabled_) return c;
    if (!computed) return std::fill_n(c, 8, kNan);
    for (double v : {m->eta1.x(), m->eta1.y(), m->eta1.z(), m->theta(), m->psi(), m->u, m->q, m->r}) *c++ = v;
    return c;
  }

 private:
  bool enabled_;
  Sensors sensors_;
  Measurement perfect_;
};

// the log: one row per recorded sample, the fixed columns (log.hpp), the plant's, then the
// controller's signals; the row is allocated once, before the loop
class LogStage {
 public:
  LogStage(LogSink* sink, const Plant& plant, const SensorParams& sensors, const Controller& controller, long n_rows)
      : sink_(sink) {
    const std::vector<std::string>& signals = controller.signal_names();
    const std::vector<std::string> plant_columns = PlantLogColumns(plant, sensors);
    first_signal_ = kLogFixedColumns + plant_columns.size();
    has_signals_ = !signals.empty();
    row_.resize(first_signal_ + signals.size());
    if (sink_) {
      std::vector<std::string> columns = FixedLogColumns();
      columns.insert(columns.end(), plant_columns.begin(), plant_columns.end());
      columns.insert(columns.end(), signals.begin(), signals.end());
      sink_->Begin(columns, static_cast<std::size_t>(n_rows));
    }
  }

  bool on() const { return sink_ != nullptr; }

  // CAUTION: hot loop. the row at t; the controller's columns only when it computed this step
  void Record(double t,
              const LoopData& d,
              double err,
              bool computed,
              const ActuatorStage& actuators,
              const SensorStage& sensors,
              const Controller& controller) {
    row_[kLog_t] = t;
    for (int i = 0; i < kStateSize; ++i) row_[kLog_x + i] = d.x[i];
    for (int i = 0; i < 3; ++i) row_[kLog_tau1 + i] = d.applied[i];
    for (int i = 0; i < 3; ++i) row_[kLog_x_d + i] = d.ref.position[i];
    row_[kLog_err_norm] = err;
    double* c = row_.data() + kLogFixedColumns;
    c = actuators.Write(d.tau, computed, c);
    sensors.Write(d.m, computed, c);
    if (computed && has_signals_) controller.GetSignals(row_.data() + first_signal_);
    if (!computed) std::fill(row_.begin() + static_cast<long>(first_signal_), row_.end(), kNan);
    sink_->Row(row_.data());
  }

 private:
  LogSink* sink_;
  std::size_t first_signal_{0};
  bool has_signals_{false};
  std::vector<double> row_;
};

// a divergence is the last sample: its time is t_end (the metrics cover the samples before it,
// which had a state and an input)
void Diverge(long k, double t, Outcome outcome, std::string message, RolloutResult* result) {
  result->outcome = outcome;
  result->message = std::move(message);
  result->t_end = t;
  result->steps = k;
}

RolloutResult RunLoop(const Plant& plant, Controller* controller, const Run& run, const SimOptions& options) {
  assert(controller != nullptr);
  const SimConfig& config = run.config;
  config.Validate();
  const double dt = config.control_period;
  if (std::abs(controller->period() - dt) > 1e-12) {
    throw std::invalid_argument("Simulate: controller period " + FormatNumber(controller->period()) +
                                " s differs from control_period " + FormatNumber(dt) + " s");
  }
  if (options.log_every < 1) throw std::invalid_argument("Simulate: log_every must be >= 1");
  const long n_steps = std::lround(config.duration / dt);
  const double max_pitch = DegToRad(config.max_pitch_deg);
  ActuatorStage actuators(plant.actuators());
  SensorStage sensors(run.sensors, dt);

  RolloutResult result;
  MetricsAccumulator acc(run.metrics, run.trajectory.legs(), dt);
  LogStage log(options.log, plant, run.sensors, *controller, n_steps / options.log_every + 2);

  controller->Reset();
  actuators.Reset();
  sensors.Reset();
  Rk4Integrator integrator;
  LoopData d;
  d.x = run.x0;
  const long progress_every = std::max(1L, n_steps / 20);

  // CAUTION: hot loop
  for (long k = 0; k <= n_steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (!d.x.allFinite()) {
      d.tau.setConstant(kNan);
      d.applied.setConstant(kNan);
      d.ref.position.setConstant(kNan);
      Diverge(k, t, Outcome::kNonFiniteState, "state became non-finite at t = " + FormatNumber(t) + " s", &result);
      if (log.on()) log.Record(t, d, kNan, false, actuators, sensors, *controller);
      break;
    }
    // reference: eta_1d(t_k)
    run.trajectory.Evaluate(t, &d.ref);
    if (std::abs(d.x[kTheta]) > max_pitch) {
      d.tau.setConstant(kNan);
      d.applied.setConstant(kNan);
      Diverge(k,
              t,
              Outcome::kPitchLimit,
              "|theta| = " + FormatNumber(RadToDeg(std::abs(d.x[kTheta]))) + " deg exceeded " +
                  FormatNumber(config.max_pitch_deg) + " deg at t = " + FormatNumber(t) + " s",
              &result);
      if (log.on()) {
        log.Record(t, d, (d.x.segment<3>(kX) - d.ref.position).norm(), false, actuators, sensors, *controller);
      }
      break;
    }
    // measure: m_k from x(t_k)
    plant.CalcDrift(t, d.x, &d.drift);
    d.m = &sensors.Read(d.x, d.drift);
    // control: tau_k = controller(t_k, m_k, ref_k)
    controller->Compute(t, *d.m, d.ref, &d.tau);
    const double err = (d.x.segment<3>(kX) - d.ref.position).norm();
    if (!d.tau.allFinite()) {
      d.applied = d.tau;
      Diverge(k,
              t,
              Outcome::kNonFiniteInput,
              "controller output became non-finite at t = " + FormatNumber(t) + " s",
              &result);
      if (log.on()) log.Record(t, d, err, true, actuators, sensors, *controller);
      break;
    }
    // actuate: the command becomes the applied input
    actuators.Command(d.tau, d.m->u, d.x[kU], dt, &d.applied);
    // record: the sample's metrics and its log row
    actuators.AddSaturation(&acc);
    acc.Add(MetricSample{t, d.x.segment<3>(kX) - d.ref.position, d.ref.heading, d.x[kU], d.applied});
    result.t_end = t;
    result.steps = k;
    const bool logged = k % options.log_every == 0 || k == n_steps;
    if (log.on() && logged) log.Record(t, d, err, true, actuators, sensors, *controller);
    if (err > config.max_error) {
      result.outcome = Outcome::kErrorBound;
      result.message = "position error " + FormatNumber(err) + " m exceeded " + FormatNumber(config.max_error) +
                       " m at t = " + FormatNumber(t) + " s";
      if (log.on() && !logged) log.Record(t, d, err, true, actuators, sensors, *controller);
      break;
    }
    if (k == n_steps) break;
    if (options.progress && k % progress_every == 0)
      options.progress(static_cast<double>(k) / static_cast<double>(n_steps));
    // integrate: x(t_k+1) from x(t_k) with the input held over [t_k, t_k+1]
    actuators.Integrate(plant, t, dt, config.substeps, d.tau, &integrator, &d.x, &d.drift);
  }
  if (options.progress) options.progress(1.0);
  result.metrics = acc.Result();
  result.legs = acc.LegResults();
  return result;
}

}  // namespace

RolloutResult Simulate(const Plant& plant,
                       Controller* controller,
                       const Trajectory& trajectory,
                       const SimConfig& config,
                       const State& x0,
                       const MetricsConfig& metrics_config,
                       const SimOptions& options,
                       const SensorParams& sensor_params) {
  return RunLoop(plant, controller, Run{trajectory, config, x0, metrics_config, sensor_params}, options);
}

RolloutResult Simulate(const Scenario& scenario, Controller* controller, const SimOptions& options) {
  const Plant plant(VehicleModel(scenario.vehicle), Current(scenario.current), scenario.actuators);
  const Trajectory trajectory(scenario.trajectory);
  return Simulate(plant,
                  controller,
                  trajectory,
                  scenario.sim,
                  scenario.initial.ToState(),
                  scenario.metrics,
                  options,
                  scenario.sensors);
}

}  // namespace auv
