#pragma once
/// @file waypoint_path.hpp
/// Waypoint missions: NED waypoints joined by straight legs, with C^2 fillets at the joints, grades
/// limited by a maximum path angle, a speed per leg and an explicit end; and the lawnmower survey
/// that expands to waypoints.
///
/// The path is built in its horizontal arc length s. Its horizontal curvature kappa(s), its grade
/// g(s) = dz/ds and the horizontal speed s_dot(t) are piecewise constant, joined by smootherstep
/// blends (smootherstep.hpp), so the reference is C^2 in time (continuous acceleration) and its jerk
/// is bounded:
///   eta_1d     = (x(s), y(s), z(s)),
///   eta_1d'    = (cos psi, sin psi, g) s_dot,
///   eta_1d''   = (cos psi, sin psi, g) s_ddot + (-kappa sin psi, kappa cos psi, g_s) s_dot^2.
/// Fillet at an interior waypoint with heading change d_psi: curvature rises from 0 to 1/R over
/// `turn_transition` metres, holds on an arc of radius R (the minimum radius of the whole path),
/// and falls back; a turn too small for a full rise peaks below 1/R. The fillet is symmetric about
/// the waypoint's bisector and tangent to both legs, so legs outside the fillets lie exactly on the
/// lines between waypoints.
/// Depth: between joints the path follows the grade line through the waypoints' depths (the
/// leg's grade is its depth change over its path length, joint midpoint to joint midpoint); at a
/// joint the grade blends over the joint window (the fillet's length, or `depth_transition` if
/// longer), which rounds the corner of the depth profile by 5/64 of the grade change times the window.
/// Speed: each leg's path speed U (along the grade line) sets its horizontal speed U cos(gamma); the
/// change between legs blends over `speed_transition` seconds from the start of the joint window.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "auv/fields.hpp"

namespace auv {

struct Reference;

/// The most waypoints a mission has (its listed waypoints and its survey's together).
inline constexpr std::size_t kMaxMissionWaypoints = 10000;

/// One waypoint. `speed` and `leg` belong to the leg that ends here (not given on the first).
struct Waypoint {
  Eigen::Vector3d at{Eigen::Vector3d::Zero()};             // m, NED; z is the depth
  double speed{std::numeric_limits<double>::quiet_NaN()};  // m/s, path speed of the leg; unset: trajectory/speed
  std::string leg;                                         // name of the leg; empty: "legK" (K from 1)

  void VisitFields(FieldVisitor& v) {
    v.Field("at", &at, Closed(-1e7, 1e7), "m", "[north, east, depth] of the waypoint (NED)", Presence::kRequired);
    v.Field(
        "speed", &speed, OrUnset(Positive()), "m/s", "path speed on the leg ending here (default trajectory/speed)");
    v.Text("leg", &leg, "name of the leg ending here (default legK), for metric windows and reports");
  }
};

/// A lawnmower survey: `lines` parallel lines of `line_length`, `line_spacing` apart, the first
/// starting at `corner` along `heading_deg`, the others alternating in direction, each one to the
/// `side` of the previous. It expands to waypoints whose legs are named line1, turn1, line2, ...
struct Survey {
  enum class Side { kRight, kLeft };
  static constexpr std::array<const char*, 2> kSideNames{"right", "left"};

  Eigen::Vector3d corner{Eigen::Vector3d::Zero()};         // m, NED start of the first line; z: survey depth
  double heading_deg{0.0};                                 // deg, heading of the first line
  double line_length{200.0};                               // m
  double line_spacing{50.0};                               // m
  int lines{0};                                            // 0: no survey
  Side side{Side::kRight};                                 // where line 2 lies, seen along line 1
  double speed{std::numeric_limits<double>::quiet_NaN()};  // m/s; unset: trajectory/speed

  bool given() const { return lines > 0; }
  /// The survey's waypoints: two per line; the legs are named lineK and turnK.
  std::vector<Waypoint> Expand() const;

