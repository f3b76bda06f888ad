// Paired comparison over a suite's scenarios, on a constructed case with known counts and medians.

#include "auv/report/paired.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auv/controller_registry.hpp"

namespace auv::report {
namespace {

// four scenarios; label a's E_2 minus b's: -1, -2, +3, and a tie; c runs on the first two only, and
// diverges before its window on the second (e_l null)
eval::CompareResult Constructed(std::vector<SuiteScenario>* scenarios) {
  scenarios->resize(4);
  eval::CompareResult res;
  const double a[] = {1, 2, 6, 4}, b[] = {2, 4, 3, 4};
  for (int s = 0; s < 4; ++s) {
    (*scenarios)[s].table = "s" + std::to_string(s);
    eval::TableResult t;
    t.scenario = &(*scenarios)[s];
    eval::LabelledRun ra, rb;
    ra.controller = rb.controller = &FindControllerType("gappc");
    ra.label = "a";
    rb.label = "b";
    ra.metrics.E_2 = a[s];
    rb.metrics.E_2 = b[s];
    t.runs = {ra, rb};
    if (s < 2) {
      eval::LabelledRun rc = ra;
      rc.label = "c";
      rc.metrics.E_2 = 0.5;
      rc.metrics.e_l = s == 0 ? 0.1 : std::nan("");
      t.runs.push_back(rc);
    }
    res.tables.push_back(t);
  }
  return res;
}

const PairedMetric& Find(const PairedComparison& pc, const std::string& metric) {
  for (const PairedMetric& m : pc.metrics) {
    if (m.metric == metric) return m;
  }
  throw std::runtime_error("no metric " + metric);
}

TEST(PairedTest, CountsWinsAndTiesAndTakesTheMedianOfThePairedDifferences) {
  std::vector<SuiteScenario> scenarios;
  const eval::CompareResult res = Constructed(&scenarios);
  EXPECT_EQ(SuiteLabels(res), (std::vector<std::string>{"a", "b", "c"}));
  const std::vector<PairedComparison> pairs = PairedComparisons(res);
  ASSERT_EQ(pairs.size(), 3u);  // (a, b), (a, c), (b, c)
  const PairedMetric& ab = Find(pairs[0], "E_2");
  EXPECT_EQ(ab.scenarios, 4);
  EXPECT_EQ(ab.a_better, 2);
  EXPECT_EQ(ab.b_better, 1);
  EXPECT_EQ(ab.ties, 1);
  EXPECT_DOUBLE_EQ(ab.median_difference, -0.5);  // median of {-2, -1, 0, 3}
  // only the scenarios both ran on, and only values that exist
  const PairedMetric& ac = Find(pairs[1], "E_2");
  EXPECT_EQ(ac.scenarios, 2);
  EXPECT_DOUBLE_EQ(ac.median_difference, 1.0);  // median of {0.5, 1.5}
  const PairedMetric& ac_el = Find(pairs[1], "e_l");
  EXPECT_EQ(ac_el.scenarios, 1);
  EXPECT_EQ(ac_el.b_better, 0);  // a's e_l is 0 (not set), c's 0.1
  EXPECT_EQ(ac_el.a_better, 1);
}

TEST(PairedTest, ThePairedReportHoldsEveryPairAndNoStamps) {
  std::vector<SuiteScenario> scenarios;
  const eval::CompareResult res = Constructed(&scenarios);
  const io::Json j = PairedJson("constructed", res);
  EXPECT_EQ(j.member("report").string(), "paired");
  EXPECT_EQ(j.member("pairs").size(), 3u);
  EXPECT_FALSE(j.member("wall_time_s").exists());
  EXPECT_EQ(j.member("pairs")[0].member("metrics").member("E_2").member("a_better").number(), 2.0);
  const std::string md = PairedMarkdown("constructed", res);
  EXPECT_NE(md.find("| E_2 [m] | 4 | 2 | 1 | 1 | -0.5 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace auv::report
