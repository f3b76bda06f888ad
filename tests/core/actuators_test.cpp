// Actuators (actuators.hpp): the lags' closed form against the analytic first-order response and
// against integration of x_dot = clip((c - x) / T, +-rate), limits that are never exceeded, and fin
// authority that grows with u|u|.

#include "auv/actuators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "auv/angles.hpp"

namespace auv {
namespace {

TEST(ActuatorsTest, LagWithoutRateLimitIsTheAnalyticFirstOrderStepResponse) {
  RateLimitedLag lag;
  lag.Start(2.0, 7.0, 0.3, std::numeric_limits<double>::infinity(), 0.1);
  for (double s = 0.0; s <= 2.0; s += 0.01) {
    EXPECT_NEAR(lag.At(s), 7.0 + (2.0 - 7.0) * std::exp(-s / 0.3), 1e-14) << s;
  }
  // the stage values evaluated at the start: the same closed form at the period's middle and end
  EXPECT_EQ(lag.start(), lag.At(0.0));
  EXPECT_EQ(lag.middle(), lag.At(0.05));
  EXPECT_EQ(lag.end(), lag.At(0.1));
  lag.Start(2.0, 7.0, 0.0, std::numeric_limits<double>::infinity(), 0.1);
  EXPECT_EQ(lag.At(0.0), 7.0);  // no lag: the command at once
}

TEST(ActuatorsTest, RateLimitedLagMatchesFineIntegrationAndNeverExceedsTheRate) {
  for (double T : {0.0, 0.05, 0.2}) {
    for (double c : {0.2, -0.15, 0.01}) {
      const double rate = 0.5, x0 = 0.03;
      RateLimitedLag lag;
      lag.Start(x0, c, T, rate, 0.1);
      EXPECT_NEAR(lag.middle(), lag.At(0.05), 1e-15);
      EXPECT_NEAR(lag.end(), lag.At(0.1), 1e-15);
      // explicit Euler with a tiny step on x_dot = clip((c - x) / T, -rate, rate)
      double x = x0, prev = lag.At(0.0);
      const double h = 1e-6;
      for (int i = 1; i <= 1000000; ++i) {
        const double e = c - x;
        const double xd = T > 0 ? std::clamp(e / T, -rate, rate) : std::clamp(e / h, -rate, rate);
        x += h * xd;
        if (i % 10000 == 0) {
          const double s = i * h;
          const double y = lag.At(s);
          ASSERT_NEAR(y, x, 2e-5) << "T " << T << " c " << c << " s " << s;
          ASSERT_LE(std::abs(y - prev), rate * 0.01 + 1e-12);  // the rate limit holds
          prev = y;
        }
      }
      EXPECT_NEAR(lag.At(1e3), c, 1e-12);
    }
  }
}

ActuatorParams Remus() {
  ActuatorParams a;
  a.enabled = true;
  a.thrust_min = -5.0;
  a.thrust_max = 15.0;
  a.thrust_time_constant = 0.4;
  return a;
}

TEST(ActuatorsTest, AppliedInputsStayWithinTheirLimitsForAnyCommand) {
  Actuators act(Remus());
  const double fin_max = DegToRad(Remus().fin_max_deg), dt = 0.01;
  double prev_s = 0.0, prev_r = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const Input cmd(400.0 * std::sin(0.013 * k), 60.0 * std::sin(0.021 * k), -80.0 * std::cos(0.017 * k));
    act.Command(cmd, 0.1 + 1.5 * std::abs(std::sin(0.001 * k)), dt);
    for (double s : {0.0, 0.5 * dt, dt}) {
      const BodyForce f = act.ForceAt(s, 1.5);
      EXPECT_GE(f[kForceX], -5.0 - 1e-12);
      EXPECT_LE(f[kForceX], 15.0 + 1e-12);
    }
    EXPECT_LE(std::abs(act.delta_s()), fin_max + 1e-15);
    EXPECT_LE(std::abs(act.delta_r()), fin_max + 1e-15);
    act.Advance();
    EXPECT_LE(std::abs(act.delta_s() - prev_s), DegToRad(Remus().fin_rate_max_deg) * dt * (1 + 1e-12));
    EXPECT_LE(std::abs(act.delta_r() - prev_r), DegToRad(Remus().fin_rate_max_deg) * dt * (1 + 1e-12));
    prev_s = act.delta_s();
    prev_r = act.delta_r();
  }
}

TEST(ActuatorsTest, FinAuthorityGrowsWithTheSquareOfTheSurgeSpeed) {
  Actuators act(Remus());
  act.Command(Input(5.0, 0.3, -0.2), 1.0, 0.01);
  for (int k = 0; k < 300; ++k) {  // settle the servo on the command
    act.Advance();
    act.Command(Input(5.0, 0.3, -0.2), 1.0, 0.01);
  }
  const BodyForce at1 = act.ForceAt(0.0, 1.0), at2 = act.ForceAt(0.0, 2.0);
  for (int i : {kForceY, kForceZ, kMomentM, kMomentN}) EXPECT_NEAR(at2[i], 4.0 * at1[i], 1e-12 * std::abs(at2[i]));
  // at the speed the allocation assumed, the settled fins give the commanded moments
  EXPECT_NEAR(at1[kMomentM], 0.3, 1e-9);
  EXPECT_NEAR(at1[kMomentN], -0.2, 1e-9);
  // and the side forces of Prestero's fins: Z = Z_delta u|u| delta_s
  EXPECT_NEAR(at1[kForceZ], Remus().fin_heave_force * act.delta_s(), 1e-12);
}

TEST(ActuatorsTest, MomentsBeyondTheFinsAuthorityAreSaturatedNotExceeded) {
  Actuators act(Remus());
  act.Command(Input(100.0, 50.0, 0.0), 1.5, 0.01);  // 50 N m needs far more than 13.6 deg at 1.5 m/s
  EXPECT_TRUE(act.thrust_saturated());
  EXPECT_TRUE(act.pitch_fin_saturated());
  EXPECT_FALSE(act.yaw_fin_saturated());
}

TEST(ActuatorsTest, InvalidLimitsAreRejectedNamingTheField) {
  ActuatorParams a = Remus();
  a.thrust_max = a.thrust_min;
  EXPECT_THROW(a.Validate(), ConfigError);
  a = Remus();
  a.fin_time_constant = -0.1;
  try {
    a.Validate();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/fin_time_constant");
  }
  a = Remus();
  a.fin_max_deg = 0.0;
  EXPECT_THROW(a.Validate(), ConfigError);
}

}  // namespace
}  // namespace auv
