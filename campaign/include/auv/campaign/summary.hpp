#pragma once
/// @file summary.hpp
/// The summary of a campaign's rows: per entry, the divergence rate and each summarised metric
/// over its completed runs; per pair of entries, the paired statistics on the scenarios both
/// completed. Deterministic given the rows and the bootstrap seed.

#include <string>
#include <vector>

#include "auv/campaign/campaign_run.hpp"
#include "auv/campaign/statistics.hpp"

namespace auv::campaign {

struct EntrySummary {
  std::string label;
  long runs{0}, completed{0};
  Interval divergence_rate;            // exact (Clopper-Pearson) interval at the campaign's confidence
  std::vector<MetricSummary> metrics;  // parallel to Campaign::metrics
};

struct PairSummary {
  std::string a, b;
  std::vector<PairedSummary> metrics;  // parallel to Campaign::metrics
};

struct CampaignSummary {
  long runs{0};
  std::vector<EntrySummary> entries;
  std::vector<PairSummary> pairs;
};

/// `rows` must be every run of the campaign, in order.
CampaignSummary Summarize(const Campaign& c, const std::vector<Row>& rows);

/// values[entry][scenario] of a metric; NaN where the run diverged.
std::vector<std::vector<double>> MetricByEntry(const Campaign& c, const std::vector<Row>& rows, const MetricInfo& m);

}  // namespace auv::campaign
