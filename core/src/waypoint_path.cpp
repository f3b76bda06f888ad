#include "auv/waypoint_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auv/trajectory.hpp"
#include "smootherstep.hpp"

namespace auv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNodeStep = 0.05;  // m, spacing of the stored positions in a curvature blend
constexpr int kMaxNodes = 256;      // per blend: longer blends space their nodes wider

// sin(a) / a, accurate near 0
double Sinc(double a) {
  if (std::abs(a) < 1e-4) return 1.0 - a * a / 6.0;
  return std::sin(a) / a;
}

double DegToRadian(double d) { return d * M_PI / 180.0; }

}  // namespace

std::vector<Waypoint> Survey::Expand() const {
  std::vector<Waypoint> w;
  const double psi = DegToRadian(heading_deg);
  const Eigen::Vector3d along(std::cos(psi), std::sin(psi), 0.0);
  // the side of line 1 where line 2 lies: right of the heading is psi + 90 deg
  const double side_angle = psi + (side == Side::kRight ? 0.5 * M_PI : -0.5 * M_PI);
  const Eigen::Vector3d across(std::cos(side_angle), std::sin(side_angle), 0.0);
  for (int i = 0; i < lines; ++i) {
    const Eigen::Vector3d a = corner + (i * line_spacing) * across;
    const Eigen::Vector3d b = a + line_length * along;
    Waypoint start, end;
    start.at = (i % 2 == 0) ? a : b;
    end.at = (i % 2 == 0) ? b : a;
    start.speed = end.speed = speed;
    if (i > 0) start.leg = "turn" + std::to_string(i);
    end.leg = "line" + std::to_string(i + 1);
    w.push_back(start);
    w.push_back(end);
  }
  return w;
}

void WaypointPath::AddPiece(double len, double k0, double k1, std::vector<Piece>* pieces) {
  Piece pc{0.0, len, k0, k1, 0.0, Eigen::Vector2d::Zero(), 0.0, {}};
  if (!pieces->empty()) {
    const Piece& last = pieces->back();
    pc.s0 = last.s0 + last.len;
    double kappa;
    GeometryOf(*pieces, pc.s0, &pc.p0, &pc.psi0, &kappa);
  }
  if (k0 != k1) {
    // positions every step by Simpson's rule on (cos psi, sin psi), psi being closed form
    const int n = std::clamp(static_cast<int>(std::ceil(len / kNodeStep - 1e-9)), 1, kMaxNodes);
    pc.step = len / n;
    pc.nodes.reserve(static_cast<std::size_t>(n) + 1);
    pc.nodes.push_back(pc.p0);
    auto heading = [&pc](double tau) {
      return pc.psi0 + pc.k0 * tau + (pc.k1 - pc.k0) * pc.len * SmootherIntegral(tau / pc.len);
    };
    for (int j = 0; j < n; ++j) {
      const double a = j * pc.step, m = a + 0.5 * pc.step, b = a + pc.step;
      const double pa = heading(a), pm = heading(m), pb = heading(b);
      const Eigen::Vector2d d(std::cos(pa) + 4.0 * std::cos(pm) + std::cos(pb),
                              std::sin(pa) + 4.0 * std::sin(pm) + std::sin(pb));
      pc.nodes.push_back(pc.nodes.back() + pc.step / 6.0 * d);
    }
  }
  pieces->push_back(std::move(pc));
}

WaypointPath::WaypointPath(const std::vector<Waypoint>& wps,
                           double default_speed,
                           const WaypointOptions& o,
                           std::size_t listed) {
  try {
    CheckWaypoints(wps, o);
    const LegPlan legs = Legs(wps, default_speed);
    const FilletPlan fillets = Fillets(legs, o);
    Horizontal horizontal = HorizontalGeometry(wps, legs, fillets, o);
    pieces_ = std::move(horizontal.pieces);
    length_ = horizontal.length;
    Vertical vertical = Grades(wps, legs, fillets, horizontal.s_mid, o);
    grades_ = std::move(vertical.grades);
    timings_ = TimeLaw(legs, vertical, horizontal.s_mid, length_, o);
    end_time_ = TimeAt(length_);
    legs_ = LegTimes(legs, horizontal.s_mid, vertical.window, o);
  } catch (const Violation& v) {
    // the JSON path: the list, a field of the trajectory, or waypoint i's field: listed waypoints,
    // then the survey's (named by their place)
    std::string path;
    if (v.waypoint == Violation::kNoWaypoint) {
      path = *v.field ? std::string("/") + v.field : listed > 0 ? "/waypoints" : "/survey";
    } else if (v.waypoint < listed) {
      path = "/waypoints/" + std::to_string(v.waypoint) + "/" + v.field;
    } else {
      path = "/survey (its waypoint " + std::to_string(v.waypoint - listed) + ", line " +
             std::to_string((v.waypoint - listed) / 2 + 1) + ")";
    }
    throw ConfigError("", path, v.value, v.rule, "trajectory");
  }
}

