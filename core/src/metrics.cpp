#include "auv/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auv {

const std::vector<MetricInfo>& MetricTable() {
  static const std::vector<MetricInfo> table = {
#define AUV_METRIC_INFO(name, unit, decimals, paper, doc) {#name, unit, decimals, paper, doc, &Metrics::name},
      AUV_METRICS(AUV_METRIC_INFO)
#undef AUV_METRIC_INFO
  };
  return table;
}

const MetricInfo* FindMetric(std::string_view name) {
  for (const MetricInfo& m : MetricTable()) {
    if (name == m.name) return &m;
  }
  return nullptr;
}

std::string MetricNames(bool paper_only) {
  std::string s;
  for (const MetricInfo& m : MetricTable()) {
    if (!paper_only || m.paper) s += (s.empty() ? "" : ", ") + std::string(m.name);
  }
  return s;
}

void MetricsConfig::Validate() const {
  MetricsConfig copy = *this;
  CheckFieldRules(copy, "metrics");
  if (!(e_l_window[0] < e_l_window[1])) {
    throw ConfigError("",
                      "/e_l_window",
                      "[" + FormatNumber(e_l_window[0]) + ", " + FormatNumber(e_l_window[1]) + "]",
                      "window must satisfy lo < hi",
                      "metrics");
  }
  if (!(track_window[0] < track_window[1])) {
    throw ConfigError("",
                      "/track_window",
                      "[" + FormatNumber(track_window[0]) + ", " + FormatNumber(track_window[1]) + "]",
                      "window must satisfy lo < hi",
                      "metrics");
  }
  if (!(e_b_window[0] < e_b_window[1])) {
    throw ConfigError("",
                      "/e_b_window",
                      "[" + FormatNumber(e_b_window[0]) + ", " + FormatNumber(e_b_window[1]) + "]",
                      "window must satisfy lo < hi",
                      "metrics");
  }
}

void CheckTrackLegs(const MetricsConfig& config, const std::vector<Leg>& legs) {
  for (std::size_t i = 0; i < config.track_legs.size(); ++i) {
    const std::string& name = config.track_legs[i];
    bool found = false;
    std::string known;
    for (const Leg& l : legs) {
      found = found || l.name == name;
      known += (known.empty() ? "" : ", ") + l.name;
    }
    if (!found) {
      throw ConfigError("",
                        "/track_legs/" + std::to_string(i),
                        "\"" + name + "\"",
                        "names no leg; the legs are: " + known,
                        "metrics");
    }
  }
}

void MetricsAccumulator::Track::Add(double c, double a, double d) {
  ++n;
  sum_c2 += c * c;
  sum_a2 += a * a;
  sum_d2 += d * d;
  max_c = std::max(max_c, std::abs(c));
  max_a = std::max(max_a, std::abs(a));
  max_d = std::max(max_d, std::abs(d));
}

MetricsAccumulator::MetricsAccumulator(const MetricsConfig& config, const std::vector<Leg>& legs, double period)
    : config_(config), legs_(legs), leg_tracks_(legs.size()), period_(period) {
  config_.Validate();
  CheckTrackLegs(config_, legs_);
  // the track intervals: the chosen legs (or their straight parts) within track_window; without
  // legs, the window alone
  const double lo = config_.track_window[0], hi = config_.track_window[1];
  if (legs_.empty()) {
    track_.emplace_back(lo, hi);
    return;
  }
  for (const Leg& l : legs_) {
    const bool chosen =
        config_.track_legs.empty() ||
        std::find(config_.track_legs.begin(), config_.track_legs.end(), l.name) != config_.track_legs.end();
    if (!chosen) continue;
    const double a = std::max(lo, config_.track_straight_only ? l.straight_t0 : l.t0);
    const double b = std::min(hi, config_.track_straight_only ? l.straight_t1 : l.t1);
    if (a < b) track_.emplace_back(a, b);
  }
}

