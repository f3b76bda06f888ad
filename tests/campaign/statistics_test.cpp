// Campaign statistics: quantiles and CVaR on hand cases, bootstrap coverage of a known mean over
// many seeds, and the paired statistics on constructed cases.

#include "auv/campaign/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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
  // the worst value claims no interval (a resample's maximum is never above the sample's, so a
  // bootstrap "interval" of it could never cover the population's)
  EXPECT_TRUE(std::isnan(a.worst.lo) && std::isnan(a.worst.hi));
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
  // a beats b by exactly 1 everywhere: win rate 1, whose Wilson interval is not [1, 1] (30 pairs
  // cannot show a rate of exactly 1), and a difference of -1 with zero width
  std::vector<double> a, b;
  for (int i = 0; i < 30; ++i) {
    b.push_back(2.0 + i);
    a.push_back(1.0 + i);
  }
  PairedSummary s = SummarizePaired(a, b, o);
  EXPECT_EQ(s.n, 30);
  EXPECT_DOUBLE_EQ(s.win_rate.value, 1.0);
  EXPECT_DOUBLE_EQ(s.win_rate.hi, 1.0);
  EXPECT_NEAR(s.win_rate.lo, 30.0 / (30.0 + 1.959964 * 1.959964), 1e-6);  // n / (n + z^2)
  EXPECT_DOUBLE_EQ(s.median_difference.value, -1.0);
  EXPECT_DOUBLE_EQ(s.median_difference.hi, -1.0);
  // ties count one half; pairs with a missing value are left out
  s = SummarizePaired({1, 2, 3, NAN}, {1, 3, 2, 0}, o);
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.win_rate.value, 0.5);           // (0.5 + 1 + 0) / 3
  EXPECT_DOUBLE_EQ(s.median_difference.value, 0.0);  // median of {0, -1, 1}
}

}  // namespace
}  // namespace auv::campaign

namespace auv::campaign {
namespace {

// P(X <= k) for X ~ Binomial(n, p), summed directly (independent of the beta function)
double BinomialCdf(long k, long n, double p) {
  double sum = 0.0;
  for (long i = 0; i <= k; ++i) {
    const double nd = static_cast<double>(n), id = static_cast<double>(i);
    sum += std::exp(std::lgamma(nd + 1.0) - std::lgamma(id + 1.0) - std::lgamma(nd - id + 1.0) + id * std::log(p) +
                    (nd - id) * std::log1p(-p));
  }
  return sum;
}

TEST(RateIntervalTest, ClopperPearsonOfNoFailureIn3000IsTheKnownBound) {
  // one-sided 95 %: 1 - 0.05^(1/n) exactly when k = 0
  EXPECT_NEAR(ClopperPearsonUpper(0, 3000, 0.95), 1.0 - std::pow(0.05, 1.0 / 3000.0), 1e-12);
  EXPECT_NEAR(ClopperPearsonUpper(0, 3000, 0.95), 0.000998079, 1e-9);  // 0.0998 %
  EXPECT_NEAR(ClopperPearsonUpper(0, 300, 0.95), 0.0099363, 1e-6);     // "0 of 300 is at most 1.0 %"
  const Interval none = ClopperPearson(0, 300, 0.95);
  EXPECT_EQ(none.value, 0.0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_GT(none.hi, 0.01);  // not [0, 0]: two-sided 95 % is 1 - 0.025^(1/300) = 1.22 %
  EXPECT_NEAR(none.hi, 1.0 - std::pow(0.025, 1.0 / 300.0), 1e-12);
}

TEST(RateIntervalTest, ClopperPearsonOfThreeIn300MatchesTheBinomialTails) {
  const Interval i = ClopperPearson(3, 300, 0.95);
  EXPECT_DOUBLE_EQ(i.value, 0.01);
  // the values of an exact binomial test (R's binom.test(3, 300)), and the defining tails:
  // P(X >= 3 | lo) = 0.025 and P(X <= 3 | hi) = 0.025
  EXPECT_NEAR(i.lo, 0.0020670, 1e-6);
  EXPECT_NEAR(i.hi, 0.0289445, 1e-6);
  EXPECT_NEAR(1.0 - BinomialCdf(2, 300, i.lo), 0.025, 1e-9);
  EXPECT_NEAR(BinomialCdf(3, 300, i.hi), 0.025, 1e-9);
  // all successes: the mirror image
  const Interval all = ClopperPearson(300, 300, 0.95);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, std::pow(0.025, 1.0 / 300.0), 1e-12);
  EXPECT_TRUE(std::isnan(ClopperPearson(0, 0, 0.95).value));
}

TEST(RateIntervalTest, ClopperPearsonCoversAtLeastItsLevel) {
  // exact coverage over every outcome k of Binomial(n, p), for a few n and p: at least 95 %
  for (long n : {10L, 50L, 300L}) {
    std::vector<Interval> iv;
    for (long k = 0; k <= n; ++k) iv.push_back(ClopperPearson(k, n, 0.95));
    for (double p : {0.001, 0.01, 0.1, 0.37, 0.9}) {
      double covered = 0.0;
      for (long k = 0; k <= n; ++k) {
        const double pk = BinomialCdf(k, n, p) - (k > 0 ? BinomialCdf(k - 1, n, p) : 0.0);
        if (iv[k].lo <= p && p <= iv[k].hi) covered += pk;
      }
      EXPECT_GE(covered, 0.95 - 1e-9) << "n " << n << " p " << p;
    }
  }
}

TEST(RateIntervalTest, BetaCdfMatchesClosedForms) {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1 - x)^b; symmetry I_x(a, b) = 1 - I_(1-x)(b, a)
  for (double x : {0.01, 0.3, 0.5, 0.9, 0.999}) {
    EXPECT_NEAR(BetaCdf(x, 1, 1), x, 1e-14);
    EXPECT_NEAR(BetaCdf(x, 3.5, 1), std::pow(x, 3.5), 1e-13);
    EXPECT_NEAR(BetaCdf(x, 1, 7), 1.0 - std::pow(1.0 - x, 7), 1e-13);
    EXPECT_NEAR(BetaCdf(x, 2.5, 40), 1.0 - BetaCdf(1.0 - x, 40, 2.5), 1e-13);
  }
  EXPECT_EQ(BetaCdf(0.0, 2, 3), 0.0);
  EXPECT_EQ(BetaCdf(1.0, 2, 3), 1.0);
}

TEST(RateIntervalTest, WilsonIntervalOfAWinRate) {
  // p = 0.5 of 100 at 95 %: 0.5 -+ 1.96 * 0.5 / sqrt(100 + 1.96^2) ... the known [0.4038, 0.5962]
  const Interval w = Wilson(0.5, 100, 0.95);
  EXPECT_NEAR(w.lo, 0.40383, 1e-5);
  EXPECT_NEAR(w.hi, 0.59617, 1e-5);
  const Interval zero = Wilson(0.0, 20, 0.95);
  EXPECT_EQ(zero.lo, 0.0);
  EXPECT_NEAR(zero.hi, 0.16113, 1e-5);  // z^2 / (n + z^2)
}

}  // namespace
}  // namespace auv::campaign

