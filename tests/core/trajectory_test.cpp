// Reference trajectories: golden samples, exact derivatives, C^2 blends, turns and heading wrap.

#include "auv/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_util.hpp"

namespace auv {
namespace {

TEST(TrajectoryTest, PaperTrajectoryMatchesGoldenSamples) {
  const auto golden = test::ReadJson(test::DataPath("golden/trajectory.json"));
  const Trajectory traj(TrajectoryParams::Paper());
  ASSERT_EQ(golden["samples"].size(), 13u);
  for (const auto& s : golden["samples"]) {
    const double t = s["t"].get<double>();
    Reference ref;
    traj.Evaluate(t, &ref);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(ref.position[i], s["position"][i].get<double>(), 1e-6) << "t=" << t << " i=" << i;
      EXPECT_NEAR(ref.velocity[i], s["velocity"][i].get<double>(), 1e-7) << "t=" << t << " i=" << i;
      EXPECT_NEAR(ref.acceleration[i], s["acceleration"][i].get<double>(), 1e-7) << "t=" << t << " i=" << i;
    }
  }
}

// central differences of position and velocity against the analytic derivatives
void ExpectDerivativesConsistent(const Trajectory& traj, double t0, double t1, double step) {
  const double h = 1e-3;
  for (double t = t0; t <= t1; t += step) {
    Reference a, b, c;
    traj.Evaluate(t - h, &a);
    traj.Evaluate(t, &b);
    traj.Evaluate(t + h, &c);
    const Eigen::Vector3d v_fd = (c.position - a.position) / (2 * h);
    const Eigen::Vector3d a_fd = (c.velocity - a.velocity) / (2 * h);
    EXPECT_LT((v_fd - b.velocity).norm(), 1e-7) << "t=" << t;
    EXPECT_LT((a_fd - b.acceleration).norm(), 1e-7) << "t=" << t;
  }
}

TEST(TrajectoryTest, FiniteDifferencesMatchAnalyticDerivatives) {
  const Trajectory traj(TrajectoryParams::Paper());
  ExpectDerivativesConsistent(traj, 0.5, 2199.5, 13.7);
  ExpectDerivativesConsistent(traj, 900.0, 1000.0, 0.77);  // inside the blend
}

TEST(TrajectoryTest, BlendIsTwiceContinuouslyDifferentiable) {
  const Trajectory traj(TrajectoryParams::Paper());
  for (double tb : {900.0, 1000.0}) {
    Reference l, r;
    const double eps = 1e-7;
    traj.Evaluate(tb - eps, &l);
    traj.Evaluate(tb + eps, &r);
    EXPECT_LT((l.position - r.position).norm(), 1e-6);
    EXPECT_LT((l.velocity - r.velocity).norm(), 1e-8);
    EXPECT_LT((l.acceleration - r.acceleration).norm(), 1e-8);
  }
  // a plain switch from helix to straight would jump the acceleration by U_h^2 / R = 0.0448 m/s^2
  Reference a;
  traj.Evaluate(899.99, &a);
  EXPECT_NEAR(a.acceleration.norm(), 1.4966629547095767 * 1.4966629547095767 / 50.0, 1e-6);
}

TEST(TrajectoryTest, SpeedIsConstantAndHelixKeepsItsRadius) {
  const Trajectory traj(TrajectoryParams::Paper());
  // centre of the right-hand helix: start + R * (left-to-right normal) = (0, 50)
  for (double t = 0; t <= 899.0; t += 7.3) {
    Reference ref;
    traj.Evaluate(t, &ref);
    EXPECT_NEAR(ref.velocity.norm(), 1.5, 1e-12);
    EXPECT_NEAR(std::hypot(ref.position.x() - 0.0, ref.position.y() - 50.0), 50.0, 1e-9) << t;
    EXPECT_NEAR(ref.position.z(), 5.0 + 0.1 * t, 1e-9);
  }
}

TEST(TrajectoryTest, HalfTurnReversesHeadingExactlyAndWrapsCleanly) {
  TrajectoryParams p;
  p.speed = 1.0;
  p.heading_deg = 170.0;  // the path heading crosses +-180 deg during the turn
  TrajectorySegment a, turn, b;
  a.type = TrajectorySegment::Type::kStraight;
  a.duration = 50.0;
  turn.type = TrajectorySegment::Type::kTurn;
  turn.direction = TrajectorySegment::Direction::kRight;
  turn.radius = 20.0;
  turn.angle_deg = 180.0;
  turn.blend = 10.0;
  b.type = TrajectorySegment::Type::kStraight;
  b.duration = 50.0;
  b.blend = 10.0;
  p.segments = {a, turn, b};
  const Trajectory traj(p);
  const double turn_time = M_PI * 20.0 / 1.0;
  EXPECT_NEAR(traj.end_time(), 100.0 + turn_time, 1e-9);
  EXPECT_NEAR(traj.Heading(traj.end_time()) - traj.Heading(0.0), M_PI, 1e-9);
  Reference r0, r1;
  traj.Evaluate(10.0, &r0);
  traj.Evaluate(traj.end_time() - 1.0, &r1);
  EXPECT_NEAR(r0.velocity.dot(r1.velocity), -1.0, 1e-9);  // exactly opposite directions
  ExpectDerivativesConsistent(traj, 0.5, traj.end_time() - 0.5, 0.37);
}

TEST(TrajectoryTest, BlendMatchesAnIndependentFineIntegrationTo1e9) {
  // SPEC 7.3 written out independently: rates g(t) = 1 - S((t - 900) / 100), RK4 at 0.1 ms from the helix state
  const double U = 1.5, R = 50.0, Vz = 0.1;
  auto g = [](double t) {
    const double x = std::clamp((t - 900.0) / 100.0, 0.0, 1.0);
    return 1.0 - x * x * x * (x * (6.0 * x - 15.0) + 10.0);
  };
  auto f = [&](double t, const Eigen::Vector3d& s) {  // s = (x, y, psi)
    const double vz = Vz * g(t), uh = std::sqrt(U * U - vz * vz);
    return Eigen::Vector3d(uh * std::cos(s[2]), uh * std::sin(s[2]), uh / R * g(t));
  };
  const Trajectory traj(TrajectoryParams::Paper());
  Reference start;
  traj.Evaluate(900.0, &start);
  Eigen::Vector3d s(start.position.x(), start.position.y(), traj.Heading(900.0));
  const double h = 1e-4;
  for (int k = 0; k < 1000000; ++k) {
    const double t = 900.0 + k * h;
    const Eigen::Vector3d k1 = f(t, s), k2 = f(t + h / 2, s + h / 2 * k1), k3 = f(t + h / 2, s + h / 2 * k2),
                          k4 = f(t + h, s + h * k3);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if ((k + 1) % 125000 == 0) {
      Reference ref;
      traj.Evaluate(t + h, &ref);
      EXPECT_NEAR(ref.position.x(), s.x(), 1e-9) << "t=" << t + h;
      EXPECT_NEAR(ref.position.y(), s.y(), 1e-9) << "t=" << t + h;
      EXPECT_NEAR(traj.Heading(t + h), s.z(), 1e-11) << "t=" << t + h;
    }
  }
}

TEST(TrajectoryTest, ValidateRejectsImpossibleSegments) {
  TrajectoryParams p = TrajectoryParams::Paper();
  p.segments[0].vertical_rate = 2.0;  // faster than the path speed
  EXPECT_THROW(Trajectory{p}, ConfigError);
  p = TrajectoryParams::Paper();
  p.segments[1].blend = 2000.0;  // longer than the segment
  EXPECT_THROW(Trajectory{p}, ConfigError);
  p = TrajectoryParams::Paper();
  p.segments.clear();
  EXPECT_THROW(Trajectory{p}, ConfigError);
}

}  // namespace
}  // namespace auv