void MetricsAccumulator::Add(const MetricSample& s) {
  AddNorm(s.t, s.error.norm(), s.tau);
  const double c = std::cos(s.heading), sn = std::sin(s.heading);
  const double along = c * s.error.x() + sn * s.error.y();
  const double cross = -sn * s.error.x() + c * s.error.y();
  const double depth = s.error.z();
  energy_ += std::abs(s.tau[0] * s.u) * period_;
  // legs and track intervals advance with time (samples come in time order); a leg is [t0, t1)
  while (leg_cursor_ + 1 < legs_.size() && s.t >= legs_[leg_cursor_].t1) ++leg_cursor_;
  if (!legs_.empty() && s.t >= legs_[leg_cursor_].t0) leg_tracks_[leg_cursor_].Add(cross, along, depth);
  constexpr double kTol = 1e-9;
  while (track_cursor_ < track_.size() && s.t > track_[track_cursor_][1] + kTol) ++track_cursor_;
  if (track_cursor_ < track_.size() && s.t >= track_[track_cursor_][0] - kTol) track_all_.Add(cross, along, depth);
}

void MetricsAccumulator::Add(double t, double e, const Eigen::Vector3d& tau) { AddNorm(t, e, tau); }

void MetricsAccumulator::AddNorm(double t, double e, const Eigen::Vector3d& tau) {
  // sample times are k * period; a tiny tolerance keeps window ends inclusive
  constexpr double kTol = 1e-9;
  if (n_ == 0) first_t_ = t;
  ++n_;
  sum_e2_ += e * e;
  sum_tau1_ += tau[0] * tau[0];
  sum_tau23_ += tau[1] * tau[1] + tau[2] * tau[2];
  sum_tau2_ += tau[1] * tau[1];
  sum_tau3_ += tau[2] * tau[2];
  if (e > max_e_) max_e_ = e;
  if (t >= config_.e_l_window[0] - kTol && t <= config_.e_l_window[1] + kTol && e > max_el_) max_el_ = e;
  if (t >= config_.e_b_window[0] - kTol && t <= config_.e_b_window[1] + kTol && e > max_eb_) max_eb_ = e;
  if (e > config_.settle_band) {
    ++outside_;
    any_outside_ = true;
    last_outside_ = t;
  }
  last_e_ = e;
}

Metrics MetricsAccumulator::Result() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Metrics m;
  m.samples = n_;
  if (n_ == 0) {
    m.e_l = m.e_b = m.E_2 = m.L2_tau1 = m.L2_tau23 = m.max_error = m.final_error = m.settling_time = nan;
    m.sat_thrust = m.sat_pitch_fin = m.sat_yaw_fin = nan;
    m.cross_track_rms = m.cross_track_max = m.along_track_rms = m.along_track_max = nan;
    m.depth_error_rms = m.depth_error_max = m.time_outside_band = m.L2_tau2 = m.L2_tau3 = m.energy = nan;
    return m;
  }
  const double n = static_cast<double>(n_);
  m.e_l = max_el_ < 0 ? nan : max_el_;
  m.e_b = max_eb_ < 0 ? nan : max_eb_;
  m.E_2 = std::sqrt(sum_e2_ / n);
  m.L2_tau1 = std::sqrt(sum_tau1_ / n);
  m.L2_tau23 = std::sqrt(sum_tau23_ / n);
  m.max_error = max_e_;
  m.final_error = last_e_;
  m.L2_tau2 = std::sqrt(sum_tau2_ / n);
  m.L2_tau3 = std::sqrt(sum_tau3_ / n);
  m.time_outside_band = static_cast<double>(outside_) / n;
  m.energy = energy_ / 1000.0;
  track_all_.Fill(&m);
  m.sat_thrust = static_cast<double>(sat_[0]) / n;
  m.sat_pitch_fin = static_cast<double>(sat_[1]) / n;
  m.sat_yaw_fin = static_cast<double>(sat_[2]) / n;
  // settling time: the last sample outside the band; never settled if the last sample is outside
  if (!any_outside_) {
    m.settling_time = first_t_;
  } else if (last_e_ > config_.settle_band) {
    m.settling_time = nan;
  } else {
    m.settling_time = last_outside_;
  }
  return m;
}

std::vector<LegMetrics> MetricsAccumulator::LegResults() const {
  std::vector<LegMetrics> out;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Track& tr = leg_tracks_[i];
    LegMetrics l{legs_[i].name, legs_[i].t0, legs_[i].t1, tr.n};
    tr.Fill(&l);
    out.push_back(l);
  }
  return out;
}

}  // namespace auv
