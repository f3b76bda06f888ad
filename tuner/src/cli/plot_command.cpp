// `auvtune plot`: the paper's figures (gnuplot) of CSV logs and JSON reports, or one SVG of a log.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "auv/config_io.hpp"
#include "auv/file_io.hpp"
#include "auv/tuner/figures.hpp"
#include "auv/tuner/plot.hpp"
#include "cli/command.hpp"

namespace auv::cli {
namespace {

namespace fs = std::filesystem;

struct PlotArgs {
  std::vector<std::string> inputs;
  std::string out;
  std::string columns;
  std::string title;
  std::string name;
  bool svg{false};
};

std::string ReadInput(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "", "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// the built-in SVG plotter: one log, one file
int PlotSvgFile(const PlotArgs& a) {
  const std::string& path = a.inputs[0];
  CheckOutputPath("--out", a.out);
  const Log log = LogFromCsv(ReadInput(path), path);
  const auto panels = a.columns.empty() ? DefaultPanels() : PanelsFromSpec(a.columns);
  std::string svg;
  try {
    svg = PlotSvg(log, panels, a.title.empty() ? path : a.title);
  } catch (const std::out_of_range& e) {
    throw ConfigError(path, a.columns.empty() ? "(default panels)" : "--columns", a.columns, e.what());
  }
  const std::string out = a.out.empty() ? path + ".svg" : a.out;
  WriteFileAtomically(out, svg);
  std::cout << "wrote " << out << "\n";
  return 0;
}

int PlotFigures(const PlotArgs& a) {
  if (a.out.empty()) throw ConfigError("", "--out", "", "figures need an output folder (--out DIR)");
  if (fs::exists(a.out) && !fs::is_directory(a.out)) throw ConfigError("", "--out", a.out, "is a file, not a folder");
  if (!a.columns.empty()) throw ConfigError("", "--columns", a.columns, "applies to one log drawn as SVG (--out FIG.svg)");
  FigureOptions opt;
  opt.svg = a.svg;
  // read and check every input before anything is written
  std::vector<Log> logs;
  std::vector<std::string> labels;
  FigureSet set;
  for (const std::string& in : a.inputs) {
    const std::string text = ReadInput(in);
    const std::string stem = fs::path(in).stem().string();
    if (EndsWith(in, ".json")) {
      FigureSet s = ReportFigures(text, in, a.name.empty() ? stem : a.name + "_" + stem, opt);
      set.files.insert(set.files.end(), s.files.begin(), s.files.end());
      set.scripts.insert(set.scripts.end(), s.scripts.begin(), s.scripts.end());
      set.images.insert(set.images.end(), s.images.begin(), s.images.end());
    } else {
      logs.push_back(LogFromCsv(text, in));
      std::string label = stem;
      for (int k = 2; std::find(labels.begin(), labels.end(), label) != labels.end(); ++k) label = stem + "_" + std::to_string(k);
      labels.push_back(label);
    }
  }
  if (!logs.empty()) {
    std::vector<LabelledLog> runs;
    for (std::size_t i = 0; i < logs.size(); ++i) runs.push_back({labels[i], &logs[i]});
    const std::string stem = !a.name.empty() ? a.name : logs.size() == 1 ? labels[0] : "runs";
    FigureSet s;
    try {
      s = RunFigures(runs, stem, a.title.empty() ? stem : a.title, opt);
    } catch (const std::out_of_range& e) {
      throw ConfigError(a.inputs[0], "(figure columns)", "", e.what());
    }
    set.files.insert(set.files.end(), s.files.begin(), s.files.end());
    set.scripts.insert(set.scripts.end(), s.scripts.begin(), s.scripts.end());
    set.images.insert(set.images.end(), s.images.begin(), s.images.end());
  }
  const std::string gnuplot = FindGnuplot();
  const std::string error = WriteFigures(a.out, set, gnuplot);
  if (gnuplot.empty()) {
    std::cerr << "auvtune: gnuplot not found: wrote the data and scripts to " << a.out
              << " without images (install gnuplot-nox, then run `gnuplot NAME.gp` there)\n";
  } else if (!error.empty()) {
    std::cerr << "auvtune: error: " << error << "\n";
    return kExitFailure;
  }
  std::cout << "wrote " << set.files.size() << " data and script files";
  if (!gnuplot.empty()) std::cout << " and " << set.images.size() << " images";
  std::cout << " to " << a.out << ":";
  for (const std::string& img : gnuplot.empty() ? set.scripts : set.images) std::cout << " " << img;
  std::cout << "\n";
  return 0;
}

int Plot(const PlotArgs& a) {
  const bool one_svg = a.inputs.size() == 1 && !EndsWith(a.inputs[0], ".json") && (a.out.empty() || EndsWith(a.out, ".svg"));
  return one_svg ? PlotSvgFile(a) : PlotFigures(a);
}

}  // namespace

Command AddPlotCommand(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* plot_cmd = app.add_subcommand(
      "plot",
      "Figures of CSV logs and JSON reports with gnuplot (--out DIR), or one log as a built-in SVG (--out FIG.svg)");
  plot_cmd
      ->add_option("inputs", a->inputs,
                   "CSV logs (`run --log`; one figure set, one curve per log, labelled by file name) and/or JSON "
                   "reports (tune: convergence; fit: residuals; compare: metrics against the paper)")
      ->required();
  plot_cmd->add_option("--out,-o", a->out,
                       "Output folder for the gnuplot data, scripts and PNGs; or FIG.svg for one log (default: LOG.svg)");
  plot_cmd->add_option("--columns", a->columns,
                       "SVG mode: panels of columns against time, \"a,b;c\" gives two panels (e.g. \"rho1_1,y1_1;xi1_2\")");
  plot_cmd->add_option("--title", a->title, "Figure title");
  plot_cmd->add_option("--name", a->name, "File-name stem of the figures (default: the input's name)");
  plot_cmd->add_flag("--svg", a->svg, "Also render SVG images (terminal svg) beside the PNGs");

  return {plot_cmd, [a] { return Plot(*a); }};
}

}  // namespace auv::cli
