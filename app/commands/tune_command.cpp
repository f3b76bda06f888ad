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

#include "auv/fields.hpp"
#include "auv/io/files.hpp"
#include "auv/report/tune_report.hpp"
#include "auv/tuner/tune.hpp"
#include "auv/tuner/tune_job.hpp"
#include "cluster.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

namespace fs = std::filesystem;
using namespace auv::tuner;

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

struct TuneArgs {
  std::string job;
  std::string out{"results/tuned"};
  std::string resume;
  std::string checkpoint;
  int jobs{0};
  int stop_after{-1};
  bool progress{false};
  bool quiet{false};
  bool score{false};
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

// the training means of the objective's terms at an evaluation, for the progress line
std::string TermMeans(const TuneJob& job, const std::vector<ScenarioRun>& runs) {
  std::string line;
  for (const auto& term : job.objective.terms) {
    double s = 0;
    for (const ScenarioRun& r : runs) s += TuneMetric(r.metrics, term.first, r.t_end);
    char buf[64];
    std::snprintf(buf,
                  sizeof(buf),
                  "%s%s %.4g",
                  line.empty() ? "" : " ",
                  term.first.c_str(),
                  s / static_cast<double>(runs.size()));
    line += buf;
  }
  return line;
}

void CheckOutFolder(const std::string& out) {
  if (fs::is_directory(out)) return;
  if (fs::exists(out)) throw ConfigError("", "--out", out, "is a file, not a folder");
  const fs::path parent = fs::path(out).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw ConfigError("", "--out", out, "the folder " + parent.string() + " does not exist");
  }
}

