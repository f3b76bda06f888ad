// Properties every controller must have, checked over the factory of all of them:
// finite outputs on random admissible inputs, no allocation in Compute, deterministic replay.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "auv/config_io.hpp"
#include "auv/controller.hpp"
#include "auv/scenario.hpp"
#include "test_dir.hpp"

namespace auv {
namespace {

struct Sample {
  Measurement m;
  Reference ref;
};

// random admissible measurements and references (fixed seed, no Eigen::Random)
std::vector<Sample> RandomSamples(unsigned seed, int n) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> pos(-60.0, 60.0), vel(-2.0, 2.0), ang(-M_PI, M_PI), pitch(-0.6, 0.6),
      rate(-0.5, 0.5), surge(-0.5, 2.5), acc(-0.1, 0.1);
  std::vector<Sample> out(static_cast<std::size_t>(n));
  for (Sample& s : out) {
    s.ref.position = Eigen::Vector3d(pos(gen), pos(gen), pos(gen));
    const double hd = ang(gen), fp = 0.2 * pitch(gen);
    s.ref.velocity = 1.5 * Eigen::Vector3d(std::cos(fp) * std::cos(hd), std::cos(fp) * std::sin(hd), -std::sin(fp));
    s.ref.acceleration = Eigen::Vector3d(acc(gen), acc(gen), acc(gen));
    s.m.eta1 = s.ref.position + 0.3 * Eigen::Vector3d(pos(gen), pos(gen), pos(gen));
    s.m.SetAttitude(pitch(gen), ang(gen));
    s.m.eta1_dot = Eigen::Vector3d(vel(gen), vel(gen), vel(gen));
    s.m.u = surge(gen);
    s.m.q = rate(gen);
    s.m.r = rate(gen);
  }
  return out;
}

class ControllerPropertyTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    scenario_ = LoadScenario("table1");
    instance_ = MakeController(GetParam(), "", scenario_);
  }
  Controller& c() { return *instance_.controller; }
  double dt() const { return scenario_.sim.control_period; }

  Scenario scenario_;
  ControllerInstance instance_;
};

TEST_P(ControllerPropertyTest, NameMatchesFactoryName) { EXPECT_EQ(c().name(), GetParam()); }

TEST_P(ControllerPropertyTest, OutputsAndSignalsStayFiniteOnRandomAdmissibleInputs) {
  const std::vector<Sample> samples = RandomSamples(12345u, 3000);
  std::vector<double> sig(c().signal_names().size());
  Input tau;
  for (int episode = 0; episode < 3; ++episode) {
    c().Reset();
    for (std::size_t k = 0; k < samples.size(); ++k) {
      // a fresh start every 100 steps also exercises the initialisation call on random states
      if (k % 100 == 0) c().Reset();
      const Sample& s = samples[(k * static_cast<std::size_t>(episode + 1)) % samples.size()];
      c().Compute(dt() * static_cast<double>(k % 100), s.m, s.ref, &tau);
      ASSERT_TRUE(tau.allFinite()) << "step " << k;
      c().GetSignals(sig.data());
      for (std::size_t j = 0; j < sig.size(); ++j) {
        ASSERT_TRUE(std::isfinite(sig[j])) << c().signal_names()[j] << " at step " << k;
      }
    }
  }
}

TEST_P(ControllerPropertyTest, SignalsAreWrittenOncePerNameWithUniqueNames) {
  const std::vector<std::string>& names = c().signal_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  // GetSignals writes exactly one value per name: the slot past the last stays untouched
  const Sample s = RandomSamples(3u, 1)[0];
  Input tau;
  c().Reset();
  c().Compute(0.0, s.m, s.ref, &tau);
  const double sentinel = -123456.789;
  std::vector<double> sig(names.size() + 1, sentinel);
  c().GetSignals(sig.data());
  EXPECT_EQ(sig.back(), sentinel);
  if (!names.empty()) {
    EXPECT_NE(sig[names.size() - 1], sentinel);
  }
}

// the log columns of the model-based controller, as they were named before they came from one list
TEST(ControllerSignalsTest, DcarcSignalNamesAreTheLogsColumns) {
  const Scenario sc = LoadScenario("table1");
  const ControllerInstance ci = MakeController("dcarc", "", sc);
  const std::vector<std::string> expected{
      "y1_1",           "y1_2",     "y1_3",        "y2_1",     "y2_2",        "q_d",      "r_d",
      "th11_m11",       "th11_m22", "th11_m33",    "th11_Xu",  "th11_Xuu",    "th12_p12", "th12_Yv",
      "th12_Yvv",       "th13_p13", "th13_Zw",     "th13_Zww", "th21_m33m11", "th21_Mq",  "th21_Mqq",
      "th21_restoring", "th21_m55", "th22_m22m11", "th22_Nr",  "th22_Nrr",    "th22_m66", "dhat1_1",
      "dhat1_2",        "dhat1_3",  "dhat2_1",     "dhat2_2",  "qd_dot",      "rd_dot"};
  EXPECT_EQ(ci.controller->signal_names(), expected);
  const ControllerInstance g = MakeController("gappc", "", sc);
  const std::vector<std::string> gappc{
      "y1_1",       "y1_2",    "y1_3",    "rho1_1",  "rho1_2",   "rho1_3",   "rho1_inf_1", "rho1_inf_2",
      "rho1_inf_3", "xi1_1",   "xi1_2",   "xi1_3",   "kappa1_1", "kappa1_2", "kappa1_3",   "trigger",
      "y2_1",       "y2_2",    "rho2_1",  "rho2_2",  "xi2_1",    "xi2_2",    "kappa2_1",   "kappa2_2",
      "uhat1_1",    "uhat1_2", "uhat1_3", "uhat2_1", "uhat2_2",  "q_d",      "r_d"};
  EXPECT_EQ(g.controller->signal_names(), gappc);
}