  void VisitFields(FieldVisitor& v) {
    v.Field("corner", &corner, Closed(-1e7, 1e7), "m", "[north, east, depth] where line 1 starts", Presence::kRequired);
    v.Field("heading_deg", &heading_deg, AnyFinite(), "deg", "heading of line 1");
    v.Field("line_length", &line_length, Open(0.0, 1e6), "m", "length of each line");
    v.Field("line_spacing", &line_spacing, Open(0.0, 1e6), "m", "distance between neighbouring lines");
    v.Field("lines", &lines, Closed(0, 2000), "-", "number of lines (>= 1)", Presence::kRequired);
    v.Choice("side", &side, kSideNames, "right | left: where line 2 lies, seen along line 1");
    v.Field("speed", &speed, OrUnset(Positive()), "m/s", "path speed on the survey (default trajectory/speed)");
  }
};

/// How the reference continues after the last waypoint (or segment).
enum class MissionEnd { kContinue, kHold, kLoiter, kStop };
inline constexpr std::array<const char*, 4> kMissionEndNames{"continue", "hold", "loiter", "stop"};

/// The shape parameters of a waypoint mission (fields of `trajectory`).
struct WaypointOptions {
  enum class Direction { kRight, kLeft };
  static constexpr std::array<const char*, 2> kDirectionNames{"right", "left"};

  double turn_radius{20.0};                                          // m, fillet arc radius (the path's minimum)
  double turn_transition{std::numeric_limits<double>::quiet_NaN()};  // m, curvature rise; unset: turn_radius / 2
  double max_path_angle_deg{20.0};                                   // deg, steepest climb or dive of a leg
  double depth_transition{10.0};                                     // m, shortest grade blend at a joint
  double speed_transition{10.0};                                     // s, blend of the speed between legs
  MissionEnd end{MissionEnd::kContinue};                             // a waypoint mission must choose
  double stop_time{20.0};                                            // s, deceleration to rest (end: stop)
  Direction loiter_direction{Direction::kRight};                     // end: loiter

  double transition() const { return std::isnan(turn_transition) ? 0.5 * turn_radius : turn_transition; }

  void VisitFields(FieldVisitor& v) {
    v.Field("turn_radius", &turn_radius, Closed(0.5, 1e5), "m", "waypoints: fillet radius, the path's minimum radius");
    v.Field("turn_transition",
            &turn_transition,
            OrUnset(Closed(0.1, 1e5)),
            "m",
            "waypoints: length over which the curvature rises to 1/turn_radius (default turn_radius / 2)");
    v.Field("max_path_angle_deg",
            &max_path_angle_deg,
            Open(0.0, 60.0),
            "deg",
            "waypoints: steepest grade a leg may have; steeper legs are an error");
    v.Field("depth_transition",
            &depth_transition,
            Closed(0.1, 1e5),
            "m",
            "waypoints: shortest path length over which the grade changes at a joint");
    v.Field("speed_transition", &speed_transition, Closed(0.1, 1e5), "s", "waypoints: time of a speed change");
    v.Choice("end",
             &end,
             kMissionEndNames,
             "after the last waypoint or segment: continue (segments only: the last segment's rates go on) | "
             "hold (the last heading at the last depth) | loiter (circle of turn_radius) | stop (come to rest)");
    v.Field("stop_time", &stop_time, Closed(0.1, 1e5), "s", "end stop: time to decelerate to rest");
    v.Choice("loiter_direction", &loiter_direction, kDirectionNames, "end loiter: right (psi increasing) | left");
  }
};

/// A named part of the mission in time; `straight` is its part without turns, blends or joint windows
/// (empty: straight_t0 >= straight_t1).
struct Leg {
  std::string name;
  double t0{0}, t1{0};                    // s
  double straight_t0{0}, straight_t1{0};  // s
};

/// The reference of a waypoint mission. The first `listed` waypoints are the file's `waypoints`
/// (errors name "/waypoints/N/..."), the others a survey's (errors name "/survey").
class WaypointPath {
 public:
  WaypointPath(const std::vector<Waypoint>& waypoints,
               double default_speed,
               const WaypointOptions& options,
               std::size_t listed);

  /// CAUTION: hot loop. eta_1d, its derivatives and heading at time t (s); allocation-free.
  void Evaluate(double t, Reference* ref) const;
  /// Path heading (rad, unwrapped).
  double Heading(double t) const;
  /// Time at which the last waypoint is reached (s).
  double end_time() const { return end_time_; }
  /// Horizontal path length to the last waypoint (m).
  double length() const { return length_; }
  /// The legs, then the end ("end": from end_time() on).
  const std::vector<Leg>& legs() const { return legs_; }
  /// Time at which the path reaches horizontal arc length s.
  double TimeAt(double s) const;

