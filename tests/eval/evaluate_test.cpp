// The evaluation layer: one record per run, in run order for any back end and thread count, the
// records equal to the runs simulated alone, and invalid gains recorded or thrown as asked.

#include "auv/eval/evaluate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "auv/config_io.hpp"
#include "auv/los_pid.hpp"

namespace auv::eval {
namespace {

// the paper's table-2 scenario cut to `seconds`, with its current turned by `beta` degrees
Scenario Short(double seconds, double beta) {
  Scenario s = LoadScenario("table2");
  s.sim.duration = seconds;
  s.current.beta_deg = beta;
  s.name = "short" + std::to_string(static_cast<int>(beta));
  return s;
}

Entry EntryOf(const std::string& controller) {
  Entry e;
  e.controller = &FindControllerType(controller);
  e.gains = e.controller->default_gains();
  e.label = controller;
  return e;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameRecord(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.entry, b.entry);
  EXPECT_EQ(a.scenario_index, b.scenario_index);
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(SameBits(a.t_end, b.t_end));
  for (const MetricInfo& m : MetricTable()) EXPECT_TRUE(SameBits(m.Of(a.metrics), m.Of(b.metrics))) << m.name;
}

// a back end that runs the runs last to first and hands them on in that order
class ReversedBackend final : public Backend {
 public:
  bool Run(long first,
           long count,
           int,
           const std::function<RunRecord(long)>& run,
           const std::function<void(RunRecord&&)>& deliver) override {
    for (long i = first + count - 1; i >= first; --i) deliver(run(i));
    return true;
  }
};

struct Fixture {
  std::vector<Scenario> scenarios{Short(20, 0), Short(20, 90), Short(20, 200)};
  std::vector<Entry> entries{EntryOf("gappc"), EntryOf("los_pid")};
  std::vector<const Scenario*> pointers() const {
    std::vector<const Scenario*> p;
    for (const Scenario& s : scenarios) p.push_back(&s);
    return p;
  }
};

TEST(EvaluateTest, RecordsComeInRunOrderScenarioMajor) {
  const Fixture f;
  const Evaluation ev = Evaluate(f.entries, f.pointers());
  ASSERT_EQ(ev.records.size(), 6u);
  for (std::size_t i = 0; i < ev.records.size(); ++i) {
    EXPECT_EQ(ev.records[i].run, static_cast<long>(i));
    EXPECT_EQ(ev.records[i].entry, static_cast<int>(i % 2));
    EXPECT_EQ(ev.records[i].scenario_index, static_cast<int>(i / 2));
    EXPECT_EQ(ev.records[i].scenario, f.scenarios[i / 2].name);
    EXPECT_DOUBLE_EQ(ev.records[i].duration, 20.0);
    EXPECT_TRUE(ev.records[i].completed());
    EXPECT_GT(ev.records[i].steps, 0);
  }
}

TEST(EvaluateTest, AnyThreadCountAndBackendGiveTheSameBits) {
  const Fixture f;
  EvaluateOptions one;
  one.threads = 1;
  const Evaluation serial = Evaluate(f.entries, f.pointers(), one);
  ReversedBackend reversed;
  for (int threads : {2, 3, 8}) {
    EvaluateOptions o;
    o.threads = threads;
    const Evaluation ev = Evaluate(f.entries, f.pointers(), o);
    ASSERT_EQ(ev.records.size(), serial.records.size());
    for (std::size_t i = 0; i < ev.records.size(); ++i) ExpectSameRecord(ev.records[i], serial.records[i]);
  }
  EvaluateOptions o;
  o.backend = &reversed;
  std::vector<long> sunk;
  o.sink = [&](const RunRecord& r) { sunk.push_back(r.run); };
  const Evaluation ev = Evaluate(f.entries, f.pointers(), o);
  ASSERT_EQ(ev.records.size(), serial.records.size());
  for (std::size_t i = 0; i < ev.records.size(); ++i) ExpectSameRecord(ev.records[i], serial.records[i]);
  EXPECT_EQ(sunk, (std::vector<long>{0, 1, 2, 3, 4, 5}));  // handed on in run order, run last to first
}

TEST(EvaluateTest, ARecordIsTheRunSimulatedAlone) {
  const Fixture f;
  const Evaluation ev = Evaluate(f.entries, f.pointers());
  // run 3: entry 1 (LOS-PID) on scenario 1, built and simulated by hand
  const ControllerInstance ci = MakeController(*f.entries[1].controller, f.entries[1].gains, f.scenarios[1]);
  const RolloutResult alone = Simulate(f.scenarios[1], ci.controller.get());
  RunRecord expected;
  static_cast<RolloutResult&>(expected) = alone;
  expected.run = 3;
  expected.entry = 1;
  expected.scenario_index = 1;
  expected.scenario = f.scenarios[1].name;
  ExpectSameRecord(ev.records[3], expected);
  ExpectSameRecord(RunOne(f.entries, f.pointers(), 3), expected);
}

TEST(EvaluateTest, FirstSkipsTheRunsBeforeIt) {
  const Fixture f;
  EvaluateOptions o;
  o.first = 4;
  std::vector<std::pair<long, long>> progress;
  o.progress = [&](long done, long total) { progress.emplace_back(done, total); };
  const Evaluation ev = Evaluate(f.entries, f.pointers(), o);
  ASSERT_EQ(ev.records.size(), 2u);
  EXPECT_EQ(ev.records[0].run, 4);
  EXPECT_EQ(ev.records[1].run, 5);
  EXPECT_EQ(progress, (std::vector<std::pair<long, long>>{{5, 6}, {6, 6}}));
}

TEST(EvaluateTest, AnEntrysNominalModelChangesWhatItsControllerBelievesNotThePlant) {
  Fixture f;
  f.entries = {EntryOf("dcarc"), EntryOf("dcarc")};
  f.entries[1].has_nominal = true;
  f.entries[1].nominal.factor = 1.0;  // the scenarios' factor is the paper's 1.2
  ASSERT_NE(f.scenarios[0].nominal.factor, 1.0);
  const Scenario believed = Believed(f.entries[1], f.scenarios[0]);
  EXPECT_EQ(believed.nominal.factor, 1.0);
  EXPECT_EQ(believed.vehicle.m11, f.scenarios[0].vehicle.m11);
  EXPECT_EQ(Believed(f.entries[0], f.scenarios[0]).nominal.factor, f.scenarios[0].nominal.factor);
  const Evaluation ev = Evaluate(f.entries, f.pointers());
  // the DCARC is model-based: a different belief, a different run
  EXPECT_FALSE(SameBits(ev.records[0].metrics.E_2, ev.records[1].metrics.E_2));
}

TEST(EvaluateTest, InvalidGainsAreRecordedOrThrownAsAsked) {
  Fixture f;
  auto bad = std::make_shared<GainsOf<LosPidGains>>();
  bad->value.u_min = 3.0;  // above u_max: a cross-field rule
  f.entries[1].gains = bad;
  EXPECT_THROW(Evaluate(f.entries, f.pointers()), ConfigError);
  EvaluateOptions o;
  o.invalid_gains = InvalidGains::kRecord;
  const Evaluation ev = Evaluate(f.entries, f.pointers(), o);
  ASSERT_EQ(ev.records.size(), 6u);
  for (const RunRecord& r : ev.records) {
    EXPECT_EQ(r.invalid_gains, r.entry == 1);
    EXPECT_EQ(r.completed(), r.entry == 0);
    if (r.entry == 1) {
      EXPECT_TRUE(std::isnan(r.metrics.e_l));
      EXPECT_EQ(r.t_end, 0.0);
      EXPECT_NE(r.message.find("u_min"), std::string::npos) << r.message;
    }
  }
}

TEST(EvaluateTest, AFailingRunEndsTheEvaluationWithItsError) {
  const Fixture f;
  EvaluateOptions o;
  o.threads = 2;
  o.before_run = [](long run) {
    if (run == 2) throw std::runtime_error("run 2 failed");
  };
  try {
    Evaluate(f.entries, f.pointers(), o);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "run 2 failed");
  }
}

}  // namespace
}  // namespace auv::eval