void WaypointPath::CheckWaypoints(const std::vector<Waypoint>& wps, const WaypointOptions& o) {
  constexpr std::size_t kList = Violation::kNoWaypoint;
  const std::size_t n = wps.size();
  if (n < 2) {
    throw Violation{
        kList, "", std::to_string(n) + " waypoint" + (n == 1 ? "" : "s"), "a mission needs at least two waypoints"};
  }
  if (n > kMaxMissionWaypoints) {
    throw Violation{kList,
                    "",
                    std::to_string(n) + " waypoints",
                    "a mission has at most " + std::to_string(kMaxMissionWaypoints) + " waypoints"};
  }
  if (o.end == MissionEnd::kContinue) {
    throw Violation{kList, "end", "\"continue\"", "a waypoint mission must say how it ends: hold | loiter | stop"};
  }
  if (!wps[0].leg.empty() || !std::isnan(wps[0].speed)) {
    throw Violation{
        0,
        wps[0].leg.empty() ? "speed" : "leg",
        wps[0].leg.empty() ? FormatNumber(wps[0].speed) : "\"" + wps[0].leg + "\"",
        "the first waypoint starts the mission: speed and leg belong to the legs ending at later waypoints"};
  }
}

// legs: horizontal length, heading, speed, name
WaypointPath::LegPlan WaypointPath::Legs(const std::vector<Waypoint>& wps, double default_speed) {
  const std::size_t m = wps.size() - 1;
  LegPlan l{std::vector<double>(m), std::vector<double>(m), std::vector<double>(m), std::vector<std::string>(m)};
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector3d d = wps[k + 1].at - wps[k].at;
    l.len[k] = std::hypot(d.x(), d.y());
    if (!(l.len[k] > 1e-6)) {
      throw Violation{k + 1,
                      "at",
                      "[" + FormatNumber(wps[k + 1].at.x()) + ", " + FormatNumber(wps[k + 1].at.y()) + ", " +
                          FormatNumber(wps[k + 1].at.z()) + "]",
                      "repeats waypoint " + std::to_string(k) +
                          " in north and east: consecutive waypoints must differ horizontally (a leg needs a heading)"};
    }
    l.psi[k] = std::atan2(d.y(), d.x());
    l.speed[k] = std::isnan(wps[k + 1].speed) ? default_speed : wps[k + 1].speed;
    l.names[k] = wps[k + 1].leg.empty() ? "leg" + std::to_string(k + 1) : wps[k + 1].leg;
    if (l.names[k] == "end") throw Violation{k + 1, "leg", "\"end\"", "\"end\" names the part after the last waypoint"};
    for (std::size_t j = 0; j < k; ++j) {
      if (l.names[j] == l.names[k]) {
        throw Violation{k + 1,
                        "leg",
                        "\"" + l.names[k] + "\"",
                        "leg names must be unique: the leg ending at waypoint " + std::to_string(j + 1) + " has it"};
      }
    }
  }
  // headings unwrapped along the path, so that fillets turn the short way
  for (std::size_t k = 1; k < m; ++k) l.psi[k] = l.psi[k - 1] + std::remainder(l.psi[k] - l.psi[k - 1], 2.0 * M_PI);
  return l;
}

