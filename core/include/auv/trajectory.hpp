#pragma once
/// @file trajectory.hpp
/// Time-parameterised C^2 reference trajectories: blended segments (SPEC 7.3) or a waypoint mission
/// (waypoint_path.hpp).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "auv/fields.hpp"
#include "auv/waypoint_path.hpp"

namespace auv {

/// Desired position eta_1d (m, NED), velocity and acceleration at one time, and the path heading
/// (which stays defined where the reference is at rest).
struct Reference {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
  Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};
  double heading{0.0};  // rad, path heading psi_ref (unwrapped)
};

/// One segment: constant horizontal curvature and constant vertical rate at constant total speed U.
///  - straight: curvature 0 (vertical_rate may be non-zero: a climbing or diving line);
///  - turn: curvature +-1/radius, duration = |angle| / (U_h / radius) when `angle_deg` is given;
///  - helix: a turn with a non-zero vertical rate.
/// `blend` seconds at the start of the segment move curvature and vertical rate from the previous
/// segment's values with the smootherstep S(x) = 6x^5 - 15x^4 + 10x^3, which keeps eta_1d C^2.
/// With symmetric blends and a constant vertical rate, a turn of `angle_deg` turns by exactly that angle.
struct TrajectorySegment {
  enum class Type { kStraight, kTurn, kHelix };
  static constexpr std::array<const char*, 3> kTypeNames{"straight", "turn", "helix"};
  enum class Direction { kRight, kLeft };
  static constexpr std::array<const char*, 2> kDirectionNames{"right", "left"};

  Type type{Type::kStraight};
  Direction direction{Direction::kRight};  // right: psi increases (clockwise seen from above)
  double duration{0.0};                    // s, including the blend; for turns 0 means "from angle_deg"
  double radius{50.0};                     // m, turn radius (turn, helix)
  double angle_deg{0.0};                   // deg, heading change of a turn (used when duration is 0)
  double vertical_rate{0.0};               // m/s, z_dot (positive = descending)
  double blend{0.0};                       // s, C^2 transition from the previous segment (ignored for the first)
  std::string name;                        // leg name; empty: "segmentK" (K from 1)

  /// Signed horizontal curvature (1/m): + for right turns.
  double curvature() const;

  void VisitFields(FieldVisitor& v) {
    v.Choice("type", &type, kTypeNames, "straight | turn | helix", Presence::kRequired);
    v.Choice("direction", &direction, kDirectionNames, "right (psi increasing) | left");
    v.Field("duration", &duration, Closed(0.0, 1e6), "s", "segment length in time, including its blend");
    v.Field("radius", &radius, AtLeast(0.1), "m", "turn radius (turn, helix)");
    v.Field("angle_deg", &angle_deg, Closed(0.0, 36000.0), "deg", "turn angle; sets the duration when duration is 0");
    v.Field("vertical_rate", &vertical_rate, AnyFinite(), "m/s", "z_dot, positive descending (|.| < speed)");
    v.Field("blend", &blend, Closed(0.0, 1e5), "s", "smootherstep transition at the segment start");
    v.Text("name", &name, "leg name of the segment (default segmentK), for metric windows and reports");
  }
};

/// Either segments (time-based, from `start` along `heading_deg`) or a waypoint mission: `waypoints`,
/// then the `survey`'s, with the mission fields of WaypointOptions.
struct TrajectoryParams {
  /// The most segments a trajectory has: the reader refuses a longer list before converting it.
  static constexpr std::size_t kMaxSegments = 10000;

  double speed{1.5};                     // m/s, total path speed U = |eta_1d_dot|
  Eigen::Vector3d start{0.0, 0.0, 5.0};  // m, eta_1d(0) (segments)
  double heading_deg{0.0};               // deg, initial path heading (segments)
  std::vector<TrajectorySegment> segments;
  std::vector<Waypoint> waypoints;
  Survey survey;
  WaypointOptions mission;

