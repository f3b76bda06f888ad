// `auvtune run`: one controller on one scenario.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "auv/config_io.hpp"
#include "auv/eval/suite_run.hpp"
#include "auv/io/files.hpp"
#include "auv/log_csv.hpp"
#include "auv/report/figures.hpp"
#include "auv/report/run_report.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

struct RunArgs {
  std::string scenario{"table1"};
  std::string controller;
  std::string gains;
  std::string log;
  std::string report;
  std::string plot;
  int log_every{1};
  bool progress{false};
  bool quiet{false};
};

// the figure of `run --plot`, through the one gnuplot path (report/figures.hpp)
void WritePlot(const std::string& image, const Log& log, const std::string& title) {
  namespace fs = std::filesystem;
  const std::string folder = fs::path(image).parent_path().empty() ? "." : fs::path(image).parent_path().string();
  const report::FigureSet set = report::LogFigure(log, report::DefaultPanels(), title, image);
  const std::string gnuplot = report::FindGnuplot();
  const std::vector<std::string> errors = report::WriteFigures(folder, set, gnuplot);
  if (gnuplot.empty()) {
    std::cerr << "auvtune: gnuplot not found: wrote the figure's data and script beside " << image
              << " without the image (install gnuplot-nox, then run `gnuplot " << set.scripts[0].name << "` there)\n";
  }
  for (const std::string& e : errors) std::cerr << "auvtune: error: " << e << "\n";
}

int Run(const RunArgs& a) {
  io::CheckOutputPath("--log", a.log);
  io::CheckOutputPath("--report", a.report);
  io::CheckOutputPath("--plot", a.plot);
  io::CheckDistinctPaths({{"--log", a.log}, {"--report", a.report}, {"--plot", a.plot}},
                         {{"scenario", a.scenario}, {"--gains", a.gains}});
  if (!a.plot.empty() && !(a.plot.size() > 4 && (a.plot.substr(a.plot.size() - 4) == ".png" ||
                                                 a.plot.substr(a.plot.size() - 4) == ".svg"))) {
    throw ConfigError("", "--plot", a.plot, "must name a .png or .svg file");
  }
  const Scenario sc = LoadScenario(a.scenario);
  // the controller: -c, else the one the gains file names, else LOS-PID
  const std::string name = !a.controller.empty() ? a.controller
                           : !a.gains.empty()    ? ControllerOfGainsFile(a.gains).name
                                                 : std::string("los_pid");
  ControllerInstance ci = MakeController(name, a.gains, sc);  // bad gains fail before the run
  eval::Entry entry;
  entry.label = ci.name();
  entry.controller = ci.type;
  entry.gains = ci.gains;
  entry.gains_source = ci.gains_source;

  const Progress progress(sc.name + "/" + ci.name(), ShowProgress(a.progress, a.quiet));
  // the CSV log streams to its file as the run goes (memory stays flat); the plot needs it in memory
  std::unique_ptr<CsvLogWriter> csv = a.log.empty() ? nullptr : std::make_unique<CsvLogWriter>(a.log);
  Log memory;
  struct Both final : LogSink {
    LogSink* a;
    LogSink* b;
    void Begin(const std::vector<std::string>& c, std::size_t n) override {
      if (a) a->Begin(c, n);
      if (b) b->Begin(c, n);
    }
    void Row(const double* v) override {
      if (a) a->Row(v);
      if (b) b->Row(v);
    }
  } both;
  both.a = csv.get();
  both.b = a.plot.empty() ? nullptr : &memory;

  eval::EvaluateOptions eo;
  eo.threads = 1;
  eo.configure = [&](long, SimOptions* opt) {
    opt->log_every = a.log_every;
    if (progress.enabled()) opt->progress = [&progress](double f) { progress(f); };
    if (both.a || both.b) opt->log = &both;
  };
  eval::Evaluation ev = eval::Evaluate({entry}, {&sc}, eo);
  const eval::LabelledRun rec = eval::Labelled(std::move(ev.records.front()), entry, sc);

  if (csv) csv->Commit();
  if (!a.plot.empty()) WritePlot(a.plot, memory, sc.name + " / " + ci.name() + " (" + OutcomeName(rec.outcome) + ")");
  if (!a.report.empty()) io::WriteOutput(a.report, report::RunReportJson(rec).Dump(2) + "\n");
  // the table goes to stderr when standard output carries the log or the report
  std::ostream& out = a.log == "-" || a.report == "-" ? std::cerr : std::cout;
  out << report::MetricsTable({rec});
  if (rec.diverged()) {
    out << "diverged: " << rec.message << "\n";
    return kExitDiverged;
  }
  return 0;
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  Arguments args = AddSubcommand(app, "run", "Simulate one controller on one scenario and print its metrics");
  args.Positional("scenario", &a->scenario, "Scenario JSON file, or the name of an embedded scenario (table1, table2)")
      .Option("--controller,-c",
              &a->controller,
              "Controller: " + ControllerNameList() + " (default: the one the gains file names, else los_pid)")
      .Option("--gains,-g", &a->gains, "Gains JSON file (default: the controller's built-in gains)")
      .Option("--log", &a->log, "Write the control-rate log as CSV to this file (- for standard output)")
      .Option("--log-every", &a->log_every, "Keep one log row every N control steps (an integer >= 1)")
      .Option(
          "--plot",
          &a->plot,
          "Draw the track, depth, error and inputs (gnuplot) into this .png or .svg file (its .dat and .gp beside it)")
      .Option("--report", &a->report, "Write a JSON report (metrics, scenario, gains, outcome, wall time)");
  AddProgressFlags(&args, &a->progress, &a->quiet);
  return {args.app(), [a] {
            if (a->log_every < 1) {
              throw ConfigError("", "--log-every", std::to_string(a->log_every), "must be an integer >= 1");
            }
            return Run(*a);
          }};
}

}  // namespace auv::app