TEST_P(ControllerPropertyTest, ComputeDoesNotAllocate) {
  const std::vector<Sample> samples = RandomSamples(7u, 500);
  std::vector<double> sig(c().signal_names().size());
  Input tau;
  c().Reset();
  c().Compute(0.0, samples[0].m, samples[0].ref, &tau);  // warm-up (static signal names, etc.)
  c().GetSignals(sig.data());
  const long before = test::AllocationCount();
  for (std::size_t k = 1; k < samples.size(); ++k) {
    c().Compute(dt() * static_cast<double>(k), samples[k].m, samples[k].ref, &tau);
    c().GetSignals(sig.data());
  }
  EXPECT_EQ(test::AllocationCount(), before);
}

TEST_P(ControllerPropertyTest, ResetThenSameInputsReplaysBitIdentically) {
  const std::vector<Sample> samples = RandomSamples(99u, 800);
  const std::size_t n_sig = c().signal_names().size();
  auto run = [&](Controller& ctl) {
    std::vector<double> out;
    std::vector<double> sig(n_sig);
    Input tau;
    ctl.Reset();
    for (std::size_t k = 0; k < samples.size(); ++k) {
      ctl.Compute(dt() * static_cast<double>(k), samples[k].m, samples[k].ref, &tau);
      ctl.GetSignals(sig.data());
      out.insert(out.end(), tau.data(), tau.data() + 3);
      out.insert(out.end(), sig.begin(), sig.end());
    }
    return out;
  };
  const std::vector<double> a = run(c());
  const std::vector<double> b = run(c());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  // a freshly built controller behaves like a reset one
  ControllerInstance fresh = MakeController(GetParam(), "", scenario_);
  const std::vector<double> f = run(*fresh.controller);
  EXPECT_EQ(std::memcmp(a.data(), f.data(), a.size() * sizeof(double)), 0);
}

TEST_P(ControllerPropertyTest, EmbeddedGainsFileEqualsBuiltInDefaults) {
  // the registry's embedded gains file (the paper's gains; the LOS-PID baseline's own defaults)
  const ControllerType& type = FindControllerType(GetParam());
  const ControllerInstance from_file = MakeController(GetParam(), type.default_gains_file, scenario_);
  EXPECT_EQ(GainsJson(type, *from_file.gains).Dump(), GainsJson(type, *instance_.gains).Dump());
}

// every controller of the registry: a new controller gets these properties tested without a line here
INSTANTIATE_TEST_SUITE_P(AllControllers,
                         ControllerPropertyTest,
                         ::testing::ValuesIn(ControllerNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace auv

namespace auv {
namespace {

// every named reconstruction option that keeps the loop stable on the paper scenarios must run them
// to the end; the ones that do not (documented in results/README.md) are reported as outcomes
struct OptionCase {
  const char* name;  // test name suffix
  const char* controller;
  const char* gains;  // JSON fields on top of the defaults
};
// gtest prints the case in test listings: show the option, not the pointer bytes
void PrintTo(const OptionCase& c, std::ostream* os) { *os << c.controller << " " << c.gains; }

class ControllerOptionTest : public ::testing::TestWithParam<OptionCase> {};

TEST_P(ControllerOptionTest, OptionRunsBothPaperScenariosToTheEnd) {
  const std::string path = auv::test::TestPath("option_") + GetParam().name + ".json";
  std::ofstream(path) << "{\"controller\": \"" << GetParam().controller << "\", " << GetParam().gains << "}";
  for (const char* name : {"table1", "table2"}) {
    const Scenario sc = LoadScenario(name);
    ControllerInstance ci = MakeController(GetParam().controller, path, sc);
    const RolloutResult r = Simulate(sc, ci.controller.get());
    EXPECT_EQ(r.outcome, Outcome::kCompleted) << GetParam().gains << " on " << name << ": " << r.message;
    EXPECT_LT(r.metrics.e_b, 1.0) << GetParam().gains << " on " << name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    NamedOptions,
    ControllerOptionTest,
    ::testing::Values(OptionCase{"gappc_no_reset_floor", "gappc", R"("reset_floor": false)"},
                      OptionCase{"gappc_no_trigger", "gappc", R"("event_trigger": false)"},
                      OptionCase{"gappc_saturate", "gappc", R"("saturate": true)"},
                      OptionCase{"gappc_los_tangent", "gappc", R"("los_tangent_distance": 0.5)"},
                      OptionCase{"gappc_xi_eps_u_floor", "gappc", R"("xi_eps": 0.01, "u_floor": 0.5)"},
                      OptionCase{"ppc_saturate", "ppc", R"("saturate": true)"},
                      OptionCase{"ppc_wide_rho1_inf", "ppc", R"("rho1_inf": [0.1, 0.1, 0.1])"},
                      OptionCase{"dcarc_saturate", "dcarc", R"("saturate": true)"},
                      OptionCase{"dcarc_robust_term", "dcarc", R"("h1": [30, 0.5, 0.5], "h2": [10, 10])"},
                      OptionCase{"los_pid_drag_feedforward", "los_pid", R"("drag_feedforward": true)"}),
    [](const ::testing::TestParamInfo<OptionCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace auv
