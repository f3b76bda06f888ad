#pragma once
/// @file paired.hpp
/// Paired comparison over a suite's scenarios: for each pair of labels and each metric, on how many
/// scenarios one is lower (better) than the other, and the median of the paired differences, so
/// that "A tracks better than B" is answered over the suite rather than on one scenario.

#include <string>
#include <vector>

#include "auv/eval/suite_run.hpp"
#include "auv/io/json.hpp"

namespace auv::report {

/// One metric of one pair (a, b) over the scenarios where both ran and both values exist.
struct PairedMetric {
  std::string metric;
  int scenarios{0};              // pairs counted
  int a_better{0}, b_better{0};  // a < b, b < a (every metric is lower-is-better)
  int ties{0};                   // a == b
  double median_difference{0};   // median of a - b (NaN when no pair)
};

struct PairedComparison {
  std::string a, b;  // labels
  std::vector<PairedMetric> metrics;
};

/// The labels in order of first appearance, and every pair of them (a before b).
std::vector<std::string> SuiteLabels(const eval::CompareResult& result);
std::vector<PairedComparison> PairedComparisons(const eval::CompareResult& result);

/// The paired comparisons as a report (kind "paired"; deterministic, no stamps) and as Markdown.
io::Json PairedJson(const std::string& suite, const eval::CompareResult& result);
std::string PairedMarkdown(const std::string& suite, const eval::CompareResult& result);

}  // namespace auv::report
