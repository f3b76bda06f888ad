// `auvtune evaluate`: gains files scored on a tuning job's training and validation sets exactly as
// `tune` scores its own (the job's normalizers, constraints and divergence penalty), or flown on a
// scenario set exactly as a campaign flies its entries (rows, summary with intervals).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "auv/campaign/campaign_job.hpp"
#include "auv/campaign/campaign_run.hpp"
#include "auv/campaign/summary.hpp"
#include "auv/config_io.hpp"
#include "auv/io/files.hpp"
#include "auv/io/json.hpp"
#include "auv/parallel.hpp"
#include "auv/report/campaign_report.hpp"
#include "auv/report/tune_report.hpp"
#include "auv/tuner/tune.hpp"
#include "auv/tuner/tune_job.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

namespace fs = std::filesystem;

struct EvaluateArgs {
  std::vector<std::string> gains;
  std::string job;
  std::string scenarios;
  std::string report;
  std::string markdown;
  std::string rows;
  int jobs{0};
  bool progress{false};
  bool quiet{false};
};

// a label per gains file: its name without ".gains.json" / ".json", made unique
std::vector<std::string> Labels(const std::vector<std::string>& files) {
  std::vector<std::string> out;
  std::set<std::string> used{"start"};
  for (const std::string& f : files) {
    std::string stem = fs::path(f).filename().string();
    for (const char* ext : {".gains.json", ".json"}) {
      const std::string e(ext);
      if (stem.size() > e.size() && stem.compare(stem.size() - e.size(), e.size(), e) == 0) {
        stem.resize(stem.size() - e.size());
        break;
      }
    }
    for (char& c : stem) {
      if (c == ',' || c == '"' || c == ' ' || c == '\n' || c == '\r') c = '_';
    }
    if (stem.empty()) stem = "gains";
    std::string label = stem;
    for (int k = 2; !used.insert(label).second; ++k) label = stem + "_" + std::to_string(k);
    out.push_back(label);
  }
  return out;
}

void WriteOutputs(const EvaluateArgs& a, const std::string& json, const std::string& md) {
  if (!a.report.empty()) io::WriteOutput(a.report, json);
  if (!a.markdown.empty()) io::WriteOutput(a.markdown, md);
}

