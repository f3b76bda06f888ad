// Campaign statistics: quantiles and CVaR on hand cases, bootstrap coverage of a known mean over
// many seeds, and the paired statistics on constructed cases.

#include "auv/campaign/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auv/random.hpp"

namespace auv::campaign {
namespace {

TEST(StatisticsTest, QuantilesInterpolateAndCvarAveragesTheWorstTail) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_DOUBLE_EQ(Quantile(x, 0.5), 5.5);
  EXPECT_DOUBLE_EQ(Quantile(x, 0.9), 9.1);  // 9 + 0.1 (10 - 9)
  EXPECT_DOUBLE_EQ(Quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(x, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(Cvar(x, 0.8), 9.5);   // mean of the worst 2
  EXPECT_DOUBLE_EQ(Cvar(x, 0.75), 9.0);  // ceil(2.5) = 3 values: 8, 9, 10
  EXPECT_DOUBLE_EQ(Cvar(x, 0.999), 10.0);
}

TEST(StatisticsTest, SummaryLeavesOutNonFiniteValuesAndIsDeterministicForASeed) {
  BootstrapOptions o;
  o.resamples = 200;
  const std::vector<double> x = {3, 1, NAN, 2, INFINITY, 5, 4};
  const MetricSummary a = Summarize(x, o), b = Summarize(x, o);
  EXPECT_EQ(a.n, 5);
  EXPECT_DOUBLE_EQ(a.mean.value, 3.0);
  EXPECT_DOUBLE_EQ(a.median.value, 3.0);
  EXPECT_DOUBLE_EQ(a.worst.value, 5.0);
  EXPECT_EQ(a.mean.lo, b.mean.lo);
  EXPECT_EQ(a.mean.hi, b.mean.hi);
  EXPECT_LE(a.mean.lo, a.mean.value);
  EXPECT_GE(a.mean.hi, a.mean.value);
  EXPECT_LE(a.worst.hi, 5.0);  // a resample's maximum is never above the sample's
}

// the 90 % interval of the mean of 80 exponential(1) draws covers the true mean 1 in about 90 %
// of the samples (the percentile bootstrap under-covers a little on a skewed law: 0.85 to 0.95)
TEST(StatisticsTest, BootstrapIntervalsCoverTheTrueMeanAtAboutTheirNominalRate) {
  BootstrapOptions o;
  o.resamples = 400;
  o.confidence = 0.9;
  const int trials = 400;
  int covered = 0;
  for (int t = 0; t < trials; ++t) {
    Rng rng(1000 + static_cast<std::uint64_t>(t));
    std::vector<double> x(80);
    for (double& v : x) v = -std::log(1.0 - rng.Uniform01());
    o.seed = static_cast<std::uint64_t>(t) + 1;
    const MetricSummary s = Summarize(x, o);
    covered += s.mean.lo <= 1.0 && 1.0 <= s.mean.hi;
  }
  const double rate = static_cast<double>(covered) / trials;
  EXPECT_GT(rate, 0.85) << rate;
  EXPECT_LT(rate, 0.95) << rate;
}

TEST(StatisticsTest, ProportionIntervalCoversTheTrueRate) {
  BootstrapOptions o;
  o.resamples = 300;
  o.confidence = 0.9;
  int covered = 0;
  for (int t = 0; t < 200; ++t) {
    Rng rng(77 + static_cast<std::uint64_t>(t));
    std::vector<bool> hits(200);
    for (std::size_t i = 0; i < hits.size(); ++i) hits[i] = rng.Uniform01() < 0.2;
    o.seed = static_cast<std::uint64_t>(t) + 5;
    const Interval p = Proportion(hits, o);
    covered += p.lo <= 0.2 && 0.2 <= p.hi;
  }
  EXPECT_GT(covered, 200 * 0.83);
  EXPECT_LT(covered, 200 * 0.96);
}

TEST(StatisticsTest, PairedStatisticsOnConstructedCases) {
  BootstrapOptions o;
  o.resamples = 200;
  // a beats b by exactly 1 everywhere: win rate 1 and a difference of -1, both with zero width
  std::vector<double> a, b;
  for (int i = 0; i < 30; ++i) {
    b.push_back(2.0 + i);
    a.push_back(1.0 + i);
  }
  PairedSummary s = SummarizePaired(a, b, o);
  EXPECT_EQ(s.n, 30);
  EXPECT_DOUBLE_EQ(s.win_rate.value, 1.0);
  EXPECT_DOUBLE_EQ(s.win_rate.lo, 1.0);
  EXPECT_DOUBLE_EQ(s.median_difference.value, -1.0);
  EXPECT_DOUBLE_EQ(s.median_difference.hi, -1.0);
  // ties count one half; pairs with a missing value are left out
  s = SummarizePaired({1, 2, 3, NAN}, {1, 3, 2, 0}, o);
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.win_rate.value, 0.5);  // (0.5 + 1 + 0) / 3
  EXPECT_DOUBLE_EQ(s.median_difference.value, 0.0);  // median of {0, -1, 1}
}

}  // namespace
}  // namespace auv::campaign
