// `auvtune campaign`: every entry of a campaign on every scenario of its set, rows streamed in
// run order to NAME.rows.csv (so a killed campaign resumes), then the summary report, its
// Markdown and the distribution figures.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "auv/campaign/campaign_job.hpp"
#include "auv/campaign/campaign_run.hpp"
#include "auv/campaign/summary.hpp"
#include "auv/io/files.hpp"
#include "auv/parallel.hpp"
#include "auv/report/campaign_report.hpp"
#include "cluster.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

namespace fs = std::filesystem;

struct CampaignArgs {
  std::string campaign;
  std::string out{"results/campaigns"};
  int jobs{0};
  bool resume{false};
  bool figures{false};
  bool progress{false};
  bool quiet{false};
};

std::string Eta(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  std::snprintf(buf, sizeof(buf), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

// the run an environment variable names, for the tests (-1: none, or the variable is unset)
long RunNamedBy(const char* variable) {
  const char* v = std::getenv(variable);
  return v ? std::strtol(v, nullptr, 10) : -1L;
}

// the tests' hooks, injected into the runs: AUVTUNE_FAULT_RUN=N makes run N fail as a bad scenario
// would, on whichever rank or thread reaches it; AUVTUNE_HOLD_RUN=N makes run N wait until the
// process is killed, so the rows file stops short of it at a known place however fast the machine
std::function<void(long)> TestHooks() {
  const long fault = RunNamedBy("AUVTUNE_FAULT_RUN");
  const long hold = RunNamedBy("AUVTUNE_HOLD_RUN");
  if (fault < 0 && hold < 0) return {};
  return [fault, hold](long run) {
    if (run == fault) throw std::runtime_error("run " + std::to_string(run) + " failed (AUVTUNE_FAULT_RUN)");
    while (run == hold) std::this_thread::sleep_for(std::chrono::seconds(1));
  };
}

// rank 0's outputs: the rows file opened (kept up to its last complete row when resuming, else
// started anew), and the rows already in it
struct RowsFile {
  std::string path;
  std::vector<campaign::Row> rows;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file{nullptr, &std::fclose};
};

RowsFile OpenRows(const campaign::Campaign& c, const CampaignArgs& a) {
  if (fs::exists(a.out) && !fs::is_directory(a.out)) throw ConfigError("", "--out", a.out, "is a file, not a folder");
  RowsFile r;
  r.path = (fs::path(a.out) / c.name).string() + ".rows.csv";
  // the rows file is appended to in place (not through io::OutputFile): a link to nothing would be
  // followed to create a file where it points (io/include/auv/io/files.hpp states the rule)
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(r.path, ec))) {
    const fs::file_status target = fs::status(r.path, ec);
    if (ec || !fs::exists(target)) {
      throw ConfigError("",
                        "--out",
                        r.path,
                        "is a symbolic link to nothing (its target does not exist, or the links loop): an output "
                        "is written through a link only to an existing file");
    }
  }
  if (fs::exists(r.path) && !fs::is_regular_file(r.path)) {
    throw ConfigError("", "--out", r.path, "exists and is not a regular file");
  }
  std::size_t valid = 0;
  if (a.resume && fs::exists(r.path)) {
    r.rows = campaign::ReadRows(c, r.path, &valid);
    std::fprintf(stderr, "campaign %s: resuming after %zu of %ld runs\n", c.name.c_str(), r.rows.size(), c.runs());
  }
  fs::create_directories(a.out);
  if (valid > 0) {
    fs::resize_file(r.path, valid);
    r.file.reset(std::fopen(r.path.c_str(), "ab"));
  } else {
    r.file.reset(std::fopen(r.path.c_str(), "wb"));
    if (r.file) std::fputs(campaign::RowsPreamble(c).c_str(), r.file.get());
  }
  if (!r.file) throw std::runtime_error(r.path + ": cannot write");
  return r;
}

