// The closed loop: determinism, divergence as an outcome, log layout, allocation-free stepping.

#include "auv/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "alloc_counter.hpp"
#include "auv/angles.hpp"
#include "auv/config_io.hpp"
#include "auv/controller_registry.hpp"
#include "auv/gain_scaling.hpp"
#include "auv/los_pid.hpp"
#include "auv/prescribed_performance.hpp"
#include "auv/scenario.hpp"

namespace auv {
namespace {

// a controller that commands a constant input (for divergence tests)
class ConstantController final : public Controller {
 public:
  ConstantController(Input tau, double period) : Controller(period), tau_(tau) {}
  std::string name() const override { return "constant"; }
  void Reset() override {}
  void Compute(double, const Measurement&, const Reference&, Input* tau) override { *tau = tau_; }

 private:
  Input tau_;
};

struct Fixture {
  Scenario sc = LoadScenario("table2");
  Plant plant{VehicleModel(sc.vehicle), Current(sc.current)};
  Trajectory traj{sc.trajectory};
};

TEST(SimulateTest, SameScenarioTwiceIsBitIdentical) {
  Fixture f;
  f.sc.sim.duration = 300.0;
  f.sc.metrics.e_l_window = Eigen::Vector2d(200.0, 300.0);
  Log la, lb, lc;
  SimOptions opt;
  ControllerInstance a = MakeController("los_pid", "", f.sc);
  ControllerInstance b = MakeController("los_pid", "", f.sc);
  opt.log = &la;
  const RolloutResult ra =
      Simulate(f.plant, a.controller.get(), f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics, opt);
  opt.log = &lb;
  const RolloutResult rb =
      Simulate(f.plant, b.controller.get(), f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics, opt);
  // the same controller object reused after Reset() too
  opt.log = &lc;
  Simulate(f.plant, a.controller.get(), f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics, opt);
  ASSERT_EQ(la.data.size(), lb.data.size());
  EXPECT_EQ(std::memcmp(la.data.data(), lb.data.data(), la.data.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(la.data.data(), lc.data.data(), la.data.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&ra.metrics.E_2, &rb.metrics.E_2, sizeof(double)), 0);
}

TEST(SimulateTest, LogHasHeaderAndOneRowPerControlStep) {
  Fixture f;
  f.sc.sim.duration = 10.0;
  f.sc.metrics.e_l_window = Eigen::Vector2d(5.0, 10.0);
  f.sc.metrics.e_b_window = Eigen::Vector2d(0.0, 5.0);
  Log log;
  SimOptions opt;
  opt.log = &log;
  ControllerInstance c = MakeController("los_pid", "", f.sc);
  const RolloutResult r =
      Simulate(f.plant, c.controller.get(), f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics, opt);
  EXPECT_EQ(log.rows(), 1001u);  // t = 0, 0.01, ..., 10
  const std::vector<std::string> head{"t",
                                      "x",
                                      "y",
                                      "z",
                                      "theta",
                                      "psi",
                                      "u",
                                      "v",
                                      "w",
                                      "q",
                                      "r",
                                      "tau1",
                                      "tau2",
                                      "tau3",
                                      "x_d",
                                      "y_d",
                                      "z_d",
                                      "err_norm"};
  for (std::size_t i = 0; i < head.size(); ++i) EXPECT_EQ(log.columns[i], head[i]);
  EXPECT_EQ(log.columns.size(), head.size() + c.controller->signal_names().size());
  EXPECT_DOUBLE_EQ(log.at(1000, 0), 10.0);
  EXPECT_DOUBLE_EQ(log.at(0, log.column("err_norm")), 15.0);  // |[-10,-10,0] - [0,0,5]|
  EXPECT_EQ(r.metrics.samples, 1001);
}

TEST(SimulateTest, DivergenceIsReportedAsOutcomeNotCrash) {
  Fixture f;
  f.sc.sim.duration = 100.0;
  f.sc.metrics.e_l_window = Eigen::Vector2d(50.0, 100.0);
  f.sc.metrics.e_b_window = Eigen::Vector2d(0.0, 50.0);
  // a huge nose-up moment flips the vehicle past the pitch limit
  ConstantController flip(Input(0.0, 5000.0, 0.0), 0.01);
  const RolloutResult r = Simulate(f.plant, &flip, f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics);
  EXPECT_EQ(r.outcome, Outcome::kPitchLimit);
  EXPECT_TRUE(r.diverged());
  EXPECT_LT(r.t_end, 100.0);
  EXPECT_FALSE(r.message.empty());
  // a controller producing NaN stops the run at once
  ConstantController nan(Input(std::numeric_limits<double>::quiet_NaN(), 0, 0), 0.01);
  const RolloutResult rn = Simulate(f.plant, &nan, f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics);
  EXPECT_EQ(rn.outcome, Outcome::kNonFiniteInput);
  // drifting away from the reference beyond the bound
  f.sc.sim.max_error = 30.0;
  ConstantController idle(Input::Zero(), 0.01);
  const RolloutResult re = Simulate(f.plant, &idle, f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics);
  EXPECT_EQ(re.outcome, Outcome::kErrorBound);
  EXPECT_GT(re.metrics.max_error, 30.0);
}

// the time a divergence message names ("... at t = 12.34 s")
double MessageTime(const std::string& message) {
  const auto at = message.rfind("t = ");
  return at == std::string::npos ? -1.0 : std::stod(message.substr(at + 4));
}

TEST(SimulateTest, ADivergenceIsTheLastSampleOfTheLogAndItsTimeIsTEnd) {
  Fixture f;
  f.sc.sim.duration = 100.0;
  f.sc.metrics.e_l_window = Eigen::Vector2d(50.0, 100.0);
  f.sc.metrics.e_b_window = Eigen::Vector2d(0.0, 50.0);
  ConstantController flip(Input(0.0, 5000.0, 0.0), 0.01);
  ConstantController nan(Input(std::numeric_limits<double>::quiet_NaN(), 0, 0), 0.01);
  ConstantController idle(Input::Zero(), 0.01);
  struct Case {
    Controller* c;
    double max_error;
    Outcome outcome;
  };
  for (const Case& c : {Case{&flip, 1000.0, Outcome::kPitchLimit},
                        Case{&nan, 1000.0, Outcome::kNonFiniteInput},
                        Case{&idle, 30.0, Outcome::kErrorBound}}) {
    f.sc.sim.max_error = c.max_error;
    for (const int every : {1, 7}) {  // thinned logs end at the divergence too
      Log log;
      SimOptions opt;
      opt.log = &log;
      opt.log_every = every;
      const RolloutResult r = Simulate(f.plant, c.c, f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics, opt);
      ASSERT_EQ(r.outcome, c.outcome) << r.message;
      ASSERT_GT(log.rows(), 0u);
      const double last = log.at(log.rows() - 1, kLog_t);
      EXPECT_EQ(last, r.t_end) << r.message;
      EXPECT_NEAR(MessageTime(r.message), r.t_end, 1e-9) << r.message;
      EXPECT_EQ(r.steps, std::lround(r.t_end / f.sc.sim.control_period));
    }
  }
}

TEST(SimulateTest, LoopWithoutLogDoesNotAllocatePerStep) {
  // allocations of a run must not grow with its length: setup only
  Fixture f;
  f.sc.metrics.e_l_window = Eigen::Vector2d(0.0, 1.0);
  f.sc.metrics.e_b_window = Eigen::Vector2d(0.0, 1.0);
  ControllerInstance c = MakeController("los_pid", "", f.sc);
  auto count = [&](double duration) {
    f.sc.sim.duration = duration;
    const long before = test::AllocationCount();
    Simulate(f.plant, c.controller.get(), f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics);
    return test::AllocationCount() - before;
  };
  count(1.0);  // warm-up: first-use statics
  const long short_run = count(10.0);
  const long long_run = count(200.0);
  EXPECT_EQ(short_run, long_run);
}

TEST(SimulateTest, RejectsControllerWithDifferentPeriod) {
  Fixture f;
  ConstantController c(Input::Zero(), 0.02);
  EXPECT_THROW(Simulate(f.plant, &c, f.traj, f.sc.sim, f.sc.initial.ToState(), f.sc.metrics), std::invalid_argument);
}

}  // namespace
}  // namespace auv

namespace auv {
namespace {

// the REMUS 100 preset's scenarios: real actuators and sensors in the loop
Scenario Remus(const char* name) {
  return LoadScenario(std::string(AUV_SOURCE_DIR) + "/configs/scenarios/" + name + ".json");
}

// on three sensor seeds: a gain rule that completes only on the committed noise draw is not a rule
// (PPC's rescaled gains with their 0.05 floor diverged on half the seeds before the noise floor)
TEST(RemusTest, EveryControllerCompletesEveryRemusScenarioWithRescaledBuiltInGainsOnAnySensorSeed) {
  const VehicleParams paper = LoadVehicle("vehicles/paper.json");
  for (const char* name : {"remus_helix", "remus_turns"}) {
    Scenario sc = Remus(name);
    ASSERT_TRUE(sc.actuators.enabled && sc.sensors.enabled);
    const GainScale scale = GainScale::Between(paper, sc.vehicle, sc.actuators, sc.trajectory.speed, &sc.sensors);
    for (const ControllerType& type : ControllerTypes()) {
      const std::unique_ptr<Gains> built_in = LoadGains(type, type.default_gains_file);
      const std::unique_ptr<Gains> moved = type.rescale(*built_in, scale);
      const std::unique_ptr<Controller> c = type.make(*moved, ContextOf(sc));
      for (int seed : {1, 2, 3}) {
        sc.sensors.seed = seed;
        const RolloutResult r = Simulate(sc, c.get());
        EXPECT_FALSE(r.diverged()) << type.name << " on " << name << " seed " << seed << ": " << r.message;
        EXPECT_LT(r.metrics.E_2, 5.0) << type.name << " on " << name << " seed " << seed;
      }
    }
  }
}

// the noise floor of the rule: 3 (k1 sigma_p + sigma_v) per axis, only ever raising rho1_inf, and
// nothing without sensors
TEST(RemusTest, PpcRescaleRaisesTheFirstEnvelopeFloorToTheSensorNoiseOnly) {
  const VehicleParams paper = LoadVehicle("vehicles/paper.json");
  const Scenario sc = Remus("remus_helix");
  PpcGains g;
  g.k1 = Eigen::Vector3d(1.0, 2.0, 0.5);
  g.rho1_inf = Eigen::Vector3d(0.05, 0.05, 5.0);
  PpcGains noisy = g;
  noisy.Rescale(GainScale::Between(paper, sc.vehicle, sc.actuators, sc.trajectory.speed, &sc.sensors));
  const double sp = sc.sensors.position.sigma, sv = sc.sensors.velocity.sigma;
  EXPECT_DOUBLE_EQ(noisy.rho1_inf[0], 3.0 * (1.0 * sp + sv));
  EXPECT_DOUBLE_EQ(noisy.rho1_inf[1], 3.0 * (2.0 * sp + sv));
  EXPECT_EQ(noisy.rho1_inf[2], 5.0);  // already wider than its floor
  PpcGains perfect = g;
  perfect.Rescale(GainScale::Between(paper, sc.vehicle, sc.actuators, sc.trajectory.speed));
  EXPECT_EQ(perfect.rho1_inf, g.rho1_inf);
}

TEST(RemusTest, AppliedInputsInTheLogNeverExceedTheActuatorLimits) {
  const Scenario sc = Remus("remus_turns");
  ControllerInstance ci =
      MakeController("gappc", std::string(AUV_SOURCE_DIR) + "/configs/gains/remus/gappc.rescaled.json", sc);
  Log log;
  SimOptions opt;
  opt.log = &log;
  const RolloutResult r = Simulate(sc, ci.controller.get(), opt);
  ASSERT_FALSE(r.diverged()) << r.message;
  const std::size_t thrust = log.column("thrust"), ds = log.column("delta_s"), dr = log.column("delta_r");
  const std::size_t cmd1 = log.column("tau_cmd1");
  const double fin_max = DegToRad(sc.actuators.fin_max_deg), rate = DegToRad(sc.actuators.fin_rate_max_deg);
  const double dt = sc.sim.control_period;
  long beyond = 0;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    ASSERT_GE(log.at(k, thrust), sc.actuators.thrust_min - 1e-12) << k;
    ASSERT_LE(log.at(k, thrust), sc.actuators.thrust_max + 1e-12) << k;
    ASSERT_EQ(log.at(k, kLog_tau1), log.at(k, thrust)) << k;  // the applied surge force is the thrust
    ASSERT_LE(std::abs(log.at(k, ds)), fin_max + 1e-15) << k;
    ASSERT_LE(std::abs(log.at(k, dr)), fin_max + 1e-15) << k;
    if (k > 0) {
      ASSERT_LE(std::abs(log.at(k, ds) - log.at(k - 1, ds)), rate * dt * (1 + 1e-9)) << k;
      ASSERT_LE(std::abs(log.at(k, dr) - log.at(k - 1, dr)), rate * dt * (1 + 1e-9)) << k;
    }
    beyond += log.at(k, cmd1) > sc.actuators.thrust_max || log.at(k, cmd1) < sc.actuators.thrust_min;
  }
  EXPECT_GT(beyond, 0);  // the controller did ask for more (astern) than the thruster gives
  EXPECT_GT(r.metrics.sat_thrust, 0.0);
}

TEST(RemusTest, SameSeedSameRunAndAnotherSeedAnotherRun) {
  Scenario sc = Remus("remus_turns");
  sc.sim.duration = 60.0;
  sc.metrics.e_l_window = Eigen::Vector2d(50.0, 60.0);
  sc.metrics.e_b_window = Eigen::Vector2d(10.0, 20.0);
  ControllerInstance ci =
      MakeController("los_pid", std::string(AUV_SOURCE_DIR) + "/configs/gains/remus/los_pid.rescaled.json", sc);
  const RolloutResult a = Simulate(sc, ci.controller.get()), b = Simulate(sc, ci.controller.get());
  EXPECT_EQ(std::memcmp(&a.metrics, &b.metrics, sizeof(Metrics)), 0);
  sc.sensors.seed = 7;
  const RolloutResult c = Simulate(sc, ci.controller.get());
  EXPECT_NE(a.metrics.E_2, c.metrics.E_2);
}

TEST(RemusTest, LoopWithActuatorsAndSensorsDoesNotAllocatePerStep) {
  Scenario sc = Remus("remus_helix");
  sc.metrics.e_l_window = Eigen::Vector2d(0.0, 1.0);
  sc.metrics.e_b_window = Eigen::Vector2d(0.0, 1.0);
  ControllerInstance c =
      MakeController("gappc", std::string(AUV_SOURCE_DIR) + "/configs/gains/remus/gappc.rescaled.json", sc);
  const Plant plant(VehicleModel(sc.vehicle), Current(sc.current), sc.actuators);
  const Trajectory traj(sc.trajectory);
  auto count = [&](double duration) {
    sc.sim.duration = duration;
    const long before = test::AllocationCount();
    Simulate(plant, c.controller.get(), traj, sc.sim, sc.initial.ToState(), sc.metrics, {}, sc.sensors);
    return test::AllocationCount() - before;
  };
  count(1.0);
  EXPECT_EQ(count(10.0), count(200.0));
}

}  // namespace
}  // namespace auv
