// The noise generator: the ziggurat's normal draws against the normal distribution itself
// (moments, the Kolmogorov-Smirnov distance, the tail beyond the base strip, the wedge region),
// and one stream per seed.

#include "auv/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace auv {
namespace {

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(RandomTest, NormalDrawsHaveTheNormalsMomentsWithinTheirConfidenceIntervals) {
  Rng rng(7);
  constexpr int n = 1000000;
  double sum = 0, sum2 = 0, sum3 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal();
    sum += x;
    sum2 += x * x;
    sum3 += x * x * x;
    sum4 += x * x * x * x;
  }
  // standard errors of the sample moments of N(0, 1): sqrt(1/n), sqrt(2/n), sqrt(15/n), sqrt(96/n)
  const double s = 1.0 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(sum / n, 0.0, 4.0 * s);
  EXPECT_NEAR(sum2 / n, 1.0, 4.0 * std::sqrt(2.0) * s);
  EXPECT_NEAR(sum3 / n, 0.0, 4.0 * std::sqrt(15.0) * s);
  EXPECT_NEAR(sum4 / n, 3.0, 4.0 * std::sqrt(96.0) * s);
}

TEST(RandomTest, NormalDrawsPassTheKolmogorovSmirnovTestAgainstTheNormalCdf) {
  Rng rng(11);
  constexpr int n = 200000;
  std::vector<double> x(n);
  for (double& v : x) v = rng.Normal();
  std::sort(x.begin(), x.end());
  double d = 0;
  for (int i = 0; i < n; ++i) {
    const double F = Phi(x[static_cast<std::size_t>(i)]);
    d = std::max({d, std::abs(F - static_cast<double>(i) / n), std::abs(F - static_cast<double>(i + 1) / n)});
  }
  // the 0.1 % critical value of the KS distance is 1.95 / sqrt(n)
  EXPECT_LT(d * std::sqrt(static_cast<double>(n)), 1.95);
}

// the tail (beyond the base strip, drawn by its own method) and the wedge just inside it carry the
// normal's probabilities
TEST(RandomTest, NormalTailAndWedgeProbabilitiesMatchTheNormal) {
  Rng rng(3);
  constexpr int n = 4000000;
  const double r = internal::NormalZiggurat::kR;
  long tail = 0, band = 0, beyond4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = std::abs(rng.Normal());
    tail += x > r ? 1 : 0;
    band += (x > 2.5 && x <= r) ? 1 : 0;
    beyond4 += x > 4.0 ? 1 : 0;
  }
  auto check = [&](long count, double p, const char* what) {
    const double mean = n * p, sd = std::sqrt(n * p * (1 - p));
    EXPECT_NEAR(static_cast<double>(count), mean, 4.0 * sd) << what;
  };
  check(tail, 2.0 * (1.0 - Phi(r)), "beyond R");
  check(band, 2.0 * (Phi(r) - Phi(2.5)), "2.5 < |x| <= R");
  check(beyond4, 2.0 * (1.0 - Phi(4.0)), "beyond 4");
}

TEST(RandomTest, TheSameSeedGivesTheSameStreamAndAnotherSeedAnother) {
  Rng a(5), b(5), c(6);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    differ += x != c.Normal() ? 1 : 0;
  }
  EXPECT_EQ(differ, 1000);
  a.Seed(5);
  Rng d(5);
  EXPECT_EQ(a.Normal(), d.Normal());
}

}  // namespace
}  // namespace auv
