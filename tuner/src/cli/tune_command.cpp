// `auvtune tune`: search a controller's gains for a tuning job (NLopt), with checkpoints and resume.

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "auv/file_io.hpp"
#include "auv/tuner/tune.hpp"
#include "auv/tuner/tune_job.hpp"
#include "cli/command.hpp"

namespace auv::cli {
namespace {

constexpr int kExitInterrupted = 130;

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

struct TuneArgs {
  std::string job;
  std::string out{"results/tuned"};
  std::string resume;
  std::string checkpoint;
  int jobs{0};
  int stop_after{0};
  bool progress{false};
  bool quiet{false};
};

std::string Duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s >= 60) {
    std::snprintf(buf, sizeof(buf), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%.0fs", s);
  }
  return buf;
}

int Tune(const TuneArgs& a) {
  namespace fs = std::filesystem;
  const TuneJob job = LoadTuneJob(a.job);  // every rule is checked before any simulation
  if (!fs::is_directory(a.out)) {
    const fs::path parent = fs::path(a.out).parent_path();
    if (!parent.empty() && !fs::is_directory(parent)) {
      throw ConfigError("", "--out", a.out, "the folder " + parent.string() + " does not exist");
    }
    fs::create_directory(a.out);
  }
  const std::string stem = (fs::path(a.out) / job.name).string();
  const std::string checkpoint = a.checkpoint.empty() ? stem + ".checkpoint.json" : a.checkpoint;
  CheckOutputPath("--checkpoint", checkpoint);
  std::vector<EvaluationRecord> replay;
  double elapsed_before = 0;
  if (!a.resume.empty()) {
    replay = ReadCheckpoint(a.resume, job, &elapsed_before);
    std::fprintf(stderr, "tune %s: resuming from %s (%zu evaluations recorded)\n", job.name.c_str(), a.resume.c_str(),
                 replay.size());
  }

  g_stop = false;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  const bool show = ShowProgress(a.progress, a.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  int fresh = 0;  // evaluations simulated in this process
  std::string best_line = "-";
  TuneOptions opt;
  opt.threads = a.jobs;
  opt.replay = replay.empty() ? nullptr : &replay;
  opt.elapsed_before_s = elapsed_before;
  opt.stop_requested = [&] { return g_stop.load() || (a.stop_after > 0 && fresh >= a.stop_after); };
  opt.on_evaluation = [&](const EvaluationRecord& rec, const OptimizeResult& best, const std::vector<ScenarioRun>* runs) {
    if (runs) ++fresh;
    if (runs && best.best_index == rec.index) {
      // the metrics of the new best: training means of the objective's terms
      best_line.clear();
      for (const auto& [metric, w] : job.objective.terms) {
        (void)w;
        double s = 0;
        for (const ScenarioRun& r : *runs) s += TuneMetric(r.metrics, metric, r.t_end);
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%s%s %.4g", best_line.empty() ? "" : " ", metric.c_str(),
                      s / static_cast<double>(runs->size()));
        best_line += buf;
      }
    }
    const int n = rec.index + 1;
    if (n % job.checkpoint_every == 0) {
      const double el = elapsed_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      WriteFileAtomically(checkpoint, CheckpointJson(job, best, el));
      WriteFileAtomically(stem + ".best-so-far.gains.json",
                          TunedGainsJson(job, job.Values(best.best_x), "Best so far at evaluation " + std::to_string(n) + "."));
    }
    if (show) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = el > 0 ? fresh * static_cast<double>(job.training.size()) / el : 0;
      const double eta = fresh > 0 ? el / fresh * (job.search.max_evaluations - n) : NAN;
      std::fprintf(stderr, "\rtune %s: %d/%d evals, best %.5g%s (%s), %.1f runs/s, ETA %s   ", job.name.c_str(), n,
                   job.search.max_evaluations, best.best.objective, best.feasible ? "" : " infeasible", best_line.c_str(),
                   rate, Duration(eta).c_str());
      std::fflush(stderr);
    }
  };
  const TuneResult res = RunTune(job, opt);
  if (show) std::fprintf(stderr, "\n");
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (res.interrupted) {
    WriteFileAtomically(checkpoint, CheckpointJson(job, res.search, res.wall_time_s));
    if (res.search.best_index >= 0) {
      WriteFileAtomically(stem + ".best-so-far.gains.json",
                          TunedGainsJson(job, res.best_values,
                                         "Best so far (interrupted after " + std::to_string(res.search.evaluations) +
                                             " evaluations)."));
    }
    std::cout << "tune " << job.name << ": interrupted after " << res.search.evaluations << " evaluations; wrote "
              << checkpoint << " and " << stem << ".best-so-far.gains.json\n"
              << "resume with: auvtune tune " << a.job << " --out " << a.out << " --resume " << checkpoint << "\n";
    return kExitInterrupted;
  }
  const std::string note = "Objective " + std::string(AggregateName(job.objective.aggregate)) + " " +
                           std::to_string(res.search.best.objective) + " after " + std::to_string(res.search.evaluations) +
                           " evaluations (" + res.search.termination + ").";
  WriteFileAtomically(stem + ".gains.json", TunedGainsJson(job, res.best_values, note));
  WriteFileAtomically(stem + ".report.json", TuneReportJson(job, res));
  WriteFileAtomically(stem + ".md", TuneSummaryMarkdown(job, res));
  std::error_code ec;
  if (a.checkpoint.empty()) fs::remove(checkpoint, ec);  // the report holds the whole history
  fs::remove(stem + ".best-so-far.gains.json", ec);
  std::cout << TuneSummaryMarkdown(job, res) << "\nwrote " << stem << ".gains.json, " << stem << ".report.json, " << stem
            << ".md (" << res.search.evaluations << " evaluations, " << res.threads << " threads, " << res.wall_time_s
            << " s)\n";
  return 0;
}

}  // namespace

Command AddTuneCommand(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Search a controller's gains for a tuning job (configs/tune/*.json) with NLopt; checkpoints and resume");
  cmd->add_option("job", a->job, "Tuning job JSON file")->required();
  cmd->add_option("--out,-o", a->out, "Output folder for JOB.gains.json, JOB.report.json, JOB.md")->capture_default_str();
  cmd->add_option("--jobs,-j", a->jobs, "Worker threads for the scenarios of an evaluation (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--resume", a->resume, "Continue from a checkpoint of the same job (replays its evaluations)");
  cmd->add_option("--checkpoint", a->checkpoint, "Checkpoint file (default: OUT/JOB.checkpoint.json)");
  cmd->add_option("--stop-after", a->stop_after,
                  "Stop as if interrupted after N new evaluations (writes the checkpoint; for testing resume)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--progress", a->progress, "Show progress on stderr even when it is not a terminal");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress output");
  return {cmd, [a] { return Tune(*a); }};
}

}  // namespace auv::cli
