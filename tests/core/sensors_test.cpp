// The sensors (sensors.hpp): the measurement made from the plant's drift is the one made from the
// state and its derivative, and its rotation is R(theta, psi).

#include "auv/sensors.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "auv/angles.hpp"
#include "auv/current.hpp"
#include "auv/plant.hpp"

namespace auv {
namespace {

TEST(SensorsTest, MeasurementFromTheDriftEqualsTheOneFromTheDerivative) {
  CurrentParams c;
  c.kind = CurrentParams::Kind::kCosine;
  c.speed = 0.4;
  c.omega = 0.05;
  const Plant plant(VehicleModel(VehicleParams{}), Current(c));
  State x;
  for (int k = 0; k < 40; ++k) {
    x << 1.0 * k, -2.0, 5.0 + k, -0.6 + 0.03 * k, 0.4 * k - 6.0, 1.4, 0.05, -0.02, 0.01 * k, -0.02;
    const double t = 1.7 * k;
    State xdot;
    plant.CalcDerivatives(t, x, Input(300.0, 5.0, -5.0), &xdot);
    PlantDrift drift;
    plant.CalcDrift(t, x, &drift);
    const Measurement a = Measure(x, xdot), b = Measure(x, drift);
    EXPECT_EQ((a.eta1_dot - b.eta1_dot).cwiseAbs().maxCoeff(), 0.0) << k;
    EXPECT_EQ(a.theta(), b.theta());
    EXPECT_EQ(a.psi(), b.psi());
    EXPECT_EQ((a.R() - b.R()).cwiseAbs().maxCoeff(), 0.0) << k;
    EXPECT_EQ(b.u, x[kU]);
    EXPECT_EQ(b.q, x[kQ]);
    EXPECT_EQ(b.r, x[kR]);
  }
}

TEST(SensorsTest, RotationIsOrthonormalBodyToNed) {
  Measurement m;
  for (double theta : {-1.2, -0.3, 0.0, 0.7}) {
    for (double psi : {-7.0, -1.0, 0.0, 2.5, 40.0}) {
      m.SetAttitude(theta, psi);
      const Eigen::Matrix3d R = m.R();
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-15);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
      // the body x axis points along heading psi, pitched up by theta (z down)
      const Eigen::Vector3d fwd = R.col(0);
      EXPECT_NEAR(fwd.z(), -std::sin(theta), 1e-15);
      EXPECT_NEAR(std::atan2(fwd.y(), fwd.x()), std::remainder(psi, 2.0 * M_PI), 1e-12);
    }
  }
}

}  // namespace
}  // namespace auv

