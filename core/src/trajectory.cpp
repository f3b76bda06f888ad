#include "auv/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "smootherstep.hpp"

namespace auv {
namespace {

// sin(a) / a, accurate near 0
double Sinc(double a) {
  if (std::abs(a) < 1e-4) return 1.0 - a * a / 6.0;
  return std::sin(a) / a;
}

}  // namespace

double TrajectorySegment::curvature() const {
  if (type == Type::kStraight) return 0.0;
  const double k = 1.0 / radius;
  return direction == Direction::kRight ? k : -k;
}

TrajectoryParams TrajectoryParams::Paper() {
  TrajectoryParams p;
  TrajectorySegment helix;
  helix.type = TrajectorySegment::Type::kHelix;
  helix.direction = TrajectorySegment::Direction::kRight;
  helix.radius = 50.0;
  helix.vertical_rate = 0.1;
  helix.duration = 900.0;
  TrajectorySegment line;
  line.type = TrajectorySegment::Type::kStraight;
  line.duration = 1300.0;
  line.blend = 100.0;
  p.segments = {helix, line};
  return p;
}

std::vector<Waypoint> TrajectoryParams::MissionWaypoints() const {
  std::vector<Waypoint> w = waypoints;
  const std::vector<Waypoint> s = survey.Expand();
  if (!w.empty() && !s.empty()) {
    Waypoint first = s.front();
    first.leg = "to_survey";
    w.push_back(first);
    w.insert(w.end(), s.begin() + 1, s.end());
  } else if (!s.empty()) {
    w = s;
  }
  return w;
}

void TrajectoryParams::Validate() const {
  TrajectoryParams copy = *this;
  CheckFieldRules(copy, "trajectory");
  if (is_mission()) {
    if (!segments.empty()) {
      throw ConfigError("",
                        "/segments",
                        std::to_string(segments.size()) + " segments",
                        "give either segments or a waypoint mission (waypoints, survey), not both",
                        "trajectory");
    }
    return;  // the mission's own rules are checked by building it (WaypointPath)
  }
  if (segments.empty()) {
    throw ConfigError(
        "", "/segments", "[]", "must hold at least one segment (or give waypoints or a survey)", "trajectory");
  }
  if (mission.end != MissionEnd::kContinue) {
    throw ConfigError("",
                      "/end",
                      std::string("\"") + kMissionEndNames[static_cast<int>(mission.end)] + "\"",
                      "segments end by continuing their last segment (\"continue\"); hold, loiter and stop need a "
                      "waypoint mission",
                      "trajectory");
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const TrajectorySegment& s = segments[i];
    const std::string at = "/segments/" + std::to_string(i);
    if (!(std::abs(s.vertical_rate) < speed)) {
      throw ConfigError("",
                        at + "/vertical_rate",
                        FormatNumber(s.vertical_rate),
                        "|vertical_rate| must be < speed = " + FormatNumber(speed),
                        "trajectory");
    }
    if (s.type == TrajectorySegment::Type::kStraight && s.angle_deg != 0.0) {
      throw ConfigError(
          "", at + "/angle_deg", FormatNumber(s.angle_deg), "a straight segment has no turn angle", "trajectory");
    }
    if (s.duration == 0.0 && (s.type == TrajectorySegment::Type::kStraight || s.angle_deg == 0.0)) {
      throw ConfigError("", at + "/duration", "0", "must be > 0 (or give angle_deg for a turn or helix)", "trajectory");
    }
    if (s.duration > 0.0 && s.angle_deg != 0.0) {
      throw ConfigError("",
                        at + "/angle_deg",
                        FormatNumber(s.angle_deg),
                        "give either duration or angle_deg, not both",
                        "trajectory");
    }
  }
}

Trajectory::Trajectory(const TrajectoryParams& params) : params_(params) {
  params_.Validate();
  if (params_.is_mission()) {
    path_ = std::make_shared<const WaypointPath>(
        params_.MissionWaypoints(), params_.speed, params_.mission, params_.waypoints.size());
    legs_ = path_->legs();
    end_time_ = path_->end_time();
    return;
  }
  const double U = params_.speed;
  double t = 0.0;
  Eigen::Vector3d p = params_.start;
  double psi = params_.heading_deg * M_PI / 180.0;
  double k_prev = params_.segments.front().curvature();
  double v_prev = params_.segments.front().vertical_rate;

  for (std::size_t i = 0; i < params_.segments.size(); ++i) {
    const TrajectorySegment& s = params_.segments[i];
    const double k = s.curvature(), vz = s.vertical_rate;
    double duration = s.duration;
    if (duration == 0.0) {
      const double uh = std::sqrt(U * U - vz * vz);
      duration = (s.angle_deg * M_PI / 180.0) / (uh * std::abs(k));
    }
    const double blend = (i == 0) ? 0.0 : s.blend;
    Leg leg{s.name.empty() ? "segment" + std::to_string(i + 1) : s.name, t, t + duration, t + duration, t + duration};
    if (s.type == TrajectorySegment::Type::kStraight) leg.straight_t0 = t + blend;
    for (const Leg& other : legs_) {
      if (other.name == leg.name) {
        throw ConfigError("",
                          "/segments/" + std::to_string(i) + "/name",
                          "\"" + leg.name + "\"",
                          "leg names must be unique: an earlier segment has it",
                          "trajectory");
      }
    }
    if (leg.name == "end") {
      throw ConfigError("",
                        "/segments/" + std::to_string(i) + "/name",
                        "\"end\"",
                        "\"end\" names the part after the last segment",
                        "trajectory");
    }
    legs_.push_back(leg);
    if (blend > duration) {
      throw ConfigError("",
                        "/segments/" + std::to_string(i) + "/blend",
                        FormatNumber(blend),
                        "must be <= the segment duration " + FormatSignificant(duration),
                        "trajectory");
    }
    if (blend > 0.0) {
      Phase ph{t, t + blend, true, k_prev, k, v_prev, vz, p, psi, {}};
      // integrate the blend once: nodes of (x, y, psi) evenly spaced by at most kNodeStep
      const int n = static_cast<int>(std::ceil(blend / kNodeStep - 1e-9));
      const double h = blend / n;
      std::array<double, 3> st{p.x(), p.y(), psi};
      ph.nodes.reserve(n + 1);
      ph.nodes.push_back(st);
      for (int j = 0; j < n; ++j) {
        const double ta = t + j * h;
        std::array<double, 3> next;
        Integrate(ph, ta, st, ta + h, &next);
        st = next;
        ph.nodes.push_back(st);
      }
      p = Eigen::Vector3d(st[0], st[1], BlendZ(ph, t + blend));
      psi = st[2];
      phases_.push_back(std::move(ph));
      t += blend;
    }
    if (duration > blend) {
      Phase ph{t, t + duration - blend, false, k, k, vz, vz, p, psi, {}, std::sin(psi), std::cos(psi)};
      double sn, cs;
      PositionHeading(ph, ph.t1, &p, &psi, &sn, &cs);
      phases_.push_back(std::move(ph));
      t += duration - blend;
    }
    k_prev = k;
    v_prev = vz;
  }
  end_time_ = t;
  const bool straight_end = k_prev == 0.0;
  legs_.push_back(Leg{"end",
                      t,
                      std::numeric_limits<double>::infinity(),
                      straight_end ? t : 0.0,
                      straight_end ? std::numeric_limits<double>::infinity() : 0.0});
  // beyond the last segment its rates continue
  phases_.push_back(Phase{t,
                          std::numeric_limits<double>::infinity(),
                          false,
                          k_prev,
                          k_prev,
                          v_prev,
                          v_prev,
                          p,
                          psi,
                          {},
                          std::sin(psi),
                          std::cos(psi)});
}

Trajectory::Rates Trajectory::RatesAt(const Phase& ph, double t) const {
  if (!ph.blend) return Rates{ph.k0, ph.vz0, 0.0, 0.0};
  const double b = ph.t1 - ph.t0;
  const double x = std::clamp((t - ph.t0) / b, 0.0, 1.0);
  const double s = Smoother(x), ds = SmootherRate(x) / b;
  return Rates{
      ph.k0 + (ph.k1 - ph.k0) * s, ph.vz0 + (ph.vz1 - ph.vz0) * s, (ph.vz1 - ph.vz0) * ds, (ph.k1 - ph.k0) * ds};
}

// one RK4 step of (x, y, psi)' = (U_h cos psi, U_h sin psi, U_h kappa(t)) over [t_from, t_to]
void Trajectory::Integrate(const Phase& ph,
                           double t_from,
                           const std::array<double, 3>& s_from,
                           double t_to,
                           std::array<double, 3>* s_to) const {
  const double U = params_.speed;
  auto f = [&](double tt, const std::array<double, 3>& s, std::array<double, 3>* d) {
    const Rates r = RatesAt(ph, tt);
    const double uh = std::sqrt(U * U - r.vz * r.vz);
    (*d)[0] = uh * std::cos(s[2]);
    (*d)[1] = uh * std::sin(s[2]);
    (*d)[2] = uh * r.kappa;
  };
  const double h = t_to - t_from;
  std::array<double, 3> k1, k2, k3, k4, tmp;
  f(t_from, s_from, &k1);
  for (int i = 0; i < 3; ++i) tmp[i] = s_from[i] + 0.5 * h * k1[i];
  f(t_from + 0.5 * h, tmp, &k2);
  for (int i = 0; i < 3; ++i) tmp[i] = s_from[i] + 0.5 * h * k2[i];
  f(t_from + 0.5 * h, tmp, &k3);
  for (int i = 0; i < 3; ++i) tmp[i] = s_from[i] + h * k3[i];
  f(t_to, tmp, &k4);
  for (int i = 0; i < 3; ++i) (*s_to)[i] = s_from[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

// z in a blend, in closed form: z0 + v0 tau + (v1 - v0) b I(tau / b)
double Trajectory::BlendZ(const Phase& ph, double t) const {
  const double b = ph.t1 - ph.t0, tau = t - ph.t0;
  return ph.p0.z() + ph.vz0 * tau + (ph.vz1 - ph.vz0) * b * SmootherIntegral(std::clamp(tau / b, 0.0, 1.0));
}

const Trajectory::Phase& Trajectory::PhaseAt(double t) const {
  // phases are few: the first phase whose end lies beyond t
  for (const Phase& ph : phases_) {
    if (t < ph.t1) return ph;
  }
  return phases_.back();
}

void Trajectory::PositionHeading(
    const Phase& ph, double t, Eigen::Vector3d* p, double* psi, double* sn, double* cs) const {
  if (ph.blend) {
    const double b = ph.t1 - ph.t0;
    const int n = static_cast<int>(ph.nodes.size()) - 1;
    const double h = b / n;
    const int j = std::clamp(static_cast<int>(std::floor((t - ph.t0) / h)), 0, n);
    std::array<double, 3> s;
    const double t_node = ph.t0 + j * h;
    if (t == t_node) {
      s = ph.nodes[j];  // on a node (a step of length 0 would return it unchanged)
    } else {
      Integrate(ph, t_node, ph.nodes[j], t, &s);
    }
    *p = Eigen::Vector3d(s[0], s[1], BlendZ(ph, t));
    *psi = s[2];
    *sn = std::sin(*psi);
    *cs = std::cos(*psi);
    return;
  }
  // steady segment in closed form: x = x0 + (U_h / w)(sin psi - sin psi0), y = y0 - (U_h / w)(cos psi - cos psi0);
  // for |w tau| small, the integral of cos(psi0 + w s) over [0, tau] is tau cos(psi0 + w tau / 2) sinc(w tau / 2)
  const double U = params_.speed;
  const double uh = std::sqrt(U * U - ph.vz0 * ph.vz0);
  const double w = uh * ph.k0;
  const double tau = t - ph.t0;
  *psi = ph.psi0 + w * tau;
  *sn = std::sin(*psi);
  *cs = std::cos(*psi);
  if (std::abs(w * tau) > 1e-3) {
    const double rw = uh / w;
    *p = ph.p0 + Eigen::Vector3d(rw * (*sn - ph.sin_psi0), -rw * (*cs - ph.cos_psi0), ph.vz0 * tau);
  } else {
    const double half = 0.5 * w * tau;
    const double mid = ph.psi0 + half;
    const double sc = tau * Sinc(half);
    *p = ph.p0 + Eigen::Vector3d(uh * std::cos(mid) * sc, uh * std::sin(mid) * sc, ph.vz0 * tau);
  }
}

double Trajectory::Heading(double t) const {
  if (path_) return path_->Heading(t);
  Eigen::Vector3d p;
  double psi, sn, cs;
  PositionHeading(PhaseAt(t), t, &p, &psi, &sn, &cs);
  return psi;
}

void Trajectory::Evaluate(double t, Reference* ref) const {
  if (path_) {
    path_->Evaluate(t, ref);
    return;
  }
  const Phase& ph = PhaseAt(t);
  double psi, s, c;
  PositionHeading(ph, t, &ref->position, &psi, &s, &c);
  const Rates r = RatesAt(ph, t);
  const double U = params_.speed;
  const double uh = std::sqrt(U * U - r.vz * r.vz);
  const double uh_dot = -r.vz * r.vz_dot / uh;
  const double psi_dot = uh * r.kappa;
  ref->velocity = Eigen::Vector3d(uh * c, uh * s, r.vz);
  ref->acceleration = Eigen::Vector3d(uh_dot * c - uh * psi_dot * s, uh_dot * s + uh * psi_dot * c, r.vz_dot);
  ref->heading = psi;
}

}  // namespace auv
