// `auvtune compare`: every controller of a suite on every scenario.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "auv/config_io.hpp"
#include "auv/eval/suite_run.hpp"
#include "auv/io/files.hpp"
#include "auv/report/compare_tables.hpp"
#include "auv/report/figures.hpp"
#include "auv/report/paired.hpp"
#include "auv/report/run_report.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string suite{"paper"};
  std::string out{"results"};
  int jobs{0};
  bool figures{false};
  bool progress{false};
  bool quiet{false};
};

// the figures of one table: the runs' figures and its metrics
report::FigureSet TableFigures(const eval::TableResult& t, const io::Json& table_json) {
  std::vector<report::LabelledLog> runs;
  for (std::size_t i = 0; i < t.runs.size(); ++i) runs.push_back({t.runs[i].label, &t.logs[i]});
  report::FigureOptions fo;
  const Scenario& sc = t.scenario->scenario;
  fo.windows = {{sc.metrics.e_b_window[0], sc.metrics.e_b_window[1]},
                {sc.metrics.e_l_window[0], sc.metrics.e_l_window[1]}};
  report::FigureSet set = report::RunFigures(runs, t.scenario->table, t.scenario->title, fo);
  set.Append(report::ReportFigures(table_json, t.scenario->table + ".json", t.scenario->table, fo));
  return set;
}

int Compare(const CompareArgs& a) {
  if (fs::exists(a.out) && !fs::is_directory(a.out)) throw ConfigError("", "--out", a.out, "is a file, not a folder");
  const Suite suite = LoadSuite(a.suite);  // reads and validates every referenced file
  eval::CompareOptions opt;
  opt.jobs = a.jobs;
  opt.log_every = a.figures ? 20 : 0;
  if (ShowProgress(a.progress, a.quiet)) {
    opt.progress = [](int done, int total) {
      std::fprintf(stderr, "\rcompare: %d/%d runs", done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  }
  const eval::CompareResult res = eval::RunSuite(suite, opt);
  // render everything first, then write: a failure leaves no partial set of files
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<eval::LabelledRun> all;
  report::FigureSet figures;
  // the tables depend only on the inputs; what differs between runs (revision, wall times,
  // threads) goes to stamps.json, so that an unchanged result rewrites identical tables
  io::Json stamps = io::Json::Object();
  stamps["suite"] = io::Json(suite.name);
  stamps["tables"] = io::Json::Object();
  for (const eval::TableResult& t : res.tables) {
    const std::string stem = (fs::path(a.out) / t.scenario->table).string();
    io::Json table_json = report::TableJson(suite, t, res);
    stamps["tables"][t.scenario->table] = report::SplitStamps(&table_json);
    files.emplace_back(stem + ".md", report::TableMarkdown(suite, t));
    files.emplace_back(stem + ".json", table_json.Dump(2) + "\n");
    all.insert(all.end(), t.runs.begin(), t.runs.end());
    if (a.figures) figures.Append(TableFigures(t, table_json));
  }
  files.emplace_back((fs::path(a.out) / "stamps.json").string(), stamps.Dump(2) + "\n");
  if (res.tables.size() > 1) {
    files.emplace_back((fs::path(a.out) / "paired.md").string(), report::PairedMarkdown(suite.name, res));
    files.emplace_back((fs::path(a.out) / "paired.json").string(), report::PairedJson(suite.name, res).Dump(2) + "\n");
  }
  std::error_code ec;
  fs::create_directories(a.figures ? fs::path(a.out) / "figures" : fs::path(a.out), ec);
  if (ec) throw std::runtime_error(a.out + ": cannot create the output folder");
  for (const auto& [path, text] : files) io::WriteOutput(path, text);
  int failed_figures = 0;
  if (a.figures) {
    const std::string dir = (fs::path(a.out) / "figures").string();
    const std::string gnuplot = report::FindGnuplot();
    const std::vector<std::string> errors = report::WriteFigures(dir, figures, gnuplot);
    if (gnuplot.empty()) {
      std::cerr << "auvtune: gnuplot not found: wrote the figure data and scripts to " << dir << " without images\n";
    }
    for (const std::string& e : errors) std::cerr << "auvtune: error: " << e << "\n";
    failed_figures = static_cast<int>(errors.size());
    for (const std::string& img : gnuplot.empty() ? std::vector<std::string>{} : figures.images()) {
      files.emplace_back((fs::path(dir) / img).string(), std::string());
    }
  }
  std::cout << report::MetricsTable(all);
  std::printf(
      "suite %s: %zu runs on %d threads in %.2f s; wrote", suite.name.c_str(), all.size(), res.jobs, res.wall_time_s);
  for (const auto& f : files) std::printf(" %s", f.first.c_str());
  std::printf("\n");
  bool diverged = false;
  for (const eval::LabelledRun& r : all) diverged = diverged || r.outcome != Outcome::kCompleted;
  if (failed_figures > 0) return kExitFailure;
  return diverged ? kExitDiverged : 0;
}

}  // namespace

Command AddCompareCommand(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  Arguments args = AddSubcommand(
      app, "compare", "Run every controller of a suite on every scenario in parallel; write Markdown and JSON tables");
  args.Positional("suite", &a->suite, "Suite JSON file, or the name of an embedded suite (paper)")
      .Option("--out,-o", &a->out, "Output folder for TABLE.md and TABLE.json")
      .Option("--jobs,-j", &a->jobs, "Worker threads (0: one per core)")
      .Flag("--figures",
            &a->figures,
            "Also write the figures of every table to OUT/figures/ (gnuplot data, scripts and PNGs)");
  AddProgressFlags(&args, &a->progress, &a->quiet);
  return {args.app(), [a] {
            if (a->jobs < 0) throw ConfigError("", "--jobs", std::to_string(a->jobs), "must be an integer >= 0");
            return Compare(*a);
          }};
}

}  // namespace auv::app
