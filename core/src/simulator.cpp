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

RolloutResult Simulate(const Plant& plant,
                       Controller* controller,
                       const Trajectory& trajectory,
                       const SimConfig& config,
                       const State& x0,
                       const MetricsConfig& metrics_config,
                       const SimOptions& options,
                       const SensorParams& sensor_params) {
  assert(controller != nullptr);
  config.Validate();
  const double dt = config.control_period;
  if (std::abs(controller->period() - dt) > 1e-12) {
    throw std::invalid_argument("Simulate: controller period " + FormatNumber(controller->period()) +
                                " s differs from control_period " + FormatNumber(dt) + " s");
  }
  if (options.log_every < 1) throw std::invalid_argument("Simulate: log_every must be >= 1");
  const long n_steps = std::lround(config.duration / dt);
  const double max_pitch = DegToRad(config.max_pitch_deg);
  const bool actuated = plant.actuators().enabled;
  const bool sensed = sensor_params.enabled;
  Actuators actuators(plant.actuators());
  Sensors sensors(sensor_params, dt);

  RolloutResult result;
  MetricsAccumulator acc(metrics_config, trajectory.legs(), dt);
  const std::vector<std::string>& signals = controller->signal_names();
  const std::vector<std::string> plant_columns = PlantLogColumns(plant, sensor_params);
  const std::size_t n_plant = plant_columns.size();
  const std::size_t first_signal = kLogFixedColumns + n_plant;
  // one log row: the fixed columns (log.hpp), the plant's, then the controller's signals
  std::vector<double> row(first_signal + signals.size());
  if (options.log) {
    std::vector<std::string> columns = FixedLogColumns();
    columns.insert(columns.end(), plant_columns.begin(), plant_columns.end());
    columns.insert(columns.end(), signals.begin(), signals.end());
    options.log->Begin(columns, static_cast<std::size_t>(n_steps / options.log_every + 2));
  }

  controller->Reset();
  actuators.Reset();
  sensors.Reset();
  Rk4Integrator integrator;
  PlantDrift drift;  // f(t, x) without the input: the sensors' ground velocity, then the first RK4 stage
  State x = x0;
  Reference ref;
  Input tau = Input::Zero();      // the controller's command
  Input applied = Input::Zero();  // X, M, N applied at t (the command without actuators)
  BodyForce f0 = BodyForce::Zero();  // the actuators' force at the start of the period
  Measurement unsensed;  // the perfect measurement, when the sensors are off
  const Measurement* m = &unsensed;  // what the controller reads this step (the sensors' own slot when on)
  const long progress_every = std::max(1L, n_steps / 20);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  // one log row at t; the controller's signals only when it computed this step
  auto record = [&](double t, double err, bool computed) {
    row[kLog_t] = t;
    for (int i = 0; i < kStateSize; ++i) row[kLog_x + i] = x[i];
    for (int i = 0; i < 3; ++i) row[kLog_tau1 + i] = applied[i];
    for (int i = 0; i < 3; ++i) row[kLog_x_d + i] = ref.position[i];
    row[kLog_err_norm] = err;
    std::size_t c = kLogFixedColumns;
    if (actuated) {
      for (int i = 0; i < 3; ++i) row[c++] = computed ? tau[i] : nan;
      row[c++] = actuators.thrust();
      row[c++] = actuators.delta_s();
      row[c++] = actuators.delta_r();
    }
    if (sensed) {
      for (double v : {m->eta1.x(), m->eta1.y(), m->eta1.z(), m->theta(), m->psi(), m->u, m->q, m->r}) {
        row[c++] = computed ? v : nan;
      }
    }
    if (computed && !signals.empty()) controller->GetSignals(row.data() + first_signal);
    if (!computed) std::fill(row.begin() + static_cast<long>(first_signal), row.end(), nan);
    options.log->Row(row.data());
  };
  // a divergence is the last sample: its time is t_end, its row ends the log (the metrics cover
  // the samples before it, which had a state and an input)
  auto diverge = [&](long k, double t, double err, bool computed, Outcome outcome, std::string message) {
    result.outcome = outcome;
    result.message = std::move(message);
    result.t_end = t;
    result.steps = k;
    if (options.log) record(t, err, computed);
  };

  // CAUTION: hot loop
  for (long k = 0; k <= n_steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (!x.allFinite()) {
      tau.setConstant(nan);
      applied.setConstant(nan);
      ref.position.setConstant(nan);
      diverge(k, t, nan, false, Outcome::kNonFiniteState, "state became non-finite at t = " + FormatNumber(t) + " s");
      break;
    }
    trajectory.Evaluate(t, &ref);
    if (std::abs(x[kTheta]) > max_pitch) {
      tau.setConstant(nan);
      applied.setConstant(nan);
      diverge(k,
              t,
              (x.segment<3>(kX) - ref.position).norm(),
              false,
              Outcome::kPitchLimit,
              "|theta| = " + FormatNumber(RadToDeg(std::abs(x[kTheta]))) + " deg exceeded " +
                  FormatNumber(config.max_pitch_deg) + " deg at t = " + FormatNumber(t) + " s");
      break;
    }
    plant.CalcDrift(t, x, &drift);
    if (sensed) {
      m = &sensors.Read(x, drift);
    } else {
      unsensed = Measure(x, drift);
    }
    controller->Compute(t, *m, ref, &tau);
    const double err = (x.segment<3>(kX) - ref.position).norm();
    if (!tau.allFinite()) {
      applied = tau;
      diverge(k,
              t,
              err,
              true,
              Outcome::kNonFiniteInput,
              "controller output became non-finite at t = " + FormatNumber(t) + " s");
      break;
    }
    if (actuated) {
      actuators.Command(tau, m->u, dt);
      f0 = actuators.ForceAt(0.0, x[kU]);
      applied = Input(f0[kForceX], f0[kMomentM], f0[kMomentN]);
      acc.AddSaturation(actuators.thrust_saturated(), actuators.pitch_fin_saturated(), actuators.yaw_fin_saturated());
    } else {
      applied = tau;
      acc.AddSaturation(false, false, false);
    }
    acc.Add(MetricSample{t, x.segment<3>(kX) - ref.position, ref.heading, x[kU], applied});
    result.t_end = t;
    result.steps = k;
    if (options.log && (k % options.log_every == 0 || k == n_steps)) record(t, err, true);
    if (err > config.max_error) {
      result.outcome = Outcome::kErrorBound;
      result.message = "position error " + FormatNumber(err) + " m exceeded " + FormatNumber(config.max_error) +
                       " m at t = " + FormatNumber(t) + " s";
      if (options.log && !(k % options.log_every == 0 || k == n_steps)) record(t, err, true);
      break;
    }
    if (k == n_steps) break;
    if (options.progress && k % progress_every == 0)
      options.progress(static_cast<double>(k) / static_cast<double>(n_steps));
    if (actuated) {
      integrator.AdvanceWith(
          plant,
          t,
          dt,
          config.substeps,
          // the period's start is x itself: the force applied there is f0
          [&actuators, &f0](double s, double u) { return s <= 0.0 ? f0 : actuators.ForceAt(s, u); },
          &x,
          &drift);
      actuators.Advance();
    } else {
      integrator.Advance(plant, t, dt, config.substeps, tau, &x, &drift);
    }
  }
  if (options.progress) options.progress(1.0);
  result.metrics = acc.Result();
  result.legs = acc.LegResults();
  return result;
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
