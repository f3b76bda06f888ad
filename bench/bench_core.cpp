// Benchmarks of the hot path: dynamics, RK4 step, one control step per controller, whole runs.
// Setup stays outside the timed loops; outputs go through DoNotOptimize.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "auv/config_io.hpp"
#include "auv/integrator.hpp"
#include "auv/simulator.hpp"

namespace {

using namespace auv;

State CruiseState() {
  State x;
  x << 10.0, -4.0, 30.0, -0.05, 0.8, 1.5, 0.05, -0.02, 0.01, 0.03;
  return x;
}

void BM_VehicleDerivatives(benchmark::State& state) {
  const Scenario sc = LoadScenario("table2");
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  const State x = CruiseState();
  const Input tau(350.0, 10.0, -5.0);
  State xdot;
  double t = 0.0;
  for (auto _ : state) {
    plant.CalcDerivatives(t, x, tau, &xdot);
    benchmark::DoNotOptimize(xdot);
    t += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VehicleDerivatives);

void BM_Rk4Step(benchmark::State& state) {
  const Scenario sc = LoadScenario("table2");
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  Rk4Integrator rk4;
  const State x0 = CruiseState();
  State x = x0;
  const Input tau(350.0, 10.0, -5.0);
  long k = 0;
  for (auto _ : state) {
    rk4.Step(plant, static_cast<double>(k) * 0.01, 0.01, tau, &x);
    benchmark::DoNotOptimize(x);
    if (++k == 100000) {  // keep the state in the cruise regime
      x = x0;
      k = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rk4Step);

// one Compute() on measurements recorded along a real closed-loop run
void BM_ControllerStep(benchmark::State& state, const std::string& name) {
  Scenario sc = LoadScenario("table2");
  sc.sim.duration = 600.0;
  sc.metrics.e_l_window = Eigen::Vector2d(500.0, 600.0);
  ControllerInstance ci = MakeController(name, "", sc);
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current));
  const Trajectory traj(sc.trajectory);
  SimOptions opt;
  opt.record_log = true;
  const RolloutResult run = Simulate(plant, ci.controller.get(), traj, sc.sim, sc.initial.ToState(), sc.metrics, opt);
  // replay the logged states through a fresh controller
  const std::size_t rows = run.log.rows();
  std::vector<Measurement> meas(rows);
  std::vector<Reference> refs(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    State x, xdot;
    for (int j = 0; j < 10; ++j) x[j] = run.log.at(i, 1 + j);
    plant.CalcDerivatives(run.log.at(i, 0), x, Input::Zero(), &xdot);
    meas[i] = Measure(x, xdot);
    traj.Evaluate(run.log.at(i, 0), &refs[i]);
  }
  ci.controller->Reset();
  Input tau;
  std::size_t i = 0;
  for (auto _ : state) {
    ci.controller->Compute(static_cast<double>(i) * sc.sim.control_period, meas[i], refs[i], &tau);
    benchmark::DoNotOptimize(tau);
    if (++i == rows) {
      state.PauseTiming();
      i = 0;
      ci.controller->Reset();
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

const bool kRegistered = [] {
  for (const std::string& name : ControllerNames()) {
    benchmark::RegisterBenchmark(("BM_ControllerStep/" + name).c_str(), BM_ControllerStep, name);
    for (const char* scenario : {"table1", "table2"}) {
      benchmark::RegisterBenchmark(("BM_FullRollout/" + name + "/" + scenario).c_str(), BM_FullRollout, name,
                                   std::string(scenario))
          ->Unit(benchmark::kMillisecond);
    }
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