// fillets at the interior waypoints: peak curvature, arc length, tangent distance, length; each
// leg must hold the tangent distances of both its ends
WaypointPath::FilletPlan WaypointPath::Fillets(const LegPlan& legs, const WaypointOptions& o) {
  const std::size_t m = legs.len.size(), n = m + 1;
  const std::vector<double>& psi = legs.psi;
  const double R = o.turn_radius, Lt = o.transition();
  FilletPlan f{std::vector<double>(n, 0.0),
               std::vector<double>(n, 0.0),
               std::vector<double>(n, 0.0),
               std::vector<double>(n, 0.0)};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double dpsi = psi[i] - psi[i - 1];
    if (std::abs(dpsi) > M_PI - 1e-6) {
      throw Violation{i,
                      "at",
                      FormatSignificant(std::abs(dpsi) * 180.0 / M_PI) + " deg turn",
                      "the path reverses at this waypoint: no fillet can join the legs (add a waypoint to one side)"};
    }
    if (std::abs(dpsi) < 1e-12) continue;
    const double sign = dpsi > 0 ? 1.0 : -1.0;
    double kp = 1.0 / R, la = 0.0;
    if (std::abs(dpsi) >= kp * Lt) {
      la = (std::abs(dpsi) - kp * Lt) / kp;
    } else {
      kp = std::abs(dpsi) / Lt;  // a small turn peaks below 1/R
    }
    f.kpeak[i] = sign * kp;
    f.arc[i] = la;
    f.length[i] = 2.0 * Lt + la;
    // the fillet from the origin at heading 0 ends at D = d (e_in + e_out), being symmetric
    std::vector<Piece> local;
    AddPiece(0.0, 0.0, 0.0, &local);
    AddPiece(Lt, 0.0, f.kpeak[i], &local);
    if (la > 0.0) AddPiece(la, f.kpeak[i], f.kpeak[i], &local);
    AddPiece(Lt, f.kpeak[i], 0.0, &local);
    Eigen::Vector2d D;
    double end_psi, kappa;
    GeometryOf(local, f.length[i], &D, &end_psi, &kappa);
    const Eigen::Vector2d sum(1.0 + std::cos(dpsi), std::sin(dpsi));
    f.tangent[i] = D.dot(sum) / sum.squaredNorm();
  }
  for (std::size_t k = 0; k < m; ++k) {
    if (f.tangent[k] + f.tangent[k + 1] > legs.len[k] + 1e-9) {
      throw Violation{k + 1,
                      "at",
                      FormatSignificant(legs.len[k]) + " m from waypoint " + std::to_string(k),
                      "turn_radius " + FormatNumber(R) + " m does not fit: the fillets at waypoints " +
                          std::to_string(k) + " and " + std::to_string(k + 1) + " need " +
                          FormatSignificant(f.tangent[k] + f.tangent[k + 1]) +
                          " m of this leg (lower turn_radius or turn_transition, or move the waypoint)"};
    }
  }
  return f;
}

// horizontal geometry: each leg's line re-anchored at its exact tangent point, then the fillet;
// after the end a line (hold, stop) or a turn into a circle (loiter)
WaypointPath::Horizontal WaypointPath::HorizontalGeometry(const std::vector<Waypoint>& wps,
                                                          const LegPlan& legs,
                                                          const FilletPlan& fillets,
                                                          const WaypointOptions& o) {
  const std::size_t m = legs.len.size(), n = m + 1;
  const double R = o.turn_radius, Lt = o.transition();
  const std::vector<double>& tangent = fillets.tangent;
  Horizontal h{{}, std::vector<double>(n, 0.0), 0.0};
  std::vector<Piece>& pieces = h.pieces;
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector2d e(std::cos(legs.psi[k]), std::sin(legs.psi[k]));
    Piece line{pieces.empty() ? 0.0 : pieces.back().s0 + pieces.back().len,
               legs.len[k] - tangent[k] - tangent[k + 1],
               0.0,
               0.0,
               legs.psi[k],
               wps[k].at.head<2>() + tangent[k] * e,
               0.0,
               {}};
    pieces.push_back(line);
    const std::size_t i = k + 1;
    const double s_end = line.s0 + line.len;
    if (i + 1 < n && fillets.length[i] > 0.0) {
      AddPiece(Lt, 0.0, fillets.kpeak[i], &pieces);
      if (fillets.arc[i] > 0.0) AddPiece(fillets.arc[i], fillets.kpeak[i], fillets.kpeak[i], &pieces);
      AddPiece(Lt, fillets.kpeak[i], 0.0, &pieces);
    }
    h.s_mid[i] = s_end + 0.5 * fillets.length[i];
  }
  h.length = h.s_mid[n - 1];
  pieces.push_back(Piece{h.length, 0.0, 0.0, 0.0, legs.psi[m - 1], wps[n - 1].at.head<2>(), 0.0, {}});
  if (o.end == MissionEnd::kLoiter) {
    const double k_loiter = (o.loiter_direction == WaypointOptions::Direction::kRight ? 1.0 : -1.0) / R;
    AddPiece(Lt, 0.0, k_loiter, &pieces);
    AddPiece(kInf, k_loiter, k_loiter, &pieces);
  } else {
    pieces.back().len = kInf;
  }
  return h;
}

