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
__extension__ typedef unsigned __int128 U128;  // GCC and clang; __extension__: not ISO C++, said so
std::size_t Index(Rng* rng, std::size_t n) {
  return static_cast<std::size_t>((static_cast<U128>(rng->Next()) * n) >> 64);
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
  s.mean = FromReplicates(point[0], &reps[0], o.confidence);
  s.cvar = FromReplicates(point[5], &reps[5], o.confidence);
  s.median = QuantileInterval(x, 0.5, o.confidence);
  s.p90 = QuantileInterval(x, 0.9, o.confidence);
  s.p99 = QuantileInterval(x, 0.99, o.confidence);
  s.worst = {point[4], kNaN, kNaN};
  return s;
}

Interval QuantileInterval(const std::vector<double>& sorted, double p, double confidence) {
  const std::size_t n = sorted.size();
  Interval out{Quantile(sorted, p), kNaN, kNaN};
  if (n == 0 || !(p > 0.0 && p < 1.0)) return out;
  const double alpha = 1.0 - confidence, nd = static_cast<double>(n);
  // F(k) = P(B <= k), B ~ Binomial(n, p), summed term by term in log space
  const double log_p = std::log(p), log_q = std::log1p(-p), log_n = std::lgamma(nd + 1.0);
  double cdf = 0.0;  // F(k - 1) at the top of the loop for rank k
  for (std::size_t k = 1; k <= n; ++k) {
    // rank k: F(k - 1) = P(B <= k - 1)
    const double j = static_cast<double>(k - 1);
    cdf += std::exp(log_n - std::lgamma(j + 1.0) - std::lgamma(nd - j + 1.0) + j * log_p + (nd - j) * log_q);
    const double f = std::min(cdf, 1.0);
    if (f <= alpha / 2.0) out.lo = sorted[k - 1];  // the largest rank l with F(l - 1) <= alpha / 2
    if (f >= 1.0 - alpha / 2.0) {                  // the smallest rank u with F(u - 1) >= 1 - alpha / 2
      out.hi = sorted[k - 1];
      break;
    }
  }
  return out;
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

namespace {

// the continued fraction of I_x(a, b) (modified Lentz), for x < (a + 1) / (a + b + 2)
double BetaFraction(double x, double a, double b) {
  constexpr double kTiny = 1e-300, kEps = 1e-16;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // even step
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    f *= d * c;
    // odd step
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    f *= step;
    if (std::abs(step - 1.0) < kEps) break;
  }
  return f;
}

// the x with I_x(a, b) = q, by bisection (I_x is increasing in x): 200 halvings reach the double
double BetaQuantile(double q, double a, double b) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (BetaCdf(mid, a, b) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// the standard normal quantile, by bisection on Phi(z) = erfc(-z / sqrt 2) / 2
double NormalQuantile(double q) {
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double BetaCdf(double x, double a, double b) {
  if (!(x > 0.0)) return 0.0;
  if (!(x < 1.0)) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaFraction(x, a, b) / a;
  return 1.0 - front * BetaFraction(1.0 - x, b, a) / b;  // the symmetry I_x(a, b) = 1 - I_{1-x}(b, a)
}

Interval ClopperPearson(long k, long n, double confidence) {
  if (n <= 0 || k < 0 || k > n) return {kNaN, kNaN, kNaN};
  const double alpha = 1.0 - confidence;
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  Interval out;
  out.value = kd / nd;
  out.lo = k == 0 ? 0.0 : BetaQuantile(alpha / 2.0, kd, nd - kd + 1.0);
  out.hi = k == n ? 1.0 : BetaQuantile(1.0 - alpha / 2.0, kd + 1.0, nd - kd);
  return out;
}

double ClopperPearsonUpper(long k, long n, double confidence) {
  if (n <= 0 || k < 0 || k > n) return kNaN;
  if (k == n) return 1.0;
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  return BetaQuantile(confidence, kd + 1.0, nd - kd);
}

Interval Wilson(double p, long n, double confidence) {
  if (n <= 0 || !(p >= 0.0 && p <= 1.0)) return {kNaN, kNaN, kNaN};
  const double z = NormalQuantile(1.0 - (1.0 - confidence) / 2.0), nd = static_cast<double>(n);
  const double z2n = z * z / nd;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / nd + z2n / (4.0 * nd));
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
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
  std::vector<double> r(d.size()), median_reps;
  for (int k = 0; k < o.resamples; ++k) {
    for (double& v : r) v = d[Index(&rng, d.size())];
    median_reps.push_back(Median(r));
  }
  // a rate: the Wilson score interval (the count of wins may hold halves, for ties)
  s.win_rate = Wilson(win(d), s.n, o.confidence);
  s.median_difference = FromReplicates(Median(d), &median_reps, o.confidence);
  return s;
}

}  // namespace auv::campaign
