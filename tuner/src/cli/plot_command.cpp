// `auvtune plot`: SVG figures of a CSV log.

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
#include "auv/tuner/plot.hpp"
#include "auv/tuner/report.hpp"
#include "cli/command.hpp"

namespace auv::cli {
namespace {

struct PlotArgs {
  std::string log;
  std::string out;
  std::string columns;
  std::string title;
};

int Plot(const PlotArgs& a) {
  CheckOutputPath("--out", a.out);
  std::ifstream in(a.log, std::ios::binary);
  if (!in) throw ConfigError(a.log, "", "", "cannot open log file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const Log log = LogFromCsv(ss.str(), a.log);
  const auto panels = a.columns.empty() ? DefaultPanels() : PanelsFromSpec(a.columns);
  std::string svg;
  try {
    svg = PlotSvg(log, panels, a.title.empty() ? a.log : a.title);
  } catch (const std::out_of_range& e) {
    throw ConfigError(a.log, a.columns.empty() ? "(default panels)" : "--columns", a.columns, e.what());
  }
  const std::string out = a.out.empty() ? a.log + ".svg" : a.out;
  WriteFileAtomically(out, svg);
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace

Command AddPlotCommand(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* plot_cmd = app.add_subcommand("plot", "Plot a CSV log as SVG: track, depth, error, inputs, or chosen columns");
  plot_cmd->add_option("log", a->log, "CSV log written by `auvtune run --log`")->required();
  plot_cmd->add_option("--out,-o", a->out, "SVG file (default: LOG.svg)");
  plot_cmd->add_option("--columns", a->columns,
                       "Panels of columns against time: \"a,b;c\" gives two panels (e.g. \"rho1_1,y1_1;xi1_2\")");
  plot_cmd->add_option("--title", a->title, "Figure title");

  return {plot_cmd, [a] { return Plot(*a); }};
}

}  // namespace auv::cli
