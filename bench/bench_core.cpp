// Benchmarks of the hot path: dynamics, RK4 step, one control step per controller, whole runs.
//
// The per-step benchmarks replay states, inputs, measurements and references recorded along a real
// closed-loop table2 run (GAPPC for the plant; each controller's own run for its Compute()), so
// they see the same branches and magnitudes as a rollout. Setup and a warm-up pass stay outside the
// timed loops; outputs go through DoNotOptimize; items are control steps (or model evaluations).

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "auv/config_io.hpp"
#include "auv/integrator.hpp"
#include "auv/sensors.hpp"
#include "auv/simulator.hpp"

namespace {

using namespace auv;

constexpr double kRecordDuration = 600.0;  // s of table2 recorded: spiral descent and turns

// one closed-loop run of `controller` on table2, logged at every control step
struct Recording {
  Scenario scenario;
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> tau;
  std::vector<Measurement> meas;
  std::vector<Reference> refs;
};

const Recording& RecordTable2(const std::string& controller) {
  static std::map<std::string, std::unique_ptr<Recording>> cache;
  auto& slot = cache[controller];
  if (slot) return *slot;
  slot = std::make_unique<Recording>();
  Recording& rec = *slot;
  rec.scenario = LoadScenario("table2");
  rec.scenario.sim.duration = kRecordDuration;
  rec.scenario.metrics.e_l_window = Eigen::Vector2d(kRecordDuration - 100.0, kRecordDuration);
  const Scenario& sc = rec.scenario;
  ControllerInstance ci = MakeController(controller, "", sc);
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  const Trajectory traj(sc.trajectory);
  Log log;
  SimOptions opt;
  opt.log = &log;
  Simulate(sc, ci.controller.get(), opt);
  for (std::size_t i = 0; i < log.rows(); ++i) {
    State x, xdot;
    for (int j = 0; j < kStateSize; ++j) x[j] = log.at(i, kLog_x + j);
    const Input tau(log.at(i, kLog_tau1), log.at(i, kLog_tau2), log.at(i, kLog_tau3));
    const double t = log.at(i, kLog_t);
    plant.CalcDerivatives(t, x, tau, &xdot);
    Reference ref;
    traj.Evaluate(t, &ref);
    rec.t.push_back(t);
    rec.x.push_back(x);
    rec.tau.push_back(tau);
    rec.meas.push_back(Measure(x, xdot));
    rec.refs.push_back(ref);
  }
  return rec;
}

// x_dot = f(t, x, tau) on the recorded states and inputs, cyclically
void BM_VehicleDerivatives(benchmark::State& state) {
  const Recording& rec = RecordTable2("gappc");
  const Scenario& sc = rec.scenario;
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  const std::size_t n = rec.x.size();
  State xdot;
  for (std::size_t i = 0; i < n; ++i) plant.CalcDerivatives(rec.t[i], rec.x[i], rec.tau[i], &xdot);  // warm-up
  std::size_t i = 0;
  for (auto _ : state) {
    plant.CalcDerivatives(rec.t[i], rec.x[i], rec.tau[i], &xdot);
    benchmark::DoNotOptimize(xdot);
    if (++i == n) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VehicleDerivatives);

// one RK4 step of h = 0.01 s from each recorded state under its recorded input
void BM_Rk4Step(benchmark::State& state) {
  const Recording& rec = RecordTable2("gappc");
  const Scenario& sc = rec.scenario;
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  Rk4Integrator rk4;
  const std::size_t n = rec.x.size();
  const double h = sc.sim.control_period;
  State x;
  for (std::size_t i = 0; i < n; ++i) {  // warm-up
    x = rec.x[i];
    rk4.Step(plant, rec.t[i], h, rec.tau[i], &x);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    x = rec.x[i];
    rk4.Step(plant, rec.t[i], h, rec.tau[i], &x);
    benchmark::DoNotOptimize(x);
    if (++i == n) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rk4Step);

// one Compute() on the measurements and references recorded along the controller's own table2
// run, in order, from a reset controller (its internal state evolves as in the run)
void BM_ControllerStep(benchmark::State& state, const std::string& name) {
  const Recording& rec = RecordTable2(name);
  ControllerInstance ci = MakeController(name, "", rec.scenario);
  Controller* c = ci.controller.get();
  const std::size_t n = rec.meas.size();
  Input tau;
  for (std::size_t i = 0; i < n; ++i) c->Compute(rec.t[i], rec.meas[i], rec.refs[i], &tau);  // warm-up
  c->Reset();
  std::size_t i = 0;
  for (auto _ : state) {
    c->Compute(rec.t[i], rec.meas[i], rec.refs[i], &tau);
    benchmark::DoNotOptimize(tau);
    if (++i == n) {  // a new batch replays the run from the start
      state.PauseTiming();
      i = 0;
      c->Reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// the whole 2200 s paper scenario (220,000 control steps), metrics only, single-threaded
void BM_FullRollout(benchmark::State& state, const std::string& name, const std::string& scenario) {
  const Scenario sc = LoadScenario(scenario);
  ControllerInstance ci = MakeController(name, "", sc);
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  const Trajectory traj(sc.trajectory);
  for (auto _ : state) {
    const RolloutResult r = Simulate(plant, ci.controller.get(), traj, sc.sim, sc.initial.ToState(), sc.metrics);
    benchmark::DoNotOptimize(r.metrics.E_2);
  }
  state.SetItemsProcessed(state.iterations() * std::lround(sc.sim.duration / sc.sim.control_period));
}

// a "controller" that replays the inputs recorded along a closed-loop run, one per control step
class RecordedInputs final : public Controller {
 public:
  RecordedInputs(std::vector<Input> inputs, double period) : Controller(period), inputs_(std::move(inputs)) {}
  std::string name() const override { return "recorded_inputs"; }
  void Reset() override { k_ = 0; }
  void Compute(double, const Measurement&, const Reference&, Input* tau) override {
    *tau = inputs_[k_ < inputs_.size() ? k_ : inputs_.size() - 1];
    ++k_;
  }

 private:
  std::vector<Input> inputs_;
  std::size_t k_{0};
};

// the whole 2200 s scenario with the controller replaced by the inputs GAPPC produced on it: the
// plant, the sensors, the reference and the metrics without any control law. With the same plant
// and the same inputs the run retraces GAPPC's states; the difference to BM_FullRollout/gappc is
// the controller's share of a run.
void BM_RecordedInputsRollout(benchmark::State& state, const std::string& scenario) {
  const Scenario sc = LoadScenario(scenario);
  std::vector<Input> inputs;
  {
    ControllerInstance ci = MakeController("gappc", "", sc);
    Log log;
    SimOptions opt;
    opt.log = &log;
    Simulate(sc, ci.controller.get(), opt);
    for (std::size_t i = 0; i < log.rows(); ++i) {
      inputs.emplace_back(log.at(i, kLog_tau1), log.at(i, kLog_tau2), log.at(i, kLog_tau3));
    }
  }
  RecordedInputs replay(std::move(inputs), sc.sim.control_period);
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  const Trajectory traj(sc.trajectory);
  for (auto _ : state) {
    const RolloutResult r = Simulate(plant, &replay, traj, sc.sim, sc.initial.ToState(), sc.metrics);
    benchmark::DoNotOptimize(r.metrics.E_2);
  }
  state.SetItemsProcessed(state.iterations() * std::lround(sc.sim.duration / sc.sim.control_period));
}
BENCHMARK_CAPTURE(BM_RecordedInputsRollout, table2, std::string("table2"))->Unit(benchmark::kMillisecond);

// the REMUS 100 preset's helix (configs/scenarios/remus_helix.json): the extended model (lift,
// coupling, W != B), the thruster and fins in the plant and the noisy, delayed sensors in the loop,
// with the controller's rescaled gains (configs/gains/remus/). Items are control steps, so items per
// second compare with BM_FullRollout/NAME/table2's (the paper vehicle, perfect actuators and sensors).
void BM_RemusRollout(benchmark::State& state, const std::string& name) {
  const std::string root = AUV_SOURCE_DIR;
  const Scenario sc = LoadScenario(root + "/configs/scenarios/remus_helix.json");
  ControllerInstance ci = MakeController(name, root + "/configs/gains/remus/" + name + ".rescaled.json", sc);
  for (auto _ : state) {
    const RolloutResult r = Simulate(sc, ci.controller.get(), SimOptions{});
    benchmark::DoNotOptimize(r.metrics.E_2);
  }
  state.SetItemsProcessed(state.iterations() * std::lround(sc.sim.duration / sc.sim.control_period));
}

const bool kRegistered = [] {
  for (const std::string& name : ControllerNames()) {  // every controller of the registry
    benchmark::RegisterBenchmark(("BM_ControllerStep/" + name).c_str(), BM_ControllerStep, name);
    for (const char* scenario : {"table1", "table2"}) {
      benchmark::RegisterBenchmark(
          ("BM_FullRollout/" + name + "/" + scenario).c_str(), BM_FullRollout, name, std::string(scenario))
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("BM_FullRollout/" + name + "/remus_helix").c_str(), BM_RemusRollout, name)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
