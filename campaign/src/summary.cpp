#include "auv/campaign/summary.hpp"

#include <limits>
#include <stdexcept>

#include "auv/parallel.hpp"

namespace auv::campaign {

std::vector<std::vector<double>> MetricByEntry(const Campaign& c, const std::vector<Row>& rows, const MetricInfo& m) {
  std::vector<std::vector<double>> v(c.entries.size(),
                                     std::vector<double>(c.scenarios.size(), std::numeric_limits<double>::quiet_NaN()));
  for (const Row& r : rows) {
    if (r.outcome == Outcome::kCompleted) v[r.entry][r.scenario_index] = m.Of(r.metrics);
  }
  return v;
}

CampaignSummary Summarize(const Campaign& c, const std::vector<Row>& rows) {
  if (static_cast<long>(rows.size()) != c.runs()) {
    throw std::invalid_argument("campaign summary: " + std::to_string(rows.size()) + " rows of " +
                                std::to_string(c.runs()) + " runs");
  }
  CampaignSummary s;
  s.runs = c.runs();
  std::vector<std::vector<std::vector<double>>> values;  // [metric][entry][scenario]
  for (const MetricInfo* m : c.metrics) values.push_back(MetricByEntry(c, rows, *m));
  const std::size_t n_e = c.entries.size(), n_m = c.metrics.size();
  for (std::size_t e = 0; e < n_e; ++e) {
    EntrySummary es;
    es.label = c.entries[e].label;
    for (const Row& r : rows) {
      if (r.entry != static_cast<int>(e)) continue;
      ++es.runs;
      es.completed += r.outcome == Outcome::kCompleted;
    }
    // a rate: the exact binomial interval (a bootstrap of 0 divergences in n would give [0, 0])
    es.divergence_rate = ClopperPearson(es.runs - es.completed, es.runs, c.bootstrap.confidence);
    es.metrics.resize(n_m);
    s.entries.push_back(es);
  }
  for (std::size_t a = 0; a < n_e; ++a) {
    for (std::size_t b = a + 1; b < n_e; ++b)
      s.pairs.push_back(PairSummary{c.entries[a].label, c.entries[b].label, std::vector<PairedSummary>(n_m)});
  }
  // the bootstrap of every (entry, metric) and (pair, metric) on the cores, each into its own slot
  std::vector<std::pair<std::size_t, std::size_t>> pair_index;
  for (std::size_t a = 0; a < n_e; ++a) {
    for (std::size_t b = a + 1; b < n_e; ++b) pair_index.emplace_back(a, b);
  }
  const std::size_t single = n_e * n_m;
  ParallelFor(static_cast<int>(single + pair_index.size() * n_m), 0, [&](int task) {
    const std::size_t t = static_cast<std::size_t>(task);
    if (t < single) {
      const std::size_t e = t / n_m, k = t % n_m;
      s.entries[e].metrics[k] = campaign::Summarize(values[k][e], c.bootstrap);
    } else {
      const std::size_t p = (t - single) / n_m, k = (t - single) % n_m;
      const auto [a, b] = pair_index[p];
      s.pairs[p].metrics[k] = SummarizePaired(values[k][a], values[k][b], c.bootstrap);
    }
  });
  return s;
}

}  // namespace auv::campaign