namespace auv {
namespace {

PlantDrift DriftOf(const State& x) {
  const Plant plant(VehicleModel(VehicleParams{}), Current(CurrentParams{}));
  PlantDrift d;
  plant.CalcDrift(0.0, x, &d);
  return d;
}

State Still() {
  State x;
  x << 10.0, -4.0, 20.0, 0.1, 0.7, 1.5, 0.02, -0.01, 0.003, -0.004;
  return x;
}

TEST(SensorsTest, NoiseHasItsBiasAndStandardDeviationWithinConfidenceBounds) {
  SensorParams p;
  p.enabled = true;
  p.position.sigma = 0.5;
  p.position.bias = 0.2;
  p.attitude_deg.sigma = 0.3;
  p.rates.sigma = 0.002;
  p.rates.bias = -0.001;
  Sensors s(p, 0.01);
  const State x = Still();
  const PlantDrift d = DriftOf(x);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum_att = 0, sum_att2 = 0, sum_q = 0, sum_q2 = 0;
  for (int k = 0; k < n; ++k) {
    const Measurement m = s.Read(x, d);
    const double e = m.eta1.x() - x[kX], ea = RadToDeg(m.theta() - x[kTheta]), eq = m.q - x[kQ];
    sum += e, sum2 += e * e, sum_att += ea, sum_att2 += ea * ea, sum_q += eq, sum_q2 += eq * eq;
    ASSERT_EQ(m.u, x[kU]);  // a channel without noise is exact
  }
  auto check = [n](double s1, double s2, double bias, double sigma, const char* what) {
    const double mean = s1 / n, sd = std::sqrt(s2 / n - mean * mean);
    EXPECT_NEAR(mean, bias, 4.0 * sigma / std::sqrt(n)) << what;       // 4-sigma interval of the mean
    EXPECT_NEAR(sd, sigma, 4.0 * sigma / std::sqrt(2.0 * n)) << what;  // and of the standard deviation
  };
  check(sum, sum2, 0.2, 0.5, "position");
  check(sum_att, sum_att2, 0.0, 0.3, "attitude");
  check(sum_q, sum_q2, -0.001, 0.002, "rates");
}

// the measured attitude's sines and cosines come from the plant's by angle addition (no
// trigonometric call): they are those of the measured angles, for small errors and for outliers
TEST(SensorsTest, MeasuredAttitudeTrigIsThatOfTheMeasuredAngles) {
  for (double sigma_deg : {0.1, 0.5, 5.0}) {
    SensorParams p;
    p.enabled = true;
    p.attitude_deg.sigma = sigma_deg;
    p.attitude_deg.outlier_rate = 0.05;
    p.attitude_deg.outlier_size = 20.0;
    Sensors s(p, 0.01);
    const State x = Still();
    const PlantDrift d = DriftOf(x);
    for (int k = 0; k < 20000; ++k) {
      const Measurement m = s.Read(x, d);
      const AttitudeTrig want = TrigOf(m.theta(), m.psi());
      ASSERT_NEAR(m.trig().ct, want.ct, 4e-16) << sigma_deg << " " << k;
      ASSERT_NEAR(m.trig().st, want.st, 4e-16) << sigma_deg << " " << k;
      ASSERT_NEAR(m.trig().cp, want.cp, 4e-16) << sigma_deg << " " << k;
      ASSERT_NEAR(m.trig().sp, want.sp, 4e-16) << sigma_deg << " " << k;
    }
  }
}

TEST(SensorsTest, LatencyDelaysEveryChannelByExactlyItsSteps) {
  SensorParams p;
  p.enabled = true;
  p.latency_steps = 3;
  Sensors s(p, 0.01);
  std::vector<State> xs;
  for (int k = 0; k < 20; ++k) {
    State x = Still();
    x[kX] += k;
    x[kPsi] += 0.01 * k;
    x[kR] = 0.001 * k;
    xs.push_back(x);
    const Measurement m = s.Read(x, DriftOf(x));
    const State& want = xs[static_cast<std::size_t>(std::max(0, k - 3))];  // the first reading until one is 3 old
    EXPECT_EQ(m.eta1.x(), want[kX]) << k;
    EXPECT_EQ(m.psi(), want[kPsi]) << k;
    EXPECT_EQ(m.r, want[kR]) << k;
  }
}

TEST(SensorsTest, PositionFixesAreHeldBetweenFixes) {
  SensorParams p;
  p.enabled = true;
  p.position_fix_period = 0.05;  // every 5 control steps
  Sensors s(p, 0.01);
  for (int k = 0; k < 23; ++k) {
    State x = Still();
    x[kY] = 0.1 * k;
    const Measurement m = s.Read(x, DriftOf(x));
    EXPECT_DOUBLE_EQ(m.eta1.y(), 0.1 * (k - k % 5)) << k;
    EXPECT_EQ(m.q, x[kQ]);  // the other channels every step
  }
  p.position_fix_period = 0.015;  // not a whole number of periods
  EXPECT_THROW(Sensors(p, 0.01), ConfigError);
}

TEST(SensorsTest, SameSeedSameReadingsAndOutliersAtTheirRate) {
  SensorParams p;
  p.enabled = true;
  p.velocity.sigma = 0.01;
  p.velocity.outlier_rate = 0.02;
  p.velocity.outlier_size = 30.0;
  Sensors a(p, 0.01), b(p, 0.01);
  p.seed = 2;
  Sensors c(p, 0.01);
  const State x = Still();
  const PlantDrift d = DriftOf(x);
  int outliers = 0, differ = 0;
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    const Measurement ma = a.Read(x, d), mb = b.Read(x, d), mc = c.Read(x, d);
    ASSERT_EQ(ma.eta1_dot, mb.eta1_dot);
    differ += ma.eta1_dot != mc.eta1_dot;
    outliers += std::abs(ma.eta1_dot.x() - d.GroundVelocity().x()) > 0.15;  // 15 sigma
  }
  EXPECT_EQ(differ, n);
  EXPECT_NEAR(static_cast<double>(outliers) / n, 0.02, 4.0 * std::sqrt(0.02 * 0.98 / n));
}

}  // namespace
}  // namespace auv
