// `auvtune compare`: every controller of a suite on every scenario.

#include <chrono>
#include <memory>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "auv/config_io.hpp"
#include "auv/file_io.hpp"
#include "auv/scenario.hpp"
#include "auv/simulator.hpp"
#include "auv/tuner/compare.hpp"
#include "auv/tuner/figures.hpp"
#include "auv/tuner/plot.hpp"
#include "auv/tuner/report.hpp"
#include "cli/command.hpp"

namespace auv::cli {
namespace {

struct CompareArgs {
  std::string suite{"paper"};
  std::string out{"results"};
  int jobs{0};
  bool figures{false};
  bool progress{false};
  bool quiet{false};
};

int Compare(const CompareArgs& a) {
  namespace fs = std::filesystem;
  const Suite suite = LoadSuite(a.suite);  // reads and validates every referenced file
  const bool show = ShowProgress(a.progress, a.quiet);
  CompareOptions opt;
  opt.jobs = a.jobs;
  opt.log_every = a.figures ? 20 : 0;
  if (show) {
    opt.progress = [](int done, int total) {
      std::fprintf(stderr, "\rcompare: %d/%d runs", done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  }
  const CompareResult res = RunSuite(suite, opt);
  // render everything first, then write: a failure leaves no partial set of files
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<RunRecord> all;
  FigureSet figures;
  for (const TableResult& t : res.tables) {
    const std::string stem = (fs::path(a.out) / t.scenario->table).string();
    files.emplace_back(stem + ".md", TableMarkdown(suite, t));
    files.emplace_back(stem + ".json", TableJson(suite, t, res));
    all.insert(all.end(), t.runs.begin(), t.runs.end());
    if (a.figures) {
      // the paper's figures of this table (gnuplot), and its metrics against the paper's
      std::vector<LabelledLog> runs;
      for (std::size_t i = 0; i < t.runs.size(); ++i) runs.push_back({t.runs[i].label, &t.logs[i]});
      FigureOptions fo;
      const Scenario& sc = t.scenario->scenario;
      fo.windows = {{sc.metrics.e_b_window[0], sc.metrics.e_b_window[1]}, {sc.metrics.e_l_window[0], sc.metrics.e_l_window[1]}};
      for (const FigureSet& s : {RunFigures(runs, t.scenario->table, t.scenario->table, fo),
                                 ReportFigures(files.back().second, t.scenario->table + ".json", t.scenario->table, fo)}) {
        figures.files.insert(figures.files.end(), s.files.begin(), s.files.end());
        figures.scripts.insert(figures.scripts.end(), s.scripts.begin(), s.scripts.end());
        figures.images.insert(figures.images.end(), s.images.begin(), s.images.end());
      }
    }
  }
  std::error_code ec;
  fs::create_directories(a.figures ? fs::path(a.out) / "figures" : fs::path(a.out), ec);
  if (ec) throw std::runtime_error(a.out + ": cannot create the output folder");
  for (const auto& [path, text] : files) WriteFileAtomically(path, text);
  if (a.figures) {
    const std::string dir = (fs::path(a.out) / "figures").string();
    const std::string gnuplot = FindGnuplot();
    const std::string error = WriteFigures(dir, figures, gnuplot);
    if (gnuplot.empty()) {
      std::cerr << "auvtune: gnuplot not found: wrote the figure data and scripts to " << dir << " without images\n";
    } else if (!error.empty()) {
      throw std::runtime_error(error);
    }
    for (const std::string& img : gnuplot.empty() ? figures.scripts : figures.images) {
      files.emplace_back((fs::path(dir) / img).string(), std::string());
    }
  }
  std::cout << MetricsTable(all);
  std::printf("suite %s: %zu runs on %d threads in %.2f s; wrote", suite.name.c_str(), all.size(), res.jobs,
              res.wall_time_s);
  for (const auto& f : files) std::printf(" %s", f.first.c_str());
  std::printf("\n");
  bool diverged = false;
  for (const RunRecord& r : all) diverged = diverged || r.outcome != Outcome::kCompleted;
  return diverged ? kExitDiverged : 0;
}

}  // namespace

Command AddCompareCommand(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "Run every controller of a suite on every scenario in parallel; write Markdown and JSON tables");
  compare_cmd->add_option("suite", a->suite, "Suite JSON file, or the name of an embedded suite (paper)")
      ->capture_default_str();
  compare_cmd->add_option("--out,-o", a->out, "Output folder for TABLE.md and TABLE.json")->capture_default_str();
  compare_cmd->add_option("--jobs,-j", a->jobs, "Worker threads (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  compare_cmd->add_flag("--figures", a->figures, "Also write the paper's figures of every table to OUT/figures/ (gnuplot data, scripts and PNGs)");
  compare_cmd->add_flag("--progress", a->progress, "Show progress on stderr even when it is not a terminal");
  compare_cmd->add_flag("--quiet,-q", a->quiet, "No progress output");

  return {compare_cmd, [a] { return Compare(*a); }};
}

}  // namespace auv::cli