// grades, checked against the path angle; joint windows and their fit; the grade pieces
WaypointPath::Vertical WaypointPath::Grades(const std::vector<Waypoint>& wps,
                                            const LegPlan& legs,
                                            const FilletPlan& fillets,
                                            const std::vector<double>& s_mid,
                                            const WaypointOptions& o) {
  const std::size_t m = legs.len.size(), n = m + 1;
  Vertical vt{std::vector<double>(m), std::vector<double>(n, 0.0), {}};
  std::vector<double>& g = vt.g;
  std::vector<double>& window = vt.window;
  for (std::size_t k = 0; k < m; ++k) {
    g[k] = (wps[k + 1].at.z() - wps[k].at.z()) / (s_mid[k + 1] - s_mid[k]);
    const double gamma = std::atan(std::abs(g[k])) * 180.0 / M_PI;
    if (gamma > o.max_path_angle_deg) {
      throw Violation{k + 1,
                      "at",
                      FormatSignificant(gamma) + " deg path angle",
                      "leg " + legs.names[k] + " climbs or dives steeper than max_path_angle_deg = " +
                          FormatNumber(o.max_path_angle_deg) + " (move the waypoint further or add one)"};
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) window[i] = std::max(fillets.length[i], o.depth_transition);
  if (g[m - 1] != 0.0) window[n - 1] = o.depth_transition;  // the end levels off at the last depth
  for (std::size_t k = 0; k < m; ++k) {
    const double need = 0.5 * (window[k] + window[k + 1]);
    if (need > s_mid[k + 1] - s_mid[k] + 1e-9) {
      throw Violation{k + 1,
                      "at",
                      FormatSignificant(s_mid[k + 1] - s_mid[k]) + " m leg",
                      "the joint windows at waypoints " + std::to_string(k) + " and " + std::to_string(k + 1) +
                          " need " + FormatSignificant(need) + " m of leg " + legs.names[k] +
                          " (the fillets, or depth_transition where longer): lower them or move the waypoint"};
    }
  }
  double s = 0.0, z = wps[0].at.z(), gb = g[0];
  for (std::size_t i = 1; i < n; ++i) {
    const double ga = (i + 1 < n) ? g[i] : 0.0;
    if (ga == gb) continue;
    const double w = window[i];
    const double a = s_mid[i] - 0.5 * w;
    vt.grades.push_back(Grade{s, a - s, z, gb, gb});
    z += gb * (a - s);
    vt.grades.push_back(Grade{a, w, z, gb, ga});
    z += w * 0.5 * (gb + ga);
    s = a + w;
    gb = ga;
  }
  vt.grades.push_back(Grade{s, kInf, z, gb, gb});
  return vt;
}

// the time law of the horizontal speed: each leg's U cos(gamma), blended from each joint window's start
std::vector<WaypointPath::Timing> WaypointPath::TimeLaw(const LegPlan& legs,
                                                        const Vertical& vertical,
                                                        const std::vector<double>& s_mid,
                                                        double length,
                                                        const WaypointOptions& o) {
  const std::size_t m = legs.len.size(), n = m + 1;
  const std::vector<double>& g = vertical.g;
  const std::vector<double>& window = vertical.window;
  const std::vector<double>& speed = legs.speed;
  std::vector<Timing> timings;
  std::vector<double> uh(m);
  for (std::size_t k = 0; k < m; ++k) uh[k] = speed[k] / std::sqrt(1.0 + g[k] * g[k]);
  double t = 0.0, s = 0.0, u = uh[0];
  auto hold_until = [&](double s_to) {
    timings.push_back(Timing{t, (s_to - s) / u, s, u, u});
    t += (s_to - s) / u;
    s = s_to;
  };
  auto blend = [&](double u_to, double dur) {
    timings.push_back(Timing{t, dur, s, u, u_to});
    t += dur;
    s += 0.5 * (u + u_to) * dur;
    u = u_to;
  };
  constexpr std::size_t kField = Violation::kNoWaypoint;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (uh[i] == u) continue;
    const double a = s_mid[i] - 0.5 * window[i];
    if (a < s - 1e-9) {
      throw Violation{kField,
                      "speed_transition",
                      FormatNumber(o.speed_transition),
                      "the speed change into leg " + legs.names[i - 1] + " is still going on at waypoint " +
                          std::to_string(i) +
                          ", where the next one starts: shorten speed_transition or lengthen the leg"};
    }
    hold_until(a);
    blend(uh[i], o.speed_transition);
  }
  if (s > length + 1e-9) {
    throw Violation{kField,
                    "speed_transition",
                    FormatNumber(o.speed_transition),
                    "the last speed change ends after the last waypoint: shorten speed_transition or lengthen the leg"};
  }
  if (o.end == MissionEnd::kStop) {
    hold_until(length);
    blend(0.0, o.stop_time);
    timings.push_back(Timing{t, kInf, s, 0.0, 0.0});
  } else {
    // after the end the path is level: the horizontal speed becomes the last leg's path speed,
    // from the start of the end's grade blend
    if (speed[m - 1] != u) {
      hold_until(std::max(s, length - 0.5 * window[n - 1]));
      blend(speed[m - 1], o.speed_transition);
    }
    timings.push_back(Timing{t, kInf, s, u, u});
  }
  return timings;
}

