#pragma once
/// @file metrics.hpp
/// The performance indices of a run (SPEC 8), accumulated one control step at a time, and the one
/// table that names them: every report, table, tuning objective, constraint and `check` takes
/// metric names, units and meanings from MetricTable().

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "auv/fields.hpp"
#include "auv/waypoint_path.hpp"

namespace auv {

/// Evaluation windows. Windows are closed intervals [lo, hi] of simulation time. The track
/// metrics (cross-track, along-track, depth) cover the samples of `track_window` that lie in the
/// legs named by `track_legs` (all legs when empty), on their straight parts only if
/// `track_straight_only`.
struct MetricsConfig {
  Eigen::Vector2d e_l_window{1900.0, 2200.0};  // s, straight-line window for e_l
  Eigen::Vector2d e_b_window{450.0, 650.0};    // s, spiral window for e_b
  double settle_band{0.5};                     // m, settling time: last exit from |e| <= band
  Eigen::Vector2d track_window{0.0, 1e9};      // s, times of the track metrics
  std::vector<std::string> track_legs;         // legs of the track metrics; empty: every leg
  bool track_straight_only{false};             // only the legs' straight parts

  /// Throws ConfigError unless lo < hi for both windows and the band is positive.
  void Validate() const;

  void VisitFields(FieldVisitor& v) {
    v.Field("e_l_window", &e_l_window, NonNegative(), "s", "[lo, hi] window of e_l (max |e| on the straight line)");
    v.Field("e_b_window", &e_b_window, NonNegative(), "s", "[lo, hi] window of e_b (max |e| on the spiral)");
    v.Field("settle_band",
            &settle_band,
            Positive(),
            "m",
            "settling time = last sample with |e| above this band; time_outside_band counts the samples above it");
    v.Field("track_window", &track_window, NonNegative(), "s", "[lo, hi] times of the track metrics");
    v.Texts("track_legs",
            &track_legs,
            "names of the legs (segments or waypoint legs, or \"end\") of the track metrics; empty: all");
    v.Flag("track_straight_only",
           &track_straight_only,
           "track metrics on the legs' straight parts only (no turns, blends or joint windows)");
  }
};

/// The metrics, one X(name, unit, decimals, paper, meaning) per line: `decimals` is the precision
/// of tables, `paper` marks the five indices of the paper's Tables 1 and 2. All are lower-is-better.
#define AUV_METRICS(X)                                                                                            \
  X(e_l, "m", 4, true, "max |e| over the e_l window (the paper's straight-line window)")                          \
  X(e_b, "m", 4, true, "max |e| over the e_b window (the paper's spiral window)")                                 \
  X(E_2, "m", 4, true, "RMS of |e| over the whole run")                                                           \
  X(L2_tau1, "N", 2, true, "RMS of tau_1")                                                                        \
  X(L2_tau23, "N m", 2, true, "RMS of sqrt(tau_2^2 + tau_3^2)")                                                   \
  X(max_error, "m", 3, false, "max |e| over the run")                                                             \
  X(final_error, "m", 4, false, "|e| at the last sample")                                                         \
  X(settling_time,                                                                                                \
    "s",                                                                                                          \
    1,                                                                                                            \
    false,                                                                                                        \
    "time of the last sample with |e| above metrics/settle_band (the first sample if none; null: still "          \
    "outside at the end)")                                                                                        \
  X(cross_track_rms, "m", 4, false, "RMS of the horizontal error across the path heading (track metrics window)") \
  X(cross_track_max, "m", 4, false, "max |cross-track error| (track metrics window)")                             \
  X(along_track_rms, "m", 4, false, "RMS of the horizontal error along the path heading (track metrics window)")  \
  X(along_track_max, "m", 4, false, "max |along-track error| (track metrics window)")                             \
  X(depth_error_rms, "m", 4, false, "RMS of z - z_d (track metrics window)")                                      \
  X(depth_error_max, "m", 4, false, "max |z - z_d| (track metrics window)")                                       \
  X(time_outside_band, "-", 3, false, "fraction of the samples with |e| above metrics/settle_band")               \
  X(L2_tau2, "N m", 2, false, "RMS of tau_2 (pitch moment effort)")                                               \
  X(L2_tau3, "N m", 2, false, "RMS of tau_3 (yaw moment effort)")                                                 \
  X(energy, "kJ", 2, false, "propulsion energy proxy: integral of |tau_1 u| dt")                                  \
  X(sat_thrust, "-", 3, false, "fraction of the samples with the thrust command beyond its range")                \
  X(sat_pitch_fin, "-", 3, false, "fraction of the samples with the stern planes at an angle or rate limit")      \
  X(sat_yaw_fin, "-", 3, false, "fraction of the samples with the rudders at an angle or rate limit")

/// Metrics of one run (units in MetricTable()). A window with no sample gives NaN (reported as null).
struct Metrics {
#define AUV_METRIC_MEMBER(name, unit, decimals, paper, doc) double name{0};
  AUV_METRICS(AUV_METRIC_MEMBER)
#undef AUV_METRIC_MEMBER
  long samples{0};  // number of samples
};

/// The track metrics of one leg (all of its samples; NaN for a leg the run did not reach).
struct LegMetrics {
  std::string name;
  double t0{0}, t1{0};  // s, the leg's times
  long samples{0};
  double cross_track_rms{0}, cross_track_max{0}, along_track_rms{0}, along_track_max{0};
  double depth_error_rms{0}, depth_error_max{0};