  /// Whether this is a waypoint mission (waypoints or a survey given).
  bool is_mission() const { return !waypoints.empty() || survey.given(); }
  /// The mission's waypoints: `waypoints`, then the survey's.
  std::vector<Waypoint> MissionWaypoints() const;

  /// The paper trajectory (SPEC 7.3): right helix R = 50 m descending at 0.1 m/s for 900 s,
  /// C^2 blend over 900-1000 s, level straight line to 2200 s.
  static TrajectoryParams Paper();

  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Field("speed", &speed, Positive(), "m/s", "total path speed U");
    v.Field("start", &start, AnyFinite(), "m", "eta_1d(0), NED");
    v.Field("heading_deg", &heading_deg, AnyFinite(), "deg", "initial path heading");
    v.Objects("segments",
              &segments,
              "Trajectory segment (`trajectory/segments/N`)",
              "the segments in order, at most 10000 (replaces the paper's list when given)",
              Presence::kOptional,
              false,
              kMaxSegments);
    v.Objects("waypoints",
              &waypoints,
              "Waypoint (`trajectory/waypoints/N`)",
              "a waypoint mission: the waypoints in order, at most 10000 with the survey's (instead of segments)",
              Presence::kOptional,
              false,
              kMaxMissionWaypoints);  // with the survey's: WaypointPath checks the sum
    v.Object("survey",
             &survey,
             "Survey (`trajectory/survey`)",
             "a lawnmower survey expanding to waypoints (after `waypoints`, if any)");
    mission.VisitFields(v);
  }
};

/// Reference trajectory. Steady parts are evaluated in closed form; blends are integrated once at
/// construction (RK4 steps of at most 10 ms, which is Simpson's rule for this quadrature) to nodes and
/// refined by one RK4 step at query time; positions are accurate to far below 1e-9 m. Velocity and acceleration are
/// exact given the heading.
class Trajectory {
 public:
  explicit Trajectory(const TrajectoryParams& params);

  /// CAUTION: hot loop. eta_1d, its first and second derivative at time t (s). Beyond the last
  /// segment the last segment continues; before t = 0 the first one is extended backwards.
  void Evaluate(double t, Reference* ref) const;

  /// Path heading psi_ref(t) (rad, unwrapped).
  double Heading(double t) const;
  /// End time of the last segment, or the time the last waypoint is reached (s).
  double end_time() const { return end_time_; }
  /// The named legs (segments or waypoint legs) in order, then "end" (after end_time()).
  const std::vector<Leg>& legs() const { return legs_; }
  const TrajectoryParams& params() const { return params_; }

 private:
  struct Phase {
    double t0, t1;                             // s, interval
    bool blend;                                // true: rates move from (k0, v0) to (k1, v1) with smootherstep
    double k0, k1, vz0, vz1;                   // curvature (1/m) and vertical rate (m/s) at both ends
    Eigen::Vector3d p0;                        // m, position at t0
    double psi0;                               // rad, heading at t0
    std::vector<std::array<double, 3>> nodes;  // blends: (x, y, psi) every kNodeStep from t0
    double sin_psi0{0.0}, cos_psi0{0.0};       // of psi0, for the closed-form steady segments
  };
  struct Rates {
    double kappa, vz, vz_dot, kappa_dot;
  };

  Rates RatesAt(const Phase& ph, double t) const;
  void Integrate(const Phase& ph,
                 double t_from,
                 const std::array<double, 3>& s_from,
                 double t_to,
                 std::array<double, 3>* s_to) const;
  double BlendZ(const Phase& ph, double t) const;
  const Phase& PhaseAt(double t) const;
  // position and heading at t, with sin and cos of the heading
  void PositionHeading(const Phase& ph, double t, Eigen::Vector3d* p, double* psi, double* s, double* c) const;

  static constexpr double kNodeStep = 0.01;

  TrajectoryParams params_;
  std::vector<Phase> phases_;
  std::shared_ptr<const WaypointPath> path_;  // a waypoint mission (then phases_ is empty)
  std::vector<Leg> legs_;
  double end_time_{0.0};
};

}  // namespace auv