// the legs in time (the time law set); their straight parts lie between the joint windows
std::vector<Leg> WaypointPath::LegTimes(const LegPlan& legs,
                                        const std::vector<double>& s_mid,
                                        const std::vector<double>& window,
                                        const WaypointOptions& o) const {
  const std::size_t m = legs.len.size(), n = m + 1;
  std::vector<Leg> out;
  for (std::size_t k = 0; k < m; ++k) {
    Leg leg{legs.names[k], TimeAt(s_mid[k]), TimeAt(s_mid[k + 1]), 0.0, 0.0};
    leg.straight_t0 = TimeAt(s_mid[k] + 0.5 * window[k]);
    leg.straight_t1 = TimeAt(s_mid[k + 1] - 0.5 * window[k + 1]);
    out.push_back(leg);
  }
  Leg end{"end", end_time_, kInf, 0.0, 0.0};
  if (o.end != MissionEnd::kLoiter) {
    end.straight_t0 = TimeAt(length_ + 0.5 * window[n - 1]);
    end.straight_t1 = kInf;
  }
  out.push_back(end);
  return out;
}

double WaypointPath::TimeAt(double s) const {
  // the last timing that starts at or before s (timings are ordered in s as in t)
  std::size_t i = 0;
  while (i + 1 < timings_.size() && timings_[i + 1].s0 <= s) ++i;
  const Timing& tm = timings_[i];
  if (tm.u0 == tm.u1) return tm.u0 > 0.0 ? tm.t0 + (s - tm.s0) / tm.u0 : kInf;
  const double dist = 0.5 * (tm.u0 + tm.u1) * tm.dur;
  if (s >= tm.s0 + dist) return tm.u1 > 0.0 ? tm.t0 + tm.dur + (s - tm.s0 - dist) / tm.u1 : kInf;
  // inside a speed blend: s(tau) is increasing; bisection to round-off
  double lo = 0.0, hi = tm.dur;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * tm.dur; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double sm = tm.s0 + tm.u0 * mid + (tm.u1 - tm.u0) * tm.dur * SmootherIntegral(mid / tm.dur);
    (sm < s ? lo : hi) = mid;
  }
  return tm.t0 + 0.5 * (lo + hi);
}

void WaypointPath::Progress(double t, double* s, double* s_dot, double* s_ddot) const {
  auto it =
      std::upper_bound(timings_.begin(), timings_.end(), t, [](double tt, const Timing& tm) { return tt < tm.t0; });
  const Timing& tm = (it == timings_.begin()) ? timings_.front() : *(it - 1);
  const double tau = t - tm.t0;
  if (tm.u0 == tm.u1) {
    *s = tm.s0 + tm.u0 * tau;
    *s_dot = tm.u0;
    *s_ddot = 0.0;
    return;
  }
  const double x = std::clamp(tau / tm.dur, 0.0, 1.0);
  const double du = tm.u1 - tm.u0;
  *s = tm.s0 + tm.u0 * tau + du * tm.dur * SmootherIntegral(x);
  *s_dot = tm.u0 + du * Smoother(x);
  *s_ddot = du * SmootherRate(x) / tm.dur;
}

void WaypointPath::Geometry(double s, Eigen::Vector2d* p, double* psi, double* kappa) const {
  GeometryOf(pieces_, s, p, psi, kappa);
}

