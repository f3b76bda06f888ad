// The paper's indices on synthetic samples with known answers.

#include "auv/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace auv {
namespace {

TEST(MetricsTest, SyntheticLogGivesKnownIndices) {
  MetricsConfig cfg;
  cfg.e_b_window = Eigen::Vector2d(2.0, 4.0);
  cfg.e_l_window = Eigen::Vector2d(6.0, 8.0);
  cfg.settle_band = 0.5;
  MetricsAccumulator acc(cfg);
  // t = 0..8 s; |e| = 9 - t; tau = (t, 3, 4)
  for (int k = 0; k <= 8; ++k) acc.Add(k, 9.0 - k, Eigen::Vector3d(k, 3.0, 4.0));
  const Metrics m = acc.Result();
  EXPECT_EQ(m.samples, 9);
  EXPECT_DOUBLE_EQ(m.e_b, 7.0);  // max over t in [2, 4] (inclusive ends)
  EXPECT_DOUBLE_EQ(m.e_l, 3.0);  // max over t in [6, 8]
  double se2 = 0, st1 = 0;
  for (int k = 0; k <= 8; ++k) {
    se2 += (9.0 - k) * (9.0 - k);
    st1 += k * k;
  }
  EXPECT_DOUBLE_EQ(m.E_2, std::sqrt(se2 / 9));
  EXPECT_DOUBLE_EQ(m.L2_tau1, std::sqrt(st1 / 9));
  EXPECT_DOUBLE_EQ(m.L2_tau23, 5.0);  // sqrt(3^2 + 4^2) at every sample
  EXPECT_DOUBLE_EQ(m.max_error, 9.0);
  EXPECT_DOUBLE_EQ(m.final_error, 1.0);
  EXPECT_TRUE(std::isnan(m.settling_time));  // never inside 0.5 m
}

TEST(MetricsTest, SettlingTimeIsLastExitFromBand) {
  MetricsConfig cfg;
  cfg.e_b_window = Eigen::Vector2d(0.0, 1.0);
  cfg.e_l_window = Eigen::Vector2d(1.0, 2.0);
  cfg.settle_band = 1.0;
  MetricsAccumulator acc(cfg);
  const double e[] = {5.0, 0.5, 2.0, 0.9, 0.2, 0.1};
  for (int k = 0; k < 6; ++k) acc.Add(0.5 * k, e[k], Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(acc.Result().settling_time, 1.0);  // last sample outside: t = 1.0 (|e| = 2)
}

TEST(MetricsTest, EmptyWindowIsNaNNotZero) {
  MetricsConfig cfg;
  cfg.e_l_window = Eigen::Vector2d(100.0, 200.0);
  MetricsAccumulator acc(cfg);
  acc.Add(0.0, 1.0, Eigen::Vector3d::Zero());
  EXPECT_TRUE(std::isnan(acc.Result().e_l));
}

TEST(MetricsTest, ValidateRejectsInvertedWindow) {
  MetricsConfig cfg;
  cfg.e_b_window = Eigen::Vector2d(650.0, 450.0);
  EXPECT_THROW(MetricsAccumulator{cfg}, ConfigError);
}

}  // namespace
}  // namespace auv
