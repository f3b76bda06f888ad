#include "auv/campaign/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auv/random.hpp"

namespace auv::campaign {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// a uniform index in [0, n) from 64 random bits (Lemire's multiply-shift; the bias is below 2^-40
// for any n a campaign has)
std::size_t Index(Rng* rng, std::size_t n) {
  return static_cast<std::size_t>((static_cast<unsigned __int128>(rng->Next()) * n) >> 64);
}

// the percentile interval of bootstrap replicates around `value`
Interval FromReplicates(double value, std::vector<double>* reps, double confidence) {
  if (reps->empty() || !std::isfinite(value)) return {value, kNaN, kNaN};
  std::sort(reps->begin(), reps->end());
  const double tail = 0.5 * (1.0 - confidence);
  return {value, Quantile(*reps, tail), Quantile(*reps, 1.0 - tail)};
}

double Mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? kNaN : s / static_cast<double>(x.size());
}

double Median(std::vector<double> x) {
  if (x.empty()) return kNaN;
  std::sort(x.begin(), x.end());
  return Quantile(x, 0.5);
}

}  // namespace

double Quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double Cvar(const std::vector<double>& sorted, double alpha) {
  if (sorted.empty()) return kNaN;
  const double n = static_cast<double>(sorted.size());
  const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((1.0 - alpha) * n - 1e-9)));
  double s = 0.0;
  for (std::size_t i = sorted.size() - k; i < sorted.size(); ++i) s += sorted[i];
  return s / static_cast<double>(k);
}

MetricSummary Summarize(const std::vector<double>& values, const BootstrapOptions& o) {
  std::vector<double> x;
  for (double v : values) {
    if (std::isfinite(v)) x.push_back(v);
  }
  MetricSummary s;
  s.n = static_cast<long>(x.size());
  std::sort(x.begin(), x.end());
  auto stats = [&o](const std::vector<double>& sorted, double out[6]) {
    out[0] = Mean(sorted);
    out[1] = Quantile(sorted, 0.5);
    out[2] = Quantile(sorted, 0.9);
    out[3] = Quantile(sorted, 0.99);
    out[4] = sorted.empty() ? kNaN : sorted.back();
    out[5] = Cvar(sorted, o.cvar_alpha);
  };
  double point[6];
  stats(x, point);
  std::vector<double> reps[6];
  if (!x.empty()) {
    Rng rng(o.seed);
    std::vector<double> r(x.size());
    double rep[6];
    for (int b = 0; b < o.resamples; ++b) {
      for (double& v : r) v = x[Index(&rng, x.size())];
      std::sort(r.begin(), r.end());
      stats(r, rep);
      for (int k = 0; k < 6; ++k) reps[k].push_back(rep[k]);
    }
  }
  Interval* out[6] = {&s.mean, &s.median, &s.p90, &s.p99, &s.worst, &s.cvar};
  for (int k = 0; k < 6; ++k) *out[k] = FromReplicates(point[k], &reps[k], o.confidence);
  return s;
}

Interval Proportion(const std::vector<bool>& hits, const BootstrapOptions& o) {
  if (hits.empty()) return {kNaN, kNaN, kNaN};
  const std::size_t n = hits.size();
  long count = 0;
  for (bool h : hits) count += h;
  const double p = static_cast<double>(count) / static_cast<double>(n);
  Rng rng(o.seed);
  std::vector<double> reps;
  for (int b = 0; b < o.resamples; ++b) {
    long c = 0;
    for (std::size_t i = 0; i < n; ++i) c += hits[Index(&rng, n)];
    reps.push_back(static_cast<double>(c) / static_cast<double>(n));
  }
  return FromReplicates(p, &reps, o.confidence);
}

PairedSummary SummarizePaired(const std::vector<double>& a, const std::vector<double>& b, const BootstrapOptions& o) {
  std::vector<double> d;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i])) d.push_back(a[i] - b[i]);
  }
  PairedSummary s;
  s.n = static_cast<long>(d.size());
  if (d.empty()) {
    s.win_rate = s.median_difference = {kNaN, kNaN, kNaN};
    return s;
  }
  auto win = [](const std::vector<double>& x) {
    double w = 0.0;
    for (double v : x) w += v < 0.0 ? 1.0 : (v == 0.0 ? 0.5 : 0.0);
    return w / static_cast<double>(x.size());
  };
  Rng rng(o.seed);
  std::vector<double> r(d.size()), win_reps, median_reps;
  for (int k = 0; k < o.resamples; ++k) {
    for (double& v : r) v = d[Index(&rng, d.size())];
    win_reps.push_back(win(r));
    median_reps.push_back(Median(r));
  }
  s.win_rate = FromReplicates(win(d), &win_reps, o.confidence);
  s.median_difference = FromReplicates(Median(d), &median_reps, o.confidence);
  return s;
}

}  // namespace auv::campaign