int RunCampaignCommand(const CampaignArgs& a) {
  const campaign::Campaign c = campaign::LoadCampaign(a.campaign);  // every rule before any run, on every rank
  const Cluster& cluster = ThisCluster();
  // rank 0 opens the outputs; the other ranks learn where to start, or that it failed (and how)
  RowsFile out;
  long first = 0;
  std::exception_ptr open_failure;
  if (cluster.root()) {
    try {
      out = OpenRows(c, a);
      first = static_cast<long>(out.rows.size());
    } catch (const ConfigError&) {
      open_failure = std::current_exception();
      first = -kExitBadInput;
    } catch (...) {
      open_failure = std::current_exception();
      first = -kExitFailure;
    }
  }
  first = ShareFromRoot(first);
  if (first < 0) {
    if (open_failure) std::rethrow_exception(open_failure);
    return static_cast<int>(-first);
  }
  campaign::RunOptions opt;
  opt.jobs = a.jobs;
  opt.backend = ClusterCampaignBackend();
  opt.before_run = TestHooks();
  if (!cluster.root()) {
    campaign::RunCampaign(c, first, opt, [](const campaign::Row&) {});
    return 0;
  }
  const std::string stem = (fs::path(a.out) / c.name).string();
  const std::string& rows_path = out.path;
  std::vector<campaign::Row>& rows = out.rows;
  std::FILE* f = out.file.get();

  const bool show = ShowProgress(a.progress, a.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  if (show) {
    opt.progress = [&](long done, long total) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta =
          done > first ? el / static_cast<double>(done - first) * static_cast<double>(total - done) : NAN;
      std::fprintf(stderr, "\rcampaign %s: %ld/%ld runs, ETA %s   ", c.name.c_str(), done, total, Eta(eta).c_str());
      std::fflush(stderr);
    };
  }
  campaign::RunCampaign(c, first, opt, [&](const campaign::Row& r) {
    const std::string line = campaign::FormatRow(c, r);
    // one write and a flush per row: a kill loses at most the row being written
    if (std::fwrite(line.data(), 1, line.size(), f) != line.size() || std::fflush(f) != 0) {
      throw std::runtime_error(rows_path + ": cannot write");
    }
    rows.push_back(r);
  });
  if (show) std::fprintf(stderr, "\n");
  out.file.reset();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const campaign::CampaignSummary summary = campaign::Summarize(c, rows);
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(stem + ".json",
                     report::CampaignJson(c, summary, wall, cluster.size * ResolveThreads(a.jobs)).Dump(2) + "\n");
  files.emplace_back(stem + ".md", report::CampaignMarkdown(c, summary));
  for (const auto& [path, text] : files) io::WriteOutput(path, text);
  int failed = 0;
  if (a.figures) {
    const std::string dir = (fs::path(a.out) / "figures").string();
    const std::string gnuplot = report::FindGnuplot();
    const std::vector<std::string> errors =
        report::WriteFigures(dir, report::CampaignFigures(c, rows, report::FigureOptions{}), gnuplot);
    if (gnuplot.empty())
      std::cerr << "auvtune: gnuplot not found: wrote the figure data and scripts to " << dir << "\n";
    for (const std::string& e : errors) std::cerr << "auvtune: error: " << e << "\n";
    failed = static_cast<int>(errors.size());
  }
  long diverged = 0;
  for (const campaign::Row& r : rows) diverged += r.outcome != Outcome::kCompleted;
  std::printf("campaign %s: %ld runs (%ld diverged), %ld run here in %.1f s; wrote %s, %s.json, %s.md\n",
              c.name.c_str(),
              c.runs(),
              diverged,
              c.runs() - first,
              wall,
              rows_path.c_str(),
              stem.c_str(),
              stem.c_str());
  return failed > 0 ? kExitFailure : 0;
}

}  // namespace

Command AddCampaignCommand(CLI::App& app) {
  auto a = std::make_shared<CampaignArgs>();
  Arguments args =
      AddSubcommand(app,
                    "campaign",
                    "Run every entry of a campaign on every scenario of its set; stream the rows, then summarise them");
  args.Positional("campaign", &a->campaign, "Campaign JSON file", true)
      .Option("--out,-o", &a->out, "Output folder for NAME.rows.csv, NAME.json and NAME.md")
      .Option("--jobs,-j", &a->jobs, "Worker threads (0: one per core)")
      .Flag("--resume", &a->resume, "Continue from the rows already in NAME.rows.csv")
      .Flag("--figures", &a->figures, "Also write the distribution figures to OUT/figures/");
  AddProgressFlags(&args, &a->progress, &a->quiet);
  return {args.app(), [a] {
            if (a->jobs < 0) throw ConfigError("", "--jobs", std::to_string(a->jobs), "must be an integer >= 0");
            return RunCampaignCommand(*a);
          }};
}

}  // namespace auv::app
