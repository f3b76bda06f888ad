// Waypoint missions: fillet geometry against an independent integration, C^2 continuity at every
// joint, bounded jerk, the path angle limit, the survey expansion and the three end modes.

#include "auv/waypoint_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "alloc_counter.hpp"
#include "auv/config_io.hpp"
#include "auv/scenario.hpp"
#include "auv/simulator.hpp"
#include "auv/trajectory.hpp"

namespace auv {
namespace {

Waypoint At(double n, double e, double d, double speed = std::nan(""), std::string leg = "") {
  Waypoint w;
  w.at = Eigen::Vector3d(n, e, d);
  w.speed = speed;
  w.leg = std::move(leg);
  return w;
}

TrajectoryParams Mission(std::vector<Waypoint> w, MissionEnd end = MissionEnd::kHold) {
  TrajectoryParams p;
  p.segments.clear();
  p.waypoints = std::move(w);
  p.mission.end = end;
  return p;
}

// the fillet of a turn by dpsi, integrated here with the midpoint rule from the curvature profile
// alone (rise over Lt by 6x^5 - 15x^4 + 10x^3, arc at 1/R, fall): its length and its tangent distance
struct Fillet {
  double length, tangent;
};
Fillet IntegrateFillet(double dpsi, double R, double Lt) {
  const double kp = std::min(1.0 / R, dpsi / Lt);
  const double arc = std::max(0.0, (dpsi - kp * Lt) / kp);
  const double length = 2 * Lt + arc;
  auto kappa = [&](double s) {
    auto S = [](double x) { return x * x * x * (10 - 15 * x + 6 * x * x); };
    if (s < Lt) return kp * S(s / Lt);
    if (s < Lt + arc) return kp;
    return kp * S((length - s) / Lt);
  };
  const int n = 400000;
  const double h = length / n;
  double x = 0, y = 0, psi = 0;
  for (int i = 0; i < n; ++i) {
    const double pm = psi + 0.5 * h * kappa((i + 0.25) * h);  // heading at the midpoint, to second order
    x += h * std::cos(pm);
    y += h * std::sin(pm);
    psi += h * kappa((i + 0.5) * h);
  }
  // the symmetric fillet from the origin at heading 0 ends at d (1 + cos dpsi, sin dpsi)
  const double d = (x * (1 + std::cos(dpsi)) + y * std::sin(dpsi)) / (2 + 2 * std::cos(dpsi));
  return {length, d};
}

double HorizontalSpeed(const Reference& r) { return std::hypot(r.velocity.x(), r.velocity.y()); }
double Curvature(const Reference& r) {
  const double v = HorizontalSpeed(r);
  return (r.velocity.x() * r.acceleration.y() - r.velocity.y() * r.acceleration.x()) / (v * v * v);
}

TEST(WaypointPathTest, LegLengthAndFilletMatchAnIndependentIntegrationOfTheCurvature) {
  const double R = 20, Lt = 10, U = 1.5;
  for (const double angle_deg : {90.0, 45.0, 20.0}) {  // 20 deg: too small a turn for a full rise to 1/R
    const double a = angle_deg * M_PI / 180;
    TrajectoryParams p = Mission({At(0, 0, 5), At(100, 0, 5), At(100 + 100 * std::cos(a), 100 * std::sin(a), 5)});
    p.speed = U;
    p.mission.turn_radius = R;
    p.mission.turn_transition = Lt;
    const Trajectory traj(p);
    const Fillet f = IntegrateFillet(a, R, Lt);
    const double length = 200 - 2 * f.tangent + f.length;
    EXPECT_NEAR(traj.end_time() * U, length, 1e-6) << angle_deg;
    // the path's own length, integrated from its velocity (Simpson, 0.01 s)
    double integral = 0;
    const double h = 0.01;
    const int n = static_cast<int>(std::floor(traj.end_time() / h / 2)) * 2;
    for (int i = 0; i <= n; ++i) {
      Reference r;
      traj.Evaluate(i * h, &r);
      integral += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * HorizontalSpeed(r) * h / 3;
    }
    EXPECT_NEAR(integral, n * h * U, 1e-9) << angle_deg;
    // the fillet starts at its tangent distance before the waypoint: the first leg ends there
    const Leg& leg1 = traj.legs()[0];
    Reference r;
    traj.Evaluate(leg1.straight_t1, &r);
    const double expected_straight = 100 - std::max(f.tangent, 0.0);
    EXPECT_LE(r.position.x(), expected_straight + 1e-6);
    traj.Evaluate((100 - f.tangent) / U, &r);
    EXPECT_NEAR(r.position.x(), 100 - f.tangent, 1e-6) << angle_deg;
    EXPECT_NEAR(r.position.y(), 0.0, 1e-9) << angle_deg;
    EXPECT_NEAR(Curvature(r), 0.0, 1e-9) << angle_deg;
    // the leg boundary (the fillet's midpoint) is half the fillet after its start
    EXPECT_NEAR(leg1.t1 * U, 100 - f.tangent + 0.5 * f.length, 1e-6) << angle_deg;
  }
}

TEST(WaypointPathTest, StraightPartsLieOnTheLinesBetweenWaypointsAndCurvatureNeverExceedsOneOverTheRadius) {
  const std::vector<Waypoint> w = {At(0, 0, 5), At(120, 0, 5), At(120, 150, 5), At(20, 60, 5), At(-50, 200, 5)};
  TrajectoryParams p = Mission(w);
  p.mission.turn_radius = 25;
  const Trajectory traj(p);
  double max_kappa = 0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const Leg& leg = traj.legs()[k];
    ASSERT_LT(leg.straight_t0, leg.straight_t1) << k;
    const Eigen::Vector2d a = w[k].at.head<2>(), b = w[k + 1].at.head<2>();
    const Eigen::Vector2d e = (b - a).normalized();
    for (double t = leg.straight_t0; t <= leg.straight_t1; t += 0.5) {
      Reference r;
      traj.Evaluate(t, &r);
      const Eigen::Vector2d d = r.position.head<2>() - a;
      EXPECT_NEAR(e.x() * d.y() - e.y() * d.x(), 0.0, 1e-6) << "leg " << k << " t " << t;
      EXPECT_NEAR(r.heading,
                  std::atan2(e.y(), e.x()) + 2 * M_PI * std::round((r.heading - std::atan2(e.y(), e.x())) / (2 * M_PI)),
                  1e-9);
    }
  }
  for (double t = 0; t < traj.end_time(); t += 0.05) {
    Reference r;
    traj.Evaluate(t, &r);
    max_kappa = std::max(max_kappa, std::abs(Curvature(r)));
  }
  EXPECT_LE(max_kappa, 1.0 / 25 * (1 + 1e-9));
  EXPECT_GT(max_kappa, 1.0 / 25 * (1 - 1e-6));  // the 90 deg turns reach the arc
}

// a mission with turns, a dive, a climb and speed changes
TrajectoryParams Hilly() {
  TrajectoryParams p = Mission({At(0, 0, 5),
                                At(150, 0, 5),
                                At(250, 80, 25, 1.2, "dive"),
                                At(250, 300, 25, 1.8, "deep"),
                                At(100, 350, 10, 1.5, "climb")},
                               MissionEnd::kHold);
  p.mission.turn_radius = 30;
  p.mission.max_path_angle_deg = 15;
  return p;
}

TEST(WaypointPathTest, PositionVelocityAndAccelerationAreContinuousAtEveryJointAndJerkIsBounded) {
  const Trajectory traj(Hilly());
  std::vector<double> joints;
  for (const Leg& l : traj.legs()) {
    for (double t : {l.t0, l.straight_t0, l.straight_t1}) {
      if (std::isfinite(t) && t > 0) joints.push_back(t);
    }
  }
  ASSERT_GE(joints.size(), 10u);
  const double eps = 1e-7;
  for (double t : joints) {
    Reference a, b;
    traj.Evaluate(t - eps, &a);
    traj.Evaluate(t + eps, &b);
    EXPECT_LT((b.position - a.position).norm(), 1e-6) << t;
    EXPECT_LT((b.velocity - a.velocity).norm(), 1e-6) << t;
    EXPECT_LT((b.acceleration - a.acceleration).norm(), 1e-5) << t;
  }
  // jerk (finite difference of the acceleration) is bounded everywhere, joints included: the
  // curvature blends give at most U^3 (1/R) 1.875 / Lt, the speed blends dU 5.78 / T^2
  const double h = 1e-3, U = 1.8, R = 30, Lt = 15, T = 10;
  const double bound = 2 * (U * U * U / R * 1.875 / Lt + 0.6 * 5.78 / (T * T)) + 0.01;
  double max_jerk = 0;
  for (double t = 0; t < traj.end_time() + 30; t += 0.01) {
    Reference a, b;
    traj.Evaluate(t, &a);
    traj.Evaluate(t + h, &b);
    max_jerk = std::max(max_jerk, (b.acceleration - a.acceleration).norm() / h);
  }
  EXPECT_LT(max_jerk, bound);
  EXPECT_GT(max_jerk, 0.0);
}

TEST(WaypointPathTest, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  const Trajectory traj(Hilly());
  const double h = 1e-3;
  for (double t = 0.5; t < traj.end_time() + 20; t += 0.37) {
    Reference a, b, c;
    traj.Evaluate(t - h, &a);
    traj.Evaluate(t, &b);
    traj.Evaluate(t + h, &c);
    EXPECT_LT(((c.position - a.position) / (2 * h) - b.velocity).norm(), 1e-6) << t;
    EXPECT_LT(((c.velocity - a.velocity) / (2 * h) - b.acceleration).norm(), 1e-5) << t;
  }
}

TEST(WaypointPathTest, EvaluatingTheReferenceAndAddingMetricSamplesDoNotAllocate) {
  const Trajectory traj(Hilly());
  MetricsConfig cfg;
  cfg.e_l_window = Eigen::Vector2d(0, 1);
  cfg.e_b_window = Eigen::Vector2d(0, 1);
  MetricsAccumulator acc(cfg, traj.legs(), 0.01);
  Reference r;
  double sum = 0;
  const long before = test::AllocationCount();
  for (double t = -1; t < traj.end_time() + 100; t += 0.01) {
    traj.Evaluate(t, &r);
    acc.Add(MetricSample{t, r.velocity, r.heading, 1.0, r.acceleration});
    sum += r.position.x();
  }
  EXPECT_EQ(test::AllocationCount(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(WaypointPathTest, PathAngleStaysWithinTheLimitAndSpeedsFollowTheLegs) {
  const TrajectoryParams p = Hilly();
  const Trajectory traj(p);
  double max_angle = 0;
  for (double t = 0; t < traj.end_time() + 50; t += 0.1) {
    Reference r;
    traj.Evaluate(t, &r);
    max_angle = std::max(max_angle, std::atan2(std::abs(r.velocity.z()), HorizontalSpeed(r)) * 180 / M_PI);
  }
  EXPECT_LE(max_angle, 15.0);
  EXPECT_GT(max_angle, 5.0);  // the dive is steep
  // on a leg's straight part the path speed is the leg's, and depth is on the grade line
  const double speeds[] = {1.5, 1.2, 1.8, 1.5};
  for (int k = 0; k < 4; ++k) {
    const Leg& leg = traj.legs()[k];
    Reference r;
    traj.Evaluate(leg.straight_t1 - 0.01, &r);
    EXPECT_NEAR(r.velocity.norm(), speeds[k], 1e-9) << leg.name;
  }
  EXPECT_EQ(traj.legs()[1].name, "dive");
  EXPECT_EQ(traj.legs()[4].name, "end");
  // after the end, the last depth is held
  Reference r;
  traj.Evaluate(traj.end_time() + 60, &r);
  EXPECT_NEAR(r.position.z(), 10.0, 0.5);
  EXPECT_NEAR(r.velocity.z(), 0.0, 1e-12);
}

TEST(WaypointPathTest, SurveyExpandsToAlternatingLinesAtTheSpacing) {
  Survey s;
  s.corner = Eigen::Vector3d(10, 20, 30);
  s.heading_deg = 90;  // lines run east
  s.line_length = 300;
  s.line_spacing = 70;
  s.lines = 5;
  s.side = Survey::Side::kLeft;  // seen along east, left is north
  const std::vector<Waypoint> w = s.Expand();
  ASSERT_EQ(w.size(), 10u);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d a = w[2 * i].at, b = w[2 * i + 1].at;
    EXPECT_NEAR(a.x(), 10 + 70 * i, 1e-9);
    EXPECT_NEAR(b.x(), 10 + 70 * i, 1e-9);
    EXPECT_NEAR(std::abs(b.y() - a.y()), 300, 1e-9);
    EXPECT_NEAR(b.y() - a.y(), i % 2 == 0 ? 300 : -300, 1e-9);  // alternating
    EXPECT_EQ(a.z(), 30);
    EXPECT_EQ(w[2 * i + 1].leg, "line" + std::to_string(i + 1));
    if (i > 0) {
      EXPECT_EQ(w[2 * i].leg, "turn" + std::to_string(i));
    }
  }
  // and the mission built from it: 9 legs and the end
  TrajectoryParams p;
  p.segments.clear();
  p.survey = s;
  p.mission.end = MissionEnd::kHold;
  p.mission.turn_radius = 25;
  const Trajectory traj(p);
  ASSERT_EQ(traj.legs().size(), 10u);
  EXPECT_EQ(traj.legs()[8].name, "line5");
}

TEST(WaypointPathTest, HoldKeepsTheLastHeadingDepthAndSpeed) {
  const Trajectory traj(Mission({At(0, 0, 5), At(100, 0, 5), At(100, 100, 8)}, MissionEnd::kHold));
  Reference a, b;
  traj.Evaluate(traj.end_time() + 20, &a);
  traj.Evaluate(traj.end_time() + 200, &b);
  EXPECT_NEAR(a.heading, M_PI / 2, 1e-9);
  EXPECT_NEAR(b.heading, M_PI / 2, 1e-9);
  EXPECT_NEAR(b.position.z(), a.position.z(), 1e-9);
  EXPECT_NEAR(b.position.y() - a.position.y(), 180 * 1.5, 1e-6);
  EXPECT_NEAR(b.position.x(), 100, 1e-6);
}

TEST(WaypointPathTest, LoiterCirclesAtTheTurnRadius) {
  TrajectoryParams p = Mission({At(0, 0, 5), At(100, 0, 5)}, MissionEnd::kLoiter);
  p.mission.turn_radius = 20;
  p.mission.loiter_direction = WaypointOptions::Direction::kLeft;
  const Trajectory traj(p);
  // past the curvature rise the reference turns left at 1/R: its distance to one centre stays R
  Reference r0;
  traj.Evaluate(traj.end_time() + 20, &r0);
  const Eigen::Vector2d n(-std::sin(r0.heading), std::cos(r0.heading));  // left normal is -n
  const Eigen::Vector2d centre = r0.position.head<2>() - 20 * n;
  for (double t = traj.end_time() + 20; t < traj.end_time() + 400; t += 3) {
    Reference r;
    traj.Evaluate(t, &r);
    EXPECT_NEAR((r.position.head<2>() - centre).norm(), 20, 1e-6) << t;
    EXPECT_NEAR(Curvature(r), -1.0 / 20, 1e-9) << t;
    EXPECT_NEAR(r.velocity.norm(), 1.5, 1e-12);
  }
  EXPECT_TRUE(traj.legs().back().straight_t0 >= traj.legs().back().straight_t1);  // loitering is not straight
}

TEST(WaypointPathTest, StopComesToRestHalfTheSpeedTimesTheStopTimeAfterTheLastWaypoint) {
  TrajectoryParams p = Mission({At(0, 0, 5), At(100, 0, 5)}, MissionEnd::kStop);
  p.mission.stop_time = 16;
  const Trajectory traj(p);
  EXPECT_NEAR(traj.end_time(), 100 / 1.5, 1e-9);
  for (double dt : {16.0, 50.0, 1e4}) {
    Reference r;
    traj.Evaluate(traj.end_time() + dt, &r);
    EXPECT_NEAR(r.position.x(), 100 + 1.5 * 16 / 2, 1e-9);
    EXPECT_EQ(r.velocity.norm(), 0.0);
    EXPECT_EQ(r.acceleration.norm(), 0.0);
    EXPECT_NEAR(r.heading, 0.0, 1e-12);
  }
  Reference mid;
  traj.Evaluate(traj.end_time() + 8, &mid);
  EXPECT_NEAR(mid.velocity.x(), 0.75, 1e-9);  // the smootherstep is half-way at half the time
}

// hold and loiter keep the vehicle moving, and GAPPC tracks them; a stop brings the reference to
// rest, which the DCARC holds, while the prescribed-performance controllers (whose second loop
// divides by the surge speed) diverge once it has stopped: an outcome reported after the mission end
TEST(WaypointPathTest, AMissionEndingBeforeTheRunEndsAsItsModeSaysInTheClosedLoop) {
  struct Case {
    MissionEnd end;
    const char* controller;
    bool completes;
  };
  for (const Case& c : {Case{MissionEnd::kHold, "gappc", true},
                        Case{MissionEnd::kLoiter, "gappc", true},
                        Case{MissionEnd::kStop, "dcarc", true},
                        Case{MissionEnd::kStop, "gappc", false}}) {
    const std::string what = std::string(kMissionEndNames[static_cast<int>(c.end)]) + " " + c.controller;
    Scenario sc;
    sc.name = "short_mission";
    sc.trajectory = Mission({At(0, 0, 5), At(80, 0, 5), At(80, 80, 8)}, c.end);
    sc.trajectory.mission.turn_radius = 30;
    sc.initial.position = Eigen::Vector3d(0, 0, 5);
    sc.initial.u = 1.5;
    sc.sim.duration = 250;  // the mission ends near 120 s
    sc.metrics.e_l_window = Eigen::Vector2d(200, 250);
    sc.metrics.e_b_window = Eigen::Vector2d(0, 100);
    sc.Validate();
    const Trajectory traj(sc.trajectory);
    ASSERT_LT(traj.end_time(), 150.0);
    ControllerInstance ci = MakeController(c.controller, "", sc);
    const RolloutResult r = Simulate(sc, ci.controller.get());
    ASSERT_EQ(r.legs.size(), 3u);
    EXPECT_EQ(r.legs[2].name, "end");
    if (c.completes) {
      ASSERT_EQ(r.outcome, Outcome::kCompleted) << what << ": " << r.message;
      EXPECT_LT(r.metrics.e_l, 1.0) << what;  // followed the reference well past the end
      EXPECT_GT(r.legs[2].samples, 10000) << what;
    } else {
      EXPECT_TRUE(r.diverged()) << what;
      EXPECT_GT(r.t_end, traj.end_time()) << what;  // the mission itself was flown
      EXPECT_LT(r.legs[1].cross_track_max, 1.0) << what;
    }
  }
}

}  // namespace
}  // namespace auv