namespace auv::campaign {
namespace {

TEST(QuantileIntervalTest, OrderStatisticRanksOfTheMedianOf100AreTheBinomialOnes) {
  // 1..100: the 95 % interval of the median is [x_(40), x_(61)] (the binomial ranks for n = 100)
  std::vector<double> x;
  for (int i = 1; i <= 100; ++i) x.push_back(i);
  const Interval m = QuantileInterval(x, 0.5, 0.95);
  EXPECT_DOUBLE_EQ(m.value, 50.5);
  EXPECT_EQ(m.lo, 40.0);
  EXPECT_EQ(m.hi, 61.0);
}

TEST(QuantileIntervalTest, AnExtremeQuantileOfFewRunsClaimsNoBoundItCannotHave) {
  // the p99 of 50 values: P(B <= 49) = 1 - 0.99^50 = 0.395 < 0.975, so no rank is an upper bound
  std::vector<double> x;
  for (int i = 1; i <= 50; ++i) x.push_back(i);
  const Interval p99 = QuantileInterval(x, 0.99, 0.95);
  EXPECT_TRUE(std::isnan(p99.hi));
  EXPECT_TRUE(std::isfinite(p99.lo));
  // the summary's worst value claims no interval at all
  BootstrapOptions o;
  o.resamples = 50;
  const MetricSummary s = Summarize(x, o);
  EXPECT_EQ(s.worst.value, 50.0);
  EXPECT_TRUE(std::isnan(s.worst.lo) && std::isnan(s.worst.hi));
}

TEST(QuantileIntervalTest, CoversTheTrueQuantileAtLeastAtItsLevel) {
  // exponential samples (true p90 = ln 10), 400 seeds of n = 50 and n = 200: coverage >= 95 % up to
  // the binomial noise of 400 trials (the exact coverage is at least 95 % by construction)
  for (int n : {50, 200}) {
    int covered = 0, trials = 400;
    for (int seed = 0; seed < trials; ++seed) {
      Rng rng(static_cast<std::uint64_t>(1000 + seed));
      std::vector<double> x(static_cast<std::size_t>(n));
      for (double& v : x) v = -std::log(1.0 - rng.Uniform01());
      std::sort(x.begin(), x.end());
      const Interval i = QuantileInterval(x, 0.9, 0.95);
      covered += (i.lo <= std::log(10.0) && std::log(10.0) <= i.hi) ? 1 : 0;
    }
    EXPECT_GE(covered, 0.95 * trials - 3.0 * std::sqrt(0.95 * 0.05 * trials)) << "n " << n;
  }
}

}  // namespace
}  // namespace auv::campaign