// on a tuning job's sets, as tune scores them
int OnJob(const EvaluateArgs& a) {
  const tuner::TuneJob job = tuner::LoadTuneJob(a.job);
  const std::vector<std::string> labels = Labels(a.gains);
  std::vector<tuner::LabelledGains> gains;
  for (std::size_t i = 0; i < a.gains.size(); ++i) {
    std::shared_ptr<const Gains> g;
    try {
      g = LoadGains(*job.controller, a.gains[i]);
      MakeController(*job.controller, g, job.training.front().scenario);
    } catch (const ConfigError& e) {
      throw ConfigError(a.gains[i],
                        e.path(),
                        e.value(),
                        e.rule() + " (gains of the job's controller, " + job.controller->name + ", are scored)");
    }
    gains.push_back({labels[i], g, a.gains[i]});
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Progress progress("evaluate " + job.name, ShowProgress(a.progress, a.quiet));
  const std::vector<tuner::ScenarioRun> start_runs = tuner::RunGains(job, *job.start_gains, job.training, a.jobs);
  const tuner::TuneObjective objective(job, a.jobs, start_runs);
  const std::vector<tuner::GainsEvaluation> evaluations =
      tuner::EvaluateGains(job, objective, start_runs, gains, a.jobs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string md = report::EvaluateMarkdown(job, evaluations);
  WriteOutputs(a, report::EvaluateReportJson(job, objective.normalizers(), evaluations, wall).Dump(2) + "\n", md);
  std::cout << md;
  bool diverged = false;
  for (std::size_t i = 1; i < evaluations.size(); ++i) {
    diverged = diverged || evaluations[i].training_value.failed > 0 || evaluations[i].validation_value.failed > 0;
  }
  return diverged ? kExitDiverged : 0;
}

// on a scenario set, as a campaign of the gains files flies it
int OnScenarios(const EvaluateArgs& a) {
  const std::string set_text = io::ReadTextFile(a.scenarios, "the scenario set");
  const io::Json set = io::ParseJson(set_text, a.scenarios);
  const std::vector<std::string> labels = Labels(a.gains);
  io::Json doc = io::Json::Object();
  doc["name"] = io::Json("evaluate");
  doc["description"] =
      io::Json("`auvtune evaluate` of " + std::to_string(a.gains.size()) + " gains file(s) on " + a.scenarios + ".");
  doc["entries"] = io::Json::Array();
  for (std::size_t i = 0; i < a.gains.size(); ++i) {
    const ControllerType& type = ControllerOfGainsFile(a.gains[i]);
    doc["entries"].Push(io::Json::Object({{"label", io::Json(labels[i])},
                                          {"controller", io::Json(type.name)},
                                          {"gains", io::Json(fs::absolute(a.gains[i]).lexically_normal().string())}}));
  }
  doc["scenarios"] = set;
  campaign::Campaign c;
  try {
    c = campaign::ParseCampaign(doc.Dump(1), a.scenarios, fs::path(a.scenarios).parent_path().string());
  } catch (const ConfigError& e) {
    // the set's own errors are located in the set file (its paths under /scenarios)
    const std::string prefix = "/scenarios";
    const std::string path = e.path().rfind(prefix, 0) == 0 ? e.path().substr(prefix.size()) : e.path();
    throw ConfigError(a.scenarios, path.empty() ? "/" : path, e.value(), e.rule());
  }
  c.command = "auvtune evaluate --scenarios " + a.scenarios;
  for (const std::string& g : a.gains) c.command += " " + g;
  const auto t0 = std::chrono::steady_clock::now();
  std::string rows_text = a.rows.empty() ? "" : campaign::RowsPreamble(c);
  std::vector<campaign::Row> rows;
  campaign::RunOptions opt;
  opt.jobs = a.jobs;
  if (ShowProgress(a.progress, a.quiet)) {
    opt.progress = [](long done, long total) {
      std::fprintf(stderr, "\revaluate: %ld/%ld runs   ", done, total);
      std::fflush(stderr);
    };
  }
  campaign::RunCampaign(c, 0, opt, [&](const campaign::Row& r) {
    if (!a.rows.empty()) rows_text += campaign::FormatRow(c, r);
    rows.push_back(r);
  });
  if (opt.progress) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const campaign::CampaignSummary summary = campaign::Summarize(c, rows);
  const std::string md = report::CampaignMarkdown(c, summary);
  if (!a.rows.empty()) io::WriteOutput(a.rows, rows_text);
  WriteOutputs(a, report::CampaignJson(c, summary, wall, ResolveThreads(a.jobs)).Dump(2) + "\n", md);
  std::cout << md;
  for (const campaign::Row& r : rows) {
    if (!r.completed()) return kExitDiverged;
  }
  return 0;
}

int Evaluate(const EvaluateArgs& a) {
  if (a.job.empty() == a.scenarios.empty()) {
    throw ConfigError("", "--job", a.job.empty() ? "(none)" : a.job, "give exactly one of --job and --scenarios");
  }
  if (!a.rows.empty() && !a.job.empty()) {
    throw ConfigError("", "--rows", a.rows, "rows are written for --scenarios; a job's runs are in --report");
  }
  for (const auto& [option, path] : {std::pair<const char*, const std::string*>{"--report", &a.report},
                                     {"--md", &a.markdown},
                                     {"--rows", &a.rows}}) {
    io::CheckOutputPath(option, *path);
  }
  std::vector<std::pair<std::string, std::string>> inputs = {{"--job", a.job}, {"--scenarios", a.scenarios}};
  for (const std::string& g : a.gains) inputs.emplace_back("gains", g);
  io::CheckDistinctPaths({{"--report", a.report}, {"--md", a.markdown}, {"--rows", a.rows}}, inputs);
  return a.job.empty() ? OnScenarios(a) : OnJob(a);
}

}  // namespace

Command AddEvaluateCommand(CLI::App& app) {
  auto a = std::make_shared<EvaluateArgs>();
  Arguments args = AddSubcommand(app,
                                 "evaluate",
                                 "Score gains files on a tuning job's training and validation sets as tune scores its "
                                 "own, or fly them on a scenario set as a campaign does");
  args.Positionals("gains", &a->gains, "Gains JSON files (each names its controller)")
      .Option("--job", &a->job, "Tuning job: score on its training and validation sets, with its objective")
      .Option("--scenarios",
              &a->scenarios,
              "Scenario set JSON file (`scenarios` and/or `generated`, as in a campaign): rows and a summary")
      .Option("--report", &a->report, "Write the JSON report here")
      .Option("--md", &a->markdown, "Write the Markdown summary here (it is also printed)")
      .Option("--rows", &a->rows, "With --scenarios: write the rows (one per run, as a campaign's) here")
      .Option("--jobs,-j", &a->jobs, "Worker threads (0: one per core)");
  AddProgressFlags(&args, &a->progress, &a->quiet);
  return {args.app(), [a] {
            if (a->jobs < 0) throw ConfigError("", "--jobs", std::to_string(a->jobs), "must be an integer >= 0");
            return Evaluate(*a);
          }};
}

}  // namespace auv::app
