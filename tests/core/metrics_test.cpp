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

MetricsConfig Windows() {
  MetricsConfig cfg;
  cfg.e_b_window = Eigen::Vector2d(0.0, 1.0);
  cfg.e_l_window = Eigen::Vector2d(1.0, 2.0);
  return cfg;
}

TEST(MetricsTest, TrackErrorsSplitAlongAndAcrossThePathHeading) {
  MetricsAccumulator acc(Windows(), {}, 0.5);
  // heading east: along = east error, cross = -north error (right of the path is positive)
  acc.Add(MetricSample{0.0, Eigen::Vector3d(1, 2, -3), M_PI / 2, 1.0, Eigen::Vector3d::Zero()});
  acc.Add(MetricSample{0.5, Eigen::Vector3d(0, -4, 1), M_PI / 2, 1.0, Eigen::Vector3d::Zero()});
  const Metrics m = acc.Result();
  EXPECT_NEAR(m.along_track_rms, std::sqrt((4.0 + 16.0) / 2), 1e-12);
  EXPECT_NEAR(m.along_track_max, 4.0, 1e-12);
  EXPECT_NEAR(m.cross_track_rms, std::sqrt(1.0 / 2), 1e-12);
  EXPECT_NEAR(m.cross_track_max, 1.0, 1e-12);
  EXPECT_NEAR(m.depth_error_rms, std::sqrt((9.0 + 1.0) / 2), 1e-12);
  EXPECT_NEAR(m.depth_error_max, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.E_2, std::sqrt((14.0 + 17.0) / 2));  // the norm is the same error's
}

TEST(MetricsTest, EnergyIsTheIntegralOfThePropulsivePowerAndEffortIsPerInput) {
  MetricsConfig cfg = Windows();
  cfg.settle_band = 1.0;
  MetricsAccumulator acc(cfg, {}, 0.5);
  // four samples 0.5 s apart: |tau_1 u| = 200 W forward, then 200 W backing (|.|), 0, 100
  const double tau1[] = {100, -100, 0, 50}, u[] = {2, 2, 3, 2}, e[] = {2, 0.5, 1.5, 0.2};
  for (int k = 0; k < 4; ++k) {
    acc.Add(MetricSample{0.5 * k, Eigen::Vector3d(e[k], 0, 0), 0.0, u[k], Eigen::Vector3d(tau1[k], 3, -4 * k)});
  }
  const Metrics m = acc.Result();
  EXPECT_NEAR(m.energy, (200 + 200 + 0 + 100) * 0.5 / 1000, 1e-15);  // kJ
  EXPECT_NEAR(m.L2_tau2, 3.0, 1e-12);
  EXPECT_NEAR(m.L2_tau3, std::sqrt((0 + 16 + 64 + 144) / 4.0), 1e-12);
  EXPECT_NEAR(m.time_outside_band, 2.0 / 4, 1e-15);  // |e| = 2 and 1.5 are above 1 m
}

TEST(MetricsTest, TrackLegsAndTheirStraightPartsSelectTheSamples) {
  const std::vector<Leg> legs = {{"a", 0, 10, 2, 8}, {"b", 10, 20, 10, 20}, {"end", 20, INFINITY, 0, 0}};
  MetricsConfig cfg = Windows();
  cfg.track_legs = {"a"};
  cfg.track_straight_only = true;
  MetricsAccumulator acc(cfg, legs, 1.0);
  // heading north: the cross-track error is the east error, here t
  for (int k = 0; k <= 25; ++k) acc.Add(MetricSample{double(k), Eigen::Vector3d(0, k, 0), 0.0, 1.0, {}});
  const Metrics m = acc.Result();
  double s2 = 0;
  for (int k = 2; k <= 8; ++k) s2 += k * k;
  EXPECT_NEAR(m.cross_track_rms, std::sqrt(s2 / 7), 1e-12);  // t = 2..8, the straight part of a
  EXPECT_EQ(m.cross_track_max, 8.0);
  const std::vector<LegMetrics> per_leg = acc.LegResults();
  ASSERT_EQ(per_leg.size(), 3u);
  EXPECT_EQ(per_leg[0].samples, 10);  // t = 0..9: a leg is [t0, t1)
  EXPECT_EQ(per_leg[1].samples, 10);
  EXPECT_EQ(per_leg[2].samples, 6);
  EXPECT_EQ(per_leg[1].cross_track_max, 19.0);
  EXPECT_EQ(per_leg[2].name, "end");
}

TEST(MetricsTest, AnUnknownTrackLegIsAnErrorNamingTheLegs) {
  MetricsConfig cfg = Windows();
  cfg.track_legs = {"a", "north"};
  try {
    MetricsAccumulator acc(cfg, {{"a", 0, 1, 0, 1}, {"end", 1, INFINITY, 0, 0}}, 1.0);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/track_legs/1");
    EXPECT_NE(std::string(e.what()).find("the legs are: a, end"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auv
