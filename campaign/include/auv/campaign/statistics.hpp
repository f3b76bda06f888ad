#pragma once
/// @file statistics.hpp
/// The statistics of a campaign: location and tail summaries of one metric over many runs, each
/// with a seeded percentile-bootstrap confidence interval, and paired comparisons of two entries
/// on the same scenarios (common random numbers).

#include <cstdint>
#include <vector>

namespace auv::campaign {

/// A statistic and its bootstrap confidence interval [lo, hi] (NaN without data).
struct Interval {
  double value{0}, lo{0}, hi{0};
};

/// How the intervals are made.
struct BootstrapOptions {
  int resamples{1000};      // bootstrap resamples
  double confidence{0.95};  // two-sided level of each interval
  double cvar_alpha{0.9};   // CVaR: mean of the worst (1 - alpha) fraction
  std::uint64_t seed{1};    // of the resampling (xoshiro256**)
};

/// The quantile p of sorted values (linear interpolation between order statistics, "type 7").
double Quantile(const std::vector<double>& sorted, double p);
/// CVaR_alpha of sorted values: the mean of the largest ceil((1 - alpha) n) values (all metrics
/// are lower-is-better, so the largest are the worst).
double Cvar(const std::vector<double>& sorted, double alpha);

/// The distribution-free interval of the p-quantile of the population that `sorted` (n values,
/// ascending) is a sample of, from its order statistics: [x_(l), x_(u)] (1-based) with
/// P(x_(l) <= xi_p <= x_(u)) = F(u - 1) - F(l - 1) >= confidence, F the CDF of Binomial(n, p), l
/// the largest rank with F(l - 1) <= alpha / 2 and u the smallest with F(u - 1) >= 1 - alpha / 2.
/// A bound no rank reaches (too few values for an extreme quantile: the p99 of 50 runs has no
/// upper bound) is NaN: no interval is claimed there. The value is Quantile(sorted, p).
Interval QuantileInterval(const std::vector<double>& sorted, double p, double confidence);

/// One metric over the runs of one entry. Mean and CVaR carry percentile-bootstrap intervals; the
/// median, p90 and p99 distribution-free order-statistic intervals (QuantileInterval); the worst
/// value none (lo, hi NaN: a sample's maximum bounds nothing from above, and a bootstrap of it
/// never covers the population's).
struct MetricSummary {
  long n{0};  // finite values
  Interval mean, median, p90, p99, worst, cvar;
};
/// The summary of `values` (non-finite values are left out).
MetricSummary Summarize(const std::vector<double>& values, const BootstrapOptions& o);

/// The fraction of true values, with its bootstrap interval. For a rate (divergences, failures) use
/// ClopperPearson: a percentile bootstrap of 0 hits in n gives [0, 0].
Interval Proportion(const std::vector<bool>& hits, const BootstrapOptions& o);

/// I_x(a, b) = P(X <= x) for X ~ Beta(a, b), a, b > 0 (Lentz's continued fraction).
double BetaCdf(double x, double a, double b);
/// The exact (Clopper-Pearson) interval of a binomial rate: `k` successes in `n` trials, two-sided
/// at `confidence`: lo = B^-1(alpha/2; k, n - k + 1) (0 when k = 0), hi = B^-1(1 - alpha/2; k + 1,
/// n - k) (1 when k = n), alpha = 1 - confidence. Covers the true rate with probability at least
/// `confidence` for every n, unlike a normal or bootstrap interval near 0 and 1. n = 0: NaN.
Interval ClopperPearson(long k, long n, double confidence);
/// The one-sided Clopper-Pearson upper bound: the rate is at most this with probability at least
/// `confidence` (0 of 3,000 at 0.95: 1 - 0.05^(1/3000) = 0.0998 %).
double ClopperPearsonUpper(long k, long n, double confidence);
/// The Wilson score interval of a proportion `p` of `n` trials, two-sided at `confidence` (for win
/// rates, where a tie counts one half, so the count need not be an integer).
Interval Wilson(double p, long n, double confidence);

/// Entry a against entry b on the same scenarios: pairs where both values are finite.
struct PairedSummary {
  long n{0};
  Interval win_rate;           // fraction of pairs with a < b (a tie counts one half); Wilson interval
  Interval median_difference;  // median of a - b (negative: a better)
};
PairedSummary SummarizePaired(const std::vector<double>& a, const std::vector<double>& b, const BootstrapOptions& o);

}  // namespace auv::campaign