 private:
  // a piece of horizontal geometry: curvature from k0 to k1 by smootherstep over len (k0 == k1: a
  // line or an arc, in closed form); blends keep (x, y) nodes every `step` metres
  struct Piece {
    double s0, len, k0, k1, psi0;
    Eigen::Vector2d p0;
    double step{0};
    std::vector<Eigen::Vector2d> nodes;
  };
  // the grade from g0 to g1 by smootherstep over len (g0 == g1: constant)
  struct Grade {
    double s0, len, z0, g0, g1;
  };
  // the horizontal speed from u0 to u1 by smootherstep over dur (u0 == u1: constant)
  struct Timing {
    double t0, dur, s0, u0, u1;
  };

  // a rule the mission breaks, located by waypoint index and field (not by JSON path: the
  // constructor names the path, as the waypoints came from the list or the survey)
  struct Violation {
    static constexpr std::size_t kNoWaypoint = static_cast<std::size_t>(-1);
    std::size_t waypoint;  // kNoWaypoint: a field of the trajectory, or the waypoint list itself
    const char* field;     // the waypoint's ("at", "leg", "speed"), the trajectory's ("end"), or "" (the list)
    std::string value;     // the offending value, as the message shows it
    std::string rule;      // what it breaks
  };

  // the stages of the construction, in order; each throws Violation for a broken rule
  // legs k = 0..m-1 (ending at waypoint k + 1): horizontal length (m), heading psi (rad, unwrapped
  // along the path), path speed (m/s), name
  struct LegPlan {
    std::vector<double> len, psi, speed;
    std::vector<std::string> names;
  };
  // the fillet at each waypoint i (zero at the first and the last): peak curvature (1/m), arc
  // length, tangent distance from the waypoint, whole length (m)
  struct FilletPlan {
    std::vector<double> kpeak, arc, tangent, length;
  };
  // the horizontal path: its pieces, the arc length at each waypoint (a fillet's midpoint) and to
  // the last one (m)
  struct Horizontal {
    std::vector<Piece> pieces;
    std::vector<double> s_mid;
    double length;
  };
  // the depth profile: each leg's grade (-), each waypoint's joint window (m), the grade pieces
  struct Vertical {
    std::vector<double> g, window;
    std::vector<Grade> grades;
  };
  static void CheckWaypoints(const std::vector<Waypoint>& wps, const WaypointOptions& o);
  static LegPlan Legs(const std::vector<Waypoint>& wps, double default_speed);
  static FilletPlan Fillets(const LegPlan& legs, const WaypointOptions& o);
  static Horizontal HorizontalGeometry(const std::vector<Waypoint>& wps,
                                       const LegPlan& legs,
                                       const FilletPlan& fillets,
                                       const WaypointOptions& o);
  static Vertical Grades(const std::vector<Waypoint>& wps,
                         const LegPlan& legs,
                         const FilletPlan& fillets,
                         const std::vector<double>& s_mid,
                         const WaypointOptions& o);
  static std::vector<Timing> TimeLaw(const LegPlan& legs,
                                     const Vertical& vertical,
                                     const std::vector<double>& s_mid,
                                     double length,
                                     const WaypointOptions& o);
  std::vector<Leg> LegTimes(const LegPlan& legs,
                            const std::vector<double>& s_mid,
                            const std::vector<double>& window,
                            const WaypointOptions& o) const;

  // appends a piece from where the last one ends
  static void AddPiece(double len, double k0, double k1, std::vector<Piece>* pieces);
  static void GeometryOf(const std::vector<Piece>& pieces, double s, Eigen::Vector2d* p, double* psi, double* kappa);
  void Geometry(double s, Eigen::Vector2d* p, double* psi, double* kappa) const;
  void Depth(double s, double* z, double* g, double* g_s) const;
  void Progress(double t, double* s, double* s_dot, double* s_ddot) const;

  std::vector<Piece> pieces_;
  std::vector<Grade> grades_;
  std::vector<Timing> timings_;
  std::vector<Leg> legs_;
  double end_time_{0}, length_{0};
};

}  // namespace auv
