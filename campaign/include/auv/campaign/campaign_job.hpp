#pragma once
/// @file campaign_job.hpp
/// A campaign (configs/campaigns/*.json): labelled controller + gains entries evaluated on one
/// generated scenario set, every entry on every scenario (common random numbers), summarised per
/// entry and metric with bootstrap intervals and compared in pairs.

#include <memory>
#include <string>
#include <vector>

#include "auv/campaign/statistics.hpp"
#include "auv/controller_registry.hpp"
#include "auv/eval/evaluate.hpp"
#include "auv/eval/scenario_set.hpp"
#include "auv/gains.hpp"
#include "auv/metrics.hpp"

namespace auv::campaign {

/// One labelled controller with its gains, as the file gives it.
struct EntrySpec {
  std::string label, controller, gains;

  void VisitFields(FieldVisitor& v) {
    v.Text("label", &label, "name of the entry in rows, summaries and figures", Presence::kRequired);
    v.Text("controller", &controller, "the controller (a name of the controller registry)", Presence::kRequired);
    v.Text("gains", &gains, "gains file (relative to the campaign; default: the controller's built-in gains)");
  }
};

/// The summary's statistics.
struct StatisticsSpec {
  int bootstrap_resamples{1000};
  double confidence{0.95};
  double cvar_alpha{0.9};
  int seed{1};

  BootstrapOptions Options() const {
    return {bootstrap_resamples, confidence, cvar_alpha, static_cast<std::uint64_t>(seed)};
  }
  void VisitFields(FieldVisitor& v) {
    v.Field("bootstrap_resamples", &bootstrap_resamples, Closed(10, 100000), "-", "bootstrap resamples per interval");
    v.Field("confidence", &confidence, Open(0.0, 1.0), "-", "two-sided level of every interval");
    v.Field("cvar_alpha", &cvar_alpha, Rule{0.0, 1.0, false, true}, "-", "CVaR: mean of the worst (1 - alpha)");
    v.Field("seed", &seed, Closed(0, 2147483647), "-", "seed of the bootstrap");
  }
};

/// The campaign file, as written.
struct CampaignFile {
  std::string name, description;
  std::vector<EntrySpec> entries;
  eval::ScenarioSetSpec scenarios;
  std::vector<std::string> metrics{"e_l", "e_b", "E_2", "L2_tau1", "L2_tau23"};
  StatisticsSpec statistics;

  void VisitFields(FieldVisitor& v) {
    v.Text("name", &name, "output stem: NAME.rows.csv, NAME.json, NAME.md", Presence::kRequired);
    v.Text("description", &description, "free text");
    v.Objects("entries", &entries, "Campaign entry (`entries/N`)", "the labelled controllers", Presence::kRequired);
    v.Object("scenarios",
             &scenarios,
             "Scenario set (`scenarios`)",
             "listed and generated scenarios, each run by every entry",
             Presence::kRequired);
    v.Texts("metrics", &metrics, "metrics summarised (of the metrics table; every one is in the rows)");
    v.Object("statistics", &statistics, "Campaign statistics (`statistics`)", "bootstrap and CVaR settings");
  }
};

/// A labelled controller with its gains: an entry of the campaign's evaluation.
using Entry = eval::Entry;

/// A resolved campaign: entries with their gains, the scenarios, the summarised metrics.
struct Campaign {
  CampaignFile file;
  std::string name, description, source, text;
  std::string command;  // the command that ran it, for the summary ("": `auvtune campaign SOURCE`)
  std::vector<Entry> entries;
  std::vector<eval::SetScenario> scenarios;
  std::vector<const MetricInfo*> metrics;
  BootstrapOptions bootstrap;

  /// Runs: every entry on every scenario; run r is scenario r / entries, entry r % entries.
  long runs() const { return static_cast<long>(scenarios.size() * entries.size()); }
};

/// Reads and resolves a campaign file; throws ConfigError (file, JSON path, value, rule).
Campaign LoadCampaign(const std::string& path);
Campaign ParseCampaign(const std::string& text, const std::string& display_name, const std::string& base_dir);

/// Markdown tables of the campaign file (for `auvtune fields`).
std::string FieldReferenceMarkdown();

}  // namespace auv::campaign