  /// The fields (for the binary form of run records).
  void VisitFields(FieldVisitor& v) {
    v.Text("name", &name, "the leg");
    v.Field("t0", &t0, OrUnset(AnyFinite()), "s", "start of the leg");
    v.Field("t1", &t1, OrUnset(AnyFinite()), "s", "end of the leg");
    v.Field("samples", &samples, NonNegative(), "-", "samples in the leg");
    v.Field("cross_track_rms", &cross_track_rms, OrUnset(AnyFinite()), "m", "RMS cross-track error");
    v.Field("cross_track_max", &cross_track_max, OrUnset(AnyFinite()), "m", "max |cross-track error|");
    v.Field("along_track_rms", &along_track_rms, OrUnset(AnyFinite()), "m", "RMS along-track error");
    v.Field("along_track_max", &along_track_max, OrUnset(AnyFinite()), "m", "max |along-track error|");
    v.Field("depth_error_rms", &depth_error_rms, OrUnset(AnyFinite()), "m", "RMS depth error");
    v.Field("depth_error_max", &depth_error_max, OrUnset(AnyFinite()), "m", "max |depth error|");
  }
};

/// One metric of the table.
struct MetricInfo {
  const char* name;
  const char* unit;
  int decimals;  // precision in tables
  bool paper;    // one of the paper's five indices
  const char* doc;
  double Metrics::*member;

  double Of(const Metrics& m) const { return m.*member; }
};

/// Every metric, in report order.
const std::vector<MetricInfo>& MetricTable();
/// The metric of that name, or nullptr.
const MetricInfo* FindMetric(std::string_view name);
/// "e_l, e_b, ..." (for messages); `paper_only`: the paper's five.
std::string MetricNames(bool paper_only = false);

/// Throws ConfigError ("/track_legs/N") unless every name of config.track_legs is one of `legs`.
void CheckTrackLegs(const MetricsConfig& config, const std::vector<Leg>& legs);

/// One sample of a run: time, position error eta_1 - eta_1d, path heading, surge speed, applied input.
struct MetricSample {
  double t{0};                                     // s
  Eigen::Vector3d error{Eigen::Vector3d::Zero()};  // m, NED
  double heading{0};                               // rad, psi_ref
  double u{0};                                     // m/s
  Eigen::Vector3d tau{Eigen::Vector3d::Zero()};    // N, N m, N m
};

/// Streaming accumulator; Add() is allocation-free and called once per control step.
class MetricsAccumulator {
 public:
  /// `legs`: the trajectory's (for the track window and the per-leg metrics); `period`: the
  /// sample spacing (s), for the energy integral.
  MetricsAccumulator(const MetricsConfig& config, const std::vector<Leg>& legs = {}, double period = 0.0);
  /// CAUTION: hot loop. One sample.
  void Add(const MetricSample& s);
  /// CAUTION: hot loop. A sample with only the error norm known (no track metrics, no energy).
  void Add(double t, double error_norm, const Eigen::Vector3d& tau);
  /// CAUTION: hot loop. Whether each actuator is saturated at this sample (once per Add).
  void AddSaturation(bool thrust, bool pitch_fin, bool yaw_fin) {
    sat_[0] += thrust;
    sat_[1] += pitch_fin;
    sat_[2] += yaw_fin;
  }
  Metrics Result() const;
  /// The per-leg track metrics, in leg order.
  std::vector<LegMetrics> LegResults() const;

 private:
  struct Track {
    long n{0};
    double sum_c2{0}, sum_a2{0}, sum_d2{0}, max_c{0}, max_a{0}, max_d{0};
    void Add(double c, double a, double d);
    /// The six track metrics into `out` (Metrics or LegMetrics); NaN without samples.
    template <class Out>
    void Fill(Out* out) const {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const double count = n > 0 ? static_cast<double>(n) : nan;
      out->cross_track_rms = std::sqrt(sum_c2 / count);
      out->along_track_rms = std::sqrt(sum_a2 / count);
      out->depth_error_rms = std::sqrt(sum_d2 / count);
      out->cross_track_max = n > 0 ? max_c : nan;
      out->along_track_max = n > 0 ? max_a : nan;
      out->depth_error_max = n > 0 ? max_d : nan;
    }
  };
  void AddNorm(double t, double e, const Eigen::Vector3d& tau);

  MetricsConfig config_;
  std::vector<Leg> legs_;
  std::vector<Eigen::Vector2d> track_;  // time intervals of the track metrics, in order
  std::vector<Track> leg_tracks_;
  Track track_all_;
  std::size_t leg_cursor_{0}, track_cursor_{0};
  double period_{0}, energy_{0};
  long outside_{0};
  double sum_e2_{0}, sum_tau1_{0}, sum_tau23_{0}, sum_tau2_{0}, sum_tau3_{0};
  double max_el_{-1}, max_eb_{-1}, max_e_{0}, last_e_{0};
  double last_outside_{-1};  // s, last time |e| > band; -1: never
  double first_t_{0};
  bool any_outside_{false};
  long n_{0};
  long sat_[3]{0, 0, 0};  // samples with each actuator saturated
};

}  // namespace auv