// `tune JOB --score`: the job's objective and constraints at parameter values read from stdin, one
// JSON array per line, exactly as the search scores its points (normalizers and relative
// constraints from the start gains); one JSON object per line on stdout. For external optimizers.
int Score(const TuneArgs& a) {
  const TuneJob job = LoadTuneJob(a.job);
  const std::vector<ScenarioRun> start_runs = RunGains(job, *job.start_gains, job.training, a.jobs);
  const TuneObjective objective(job, a.jobs, start_runs);
  std::string line;
  for (long n = 1; std::getline(std::cin, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = "stdin line " + std::to_string(n);
    const io::Json doc = io::ParseJson(line, where);
    const io::JsonView v = doc.view();
    if (!v.is_array() || v.size() != job.parameters.size()) {
      throw ConfigError(
          where,
          "",
          v.Shown(),
          "must be an array of " + std::to_string(job.parameters.size()) + " parameter values, in the job's order");
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < job.parameters.size(); ++i) {
      const TuneParameter& p = job.parameters[i];
      const double x = v[i].is_number() ? v[i].number() : NAN;
      if (!(x >= p.lower && x <= p.upper)) {
        throw ConfigError(
            where,
            "/" + std::to_string(i),
            v[i].Shown(),
            p.name + " must be a number in [" + FormatNumber(p.lower) + ", " + FormatNumber(p.upper) + "]");
      }
      values.push_back(x);
    }
    const PointValue pv = objective.AtValues(values);
    const bool feasible = pv.Violation() <= job.search.constraint_tolerance;
    std::cout << io::Json::Object({{"objective", io::Json(pv.objective)},
                                   {"constraints", io::Json(pv.constraints)},
                                   {"feasible", io::Json(feasible)},
                                   {"failed", io::Json(pv.failed)}})
                     .Dump()
              << std::endl;
  }
  return 0;
}

int Tune(const TuneArgs& a) {
  const TuneJob job = LoadTuneJob(a.job);  // every rule is checked before any simulation
  CheckOutFolder(a.out);
  const std::string stem = (fs::path(a.out) / job.name).string();
  TuneOptions opt;
  opt.checkpoints.checkpoint = a.checkpoint.empty() ? stem + ".checkpoint.json" : a.checkpoint;
  opt.checkpoints.best_so_far = stem + ".best-so-far.gains.json";
  if (!a.checkpoint.empty()) io::CheckOutputPath("--checkpoint", a.checkpoint);
  io::CheckDistinctPaths({{"--checkpoint", opt.checkpoints.checkpoint}}, {{"job", a.job}});
  std::vector<EvaluationRecord> replay;
  if (!a.resume.empty()) {
    if (fs::is_directory(a.resume))
      throw ConfigError("", "--resume", a.resume, "is a folder: give the checkpoint file");
    replay = ReadCheckpoint(a.resume, job, &opt.elapsed_before_s);
    std::fprintf(stderr,
                 "tune %s: resuming from %s (%zu evaluations recorded)\n",
                 job.name.c_str(),
                 a.resume.c_str(),
                 replay.size());
  }
  // on several MPI ranks every rank runs the same search (its starts at once on groups of ranks);
  // rank 0 alone writes and reports
  const Cluster& cluster = ThisCluster();
  opt.backend = ClusterSharedBackend();
  opt.agree = ClusterAgreement();
  opt.run_starts = ClusterStartRunner();
  if (!cluster.root()) opt.checkpoints = CheckpointPolicy{};
  if (cluster.root()) fs::create_directory(a.out);  // everything read and checked: the outputs may go
  const long workers = static_cast<long>(job.training.size()) * job.search.starts;
  if (cluster.root() && cluster.size > workers) {
    std::fprintf(
        stderr, "auvtune: warning: %d ranks for %ld scenarios x starts: some ranks stay idle\n", cluster.size, workers);
  }

  g_stop = false;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  const bool show = cluster.root() && ShowProgress(a.progress, a.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  int fresh = 0;  // evaluations simulated in this process
  std::string best_line = "-";
  opt.threads = a.jobs;
  opt.replay = replay.empty() ? nullptr : &replay;
  opt.stop_requested = [&] { return g_stop.load() || (a.stop_after >= 0 && fresh >= a.stop_after); };
  opt.on_evaluation =
      [&](const EvaluationRecord& rec, const OptimizeResult& best, const std::vector<ScenarioRun>* runs) {
        if (runs) ++fresh;
        if (runs && best.best_index == rec.index) best_line = TermMeans(job, *runs);
        if (!show) return;
        const int n = rec.index + 1;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double rate = el > 0 ? fresh * static_cast<double>(job.training.size()) / el : 0;
        const double eta = fresh > 0 ? el / fresh * (job.search.max_evaluations - n) : NAN;
        std::fprintf(stderr,
                     "\rtune %s: %d/%d evals, best %.5g%s (%s), %.1f runs/s, ETA %s   ",
                     job.name.c_str(),
                     n,
                     job.search.max_evaluations,
                     best.best.objective,
                     best.feasible ? "" : " infeasible",
                     best_line.c_str(),
                     rate,
                     Duration(eta).c_str());
        std::fflush(stderr);
      };
  TuneResult res = RunTune(job, opt);
  res.ranks = cluster.size;
  if (show) std::fprintf(stderr, "\n");
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  io::RemoveTemporariesOnSignal();
  if (!cluster.root()) return res.interrupted ? kExitInterrupted : 0;

  if (res.interrupted) {
    std::cout << "tune " << job.name << ": interrupted after " << res.search.evaluations << " evaluations; wrote "
              << opt.checkpoints.checkpoint << " and " << opt.checkpoints.best_so_far << "\n"
              << "resume with: auvtune tune " << a.job << " --out " << a.out << " --resume "
              << opt.checkpoints.checkpoint << "\n";
    return kExitInterrupted;
  }
  const std::string note = "Objective " + std::string(AggregateName(job.objective.aggregate)) + " " +
                           std::to_string(res.search.best.objective) + " after " +
                           std::to_string(res.search.evaluations) + " evaluations (" + res.search.termination + ").";
  const std::string summary = report::TuneSummaryMarkdown(job, res);
  io::WriteOutput(stem + ".gains.json", TunedGainsFile(job, res.best_values, note).Dump(2) + "\n");
  io::WriteOutput(stem + ".report.json", report::TuneReportJson(job, res).Dump(2) + "\n");
  io::WriteOutput(stem + ".md", summary);
  std::error_code ec;
  if (a.checkpoint.empty()) fs::remove(opt.checkpoints.checkpoint, ec);  // the report holds the whole history
  fs::remove(opt.checkpoints.best_so_far, ec);
  std::cout << summary << "\nwrote " << stem << ".gains.json, " << stem << ".report.json, " << stem << ".md ("
            << res.search.evaluations << " evaluations, " << res.threads << " threads, " << res.wall_time_s << " s)\n";
  return 0;
}

}  // namespace

Command AddTuneCommand(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  Arguments args = AddSubcommand(
      app,
      "tune",
      "Search a controller's gains for a tuning job (configs/tune/*.json) with NLopt; checkpoints and resume");
  args.Positional("job", &a->job, "Tuning job JSON file", true)
      .Option("--out,-o", &a->out, "Output folder for JOB.gains.json, JOB.report.json, JOB.md")
      .Option("--jobs,-j", &a->jobs, "Worker threads for the scenarios of an evaluation (0: one per core)")
      .Option("--resume", &a->resume, "Continue from a checkpoint of the same job (replays its evaluations)")
      .Option("--checkpoint", &a->checkpoint, "Checkpoint file (default: OUT/JOB.checkpoint.json)")
      .Option("--stop-after",
              &a->stop_after,
              "Stop as if interrupted after N new evaluations (writes the checkpoint; 0: before the first; -1: never)")
      .Flag("--score",
            &a->score,
            "Search nothing: score parameter values read from stdin (a JSON array per line, the job's parameters in "
            "order) exactly as the search does, one JSON line each on stdout (for external optimizers)");
  AddProgressFlags(&args, &a->progress, &a->quiet);
  const CLI::App* cmd = args.app();
  return {args.app(), [a, cmd] {
            if (a->score) {
              // --score searches nothing and writes only to standard output: a search's options would be ignored
              for (const char* option : {"--out", "--resume", "--checkpoint", "--stop-after"}) {
                if (Given(cmd, option)) {
                  throw ConfigError("",
                                    option,
                                    "",
                                    "has no effect with --score (it searches nothing and writes only "
                                    "to standard output): leave it out");
                }
              }
            }
            if (a->jobs < 0) throw ConfigError("", "--jobs", std::to_string(a->jobs), "must be an integer >= 0");
            if (a->stop_after < -1) {
              throw ConfigError("", "--stop-after", std::to_string(a->stop_after), "must be an integer >= 0");
            }
            return a->score ? Score(*a) : Tune(*a);
          }};
}

}  // namespace auv::app
