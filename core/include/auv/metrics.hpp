#pragma once
/// @file metrics.hpp
/// The paper's performance indices (SPEC 8), accumulated one control step at a time.

#include <Eigen/Core>

#include "auv/fields.hpp"

namespace auv {

/// Evaluation windows. Windows are closed intervals [lo, hi] of simulation time.
struct MetricsConfig {
  Eigen::Vector2d e_l_window{1900.0, 2200.0};  // s, straight-line window for e_l
  Eigen::Vector2d e_b_window{450.0, 650.0};    // s, spiral window for e_b
  double settle_band{0.5};                     // m, settling time: last exit from |e| <= band

  /// Throws ConfigError unless lo < hi for both windows and the band is positive.
  void Validate() const;

  template <class V>
  void VisitFields(V& v) {
    v.Field("e_l_window", &e_l_window, NonNegative(), "s", "[lo, hi] window of e_l (max |e| on the straight line)");
    v.Field("e_b_window", &e_b_window, NonNegative(), "s", "[lo, hi] window of e_b (max |e| on the spiral)");
    v.Field("settle_band", &settle_band, Positive(), "m", "settling time = last sample with |e| above this band");
  }
};

/// Metrics of one run (m, N, N m, s). A window with no sample gives NaN (reported as null).
struct Metrics {
  double e_l{0};          // m, max |e| over the e_l window
  double e_b{0};          // m, max |e| over the e_b window
  double E_2{0};          // m, RMS of |e| over the whole run
  double L2_tau1{0};      // N, RMS of tau_1
  double L2_tau23{0};     // N m, RMS of sqrt(tau_2^2 + tau_3^2)
  double max_error{0};    // m, max |e| over the run
  double final_error{0};  // m, |e| at the last sample
  double settling_time{0};  // s, time of the last sample with |e| > settle_band (first sample if none; NaN: still outside at the end)
  long samples{0};        // number of samples
};

/// Streaming accumulator; Add() is allocation-free and called once per control step.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const MetricsConfig& config);
  /// CAUTION: hot loop. One sample: time (s), position-error norm (m), applied input.
  void Add(double t, double error_norm, const Eigen::Vector3d& tau);
  Metrics Result() const;

 private:
  MetricsConfig config_;
  double sum_e2_{0}, sum_tau1_{0}, sum_tau23_{0};
  double max_el_{-1}, max_eb_{-1}, max_e_{0}, last_e_{0};
  double last_outside_{-1};  // s, last time |e| > band; -1: never
  double first_t_{0};
  bool any_outside_{false};
  long n_{0};
};

}  // namespace auv