void WaypointPath::GeometryOf(
    const std::vector<Piece>& pieces, double s, Eigen::Vector2d* p, double* psi, double* kappa) {
  auto it = std::upper_bound(pieces.begin(), pieces.end(), s, [](double ss, const Piece& pc) { return ss < pc.s0; });
  const Piece& pc = (it == pieces.begin()) ? pieces.front() : *(it - 1);
  const double tau = s - pc.s0;
  if (pc.k0 == pc.k1) {
    // line or arc in closed form; for |k tau| small the chord is tau (cos, sin)(psi0 + k tau / 2) sinc(k tau / 2)
    const double w = pc.k0 * tau;
    *psi = pc.psi0 + w;
    *kappa = pc.k0;
    if (std::abs(w) > 1e-3) {
      const double r = 1.0 / pc.k0;
      *p = pc.p0 + Eigen::Vector2d(r * (std::sin(*psi) - std::sin(pc.psi0)), -r * (std::cos(*psi) - std::cos(pc.psi0)));
    } else {
      const double mid = pc.psi0 + 0.5 * w, c = tau * Sinc(0.5 * w);
      *p = pc.p0 + Eigen::Vector2d(std::cos(mid) * c, std::sin(mid) * c);
    }
    return;
  }
  const double dk = pc.k1 - pc.k0;
  auto heading = [&pc, dk](double tt) {
    return pc.psi0 + pc.k0 * tt + dk * pc.len * SmootherIntegral(std::clamp(tt / pc.len, 0.0, 1.0));
  };
  const int last = static_cast<int>(pc.nodes.size()) - 1;
  const int j = std::clamp(static_cast<int>(std::floor(tau / pc.step)), 0, last);
  const double a = j * pc.step, h = tau - a;
  *psi = heading(tau);
  *kappa = pc.k0 + dk * Smoother(std::clamp(tau / pc.len, 0.0, 1.0));
  if (h == 0.0) {
    *p = pc.nodes[static_cast<std::size_t>(j)];
    return;
  }
  const double pa = heading(a), pm = heading(a + 0.5 * h);
  *p = pc.nodes[static_cast<std::size_t>(j)] + h / 6.0 *
                                                   Eigen::Vector2d(std::cos(pa) + 4.0 * std::cos(pm) + std::cos(*psi),
                                                                   std::sin(pa) + 4.0 * std::sin(pm) + std::sin(*psi));
}

void WaypointPath::Depth(double s, double* z, double* g, double* g_s) const {
  auto it = std::upper_bound(grades_.begin(), grades_.end(), s, [](double ss, const Grade& gr) { return ss < gr.s0; });
  const Grade& gr = (it == grades_.begin()) ? grades_.front() : *(it - 1);
  const double tau = s - gr.s0;
  if (gr.g0 == gr.g1) {
    *z = gr.z0 + gr.g0 * tau;
    *g = gr.g0;
    *g_s = 0.0;
    return;
  }
  const double x = std::clamp(tau / gr.len, 0.0, 1.0), dg = gr.g1 - gr.g0;
  *z = gr.z0 + gr.g0 * tau + dg * gr.len * SmootherIntegral(x);
  *g = gr.g0 + dg * Smoother(x);
  *g_s = dg * SmootherRate(x) / gr.len;
}

void WaypointPath::Evaluate(double t, Reference* ref) const {
  double s, sd, sdd, psi, kappa, z, g, gs;
  Eigen::Vector2d p;
  Progress(t, &s, &sd, &sdd);
  Geometry(s, &p, &psi, &kappa);
  Depth(s, &z, &g, &gs);
  const double c = std::cos(psi), sn = std::sin(psi), sd2 = sd * sd;
  ref->position = Eigen::Vector3d(p.x(), p.y(), z);
  ref->velocity = Eigen::Vector3d(c * sd, sn * sd, g * sd);
  ref->acceleration = Eigen::Vector3d(c * sdd - sn * kappa * sd2, sn * sdd + c * kappa * sd2, g * sdd + gs * sd2);
  ref->heading = psi;
}

double WaypointPath::Heading(double t) const {
  double s, sd, sdd, psi, kappa;
  Eigen::Vector2d p;
  Progress(t, &s, &sd, &sdd);
  Geometry(s, &p, &psi, &kappa);
  return psi;
}

}  // namespace auv
