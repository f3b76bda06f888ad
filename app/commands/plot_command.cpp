// `auvtune plot`: figures (gnuplot) of CSV logs and JSON reports: the paper's figure set of logs
// and reports into a folder, or one figure of one log into an image file.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "auv/eval/scenario_set.hpp"
#include "auv/fields.hpp"
#include "auv/io/field_io.hpp"
#include "auv/io/files.hpp"
#include "auv/io/json.hpp"
#include "auv/log_csv.hpp"
#include "auv/report/figures.hpp"
#include "commands/command.hpp"

namespace auv::app {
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

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsImage(const std::string& path) { return EndsWith(path, ".png") || EndsWith(path, ".svg"); }

// a file name of an image or document format (any case): what --out names is then a file, never a folder
bool LooksLikeImageFile(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(
      ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* e :
       {".png", ".svg", ".pdf", ".eps", ".ps", ".jpg", ".jpeg", ".gif", ".bmp", ".tif", ".tiff", ".webp"}) {
    if (ext == e) return true;
  }
  return false;
}

// writes the set into `folder` (gnuplot or not) and says what was written; 1 if a figure failed
int Write(const std::string& folder, const report::FigureSet& set) {
  const std::string gnuplot = report::FindGnuplot();
  const std::vector<std::string> errors = report::WriteFigures(folder, set, gnuplot);
  if (gnuplot.empty()) {
    std::cerr << "auvtune: gnuplot not found: wrote the data and scripts to " << folder
              << " without images (install gnuplot-nox, then run `gnuplot NAME.gp` there)\n";
  }
  for (const std::string& e : errors) std::cerr << "auvtune: error: " << e << "\n";
  std::cout << "wrote " << set.files.size() << " data and script files";
  if (!gnuplot.empty()) std::cout << " and " << set.images().size() - 0 << " images";
  std::cout << " to " << folder << ":";
  for (const report::FigureScript& s : set.scripts) {
    for (const std::string& img : gnuplot.empty() ? std::vector<std::string>{s.name} : s.images)
      std::cout << " " << img;
  }
  std::cout << "\n";
  return errors.empty() ? 0 : kExitFailure;
}

// one log drawn into one image file (the default panels, or --columns)
int PlotOneLog(const PlotArgs& a, const std::string& image) {
  const std::string& path = a.inputs[0];
  io::CheckOutputPath("--out", image);
  const Log log = LogFromCsv(io::ReadTextFile(path, "the log file"), path);
  const auto panels = a.columns.empty() ? report::DefaultPanels() : report::PanelsFromSpec(a.columns);
  if (panels.empty()) throw ConfigError("", "--columns", "\"" + a.columns + "\"", "names no column");
  report::FigureSet set;
  try {
    set = report::LogFigure(log, panels, a.title.empty() ? path : a.title, fs::path(image).filename().string());
  } catch (const std::out_of_range& e) {
    throw ConfigError(path, a.columns.empty() ? "(default panels)" : "--columns", a.columns, e.what());
  }
  const std::string folder = fs::path(image).parent_path().empty() ? "." : fs::path(image).parent_path().string();
  return Write(folder, set);
}

// logs and reports into a folder: one figure set of every log (a curve per log) and each report's figures
int PlotFigures(const PlotArgs& a) {
  if (fs::exists(a.out) && !fs::is_directory(a.out)) throw ConfigError("", "--out", a.out, "is a file, not a folder");
  if (!a.columns.empty())
    throw ConfigError("", "--columns", a.columns, "applies to one log drawn into one image (--out FIG.png)");
  report::FigureOptions opt;
  opt.svg = a.svg;
  // read and check every input before anything is written
  std::vector<Log> logs;
  std::vector<std::string> labels;
  report::FigureSet set;
  for (const std::string& in : a.inputs) {
    const std::string text = io::ReadTextFile(in, "the input");
    const std::string stem = fs::path(in).stem().string();
    if (EndsWith(in, ".json")) {
      const io::Json j = io::ParseJson(text, in);
      set.Append(report::ReportFigures(j, in, a.name.empty() ? stem : a.name + "_" + stem, opt));
    } else {
      logs.push_back(LogFromCsv(text, in));
      std::string label = stem;
      for (int k = 2; std::find(labels.begin(), labels.end(), label) != labels.end(); ++k)
        label = stem + "_" + std::to_string(k);
      labels.push_back(label);
    }
  }
  if (!logs.empty()) {
    std::vector<report::LabelledLog> runs;
    for (std::size_t i = 0; i < logs.size(); ++i) runs.push_back({labels[i], &logs[i]});
    const std::string stem = !a.name.empty() ? a.name : logs.size() == 1 ? labels[0] : "runs";
    try {
      set.Append(report::RunFigures(runs, stem, a.title.empty() ? stem : a.title, opt));
    } catch (const std::out_of_range& e) {
      throw ConfigError(a.inputs[0], "(figure columns)", "", e.what());
    }
  }
  return Write(a.out, set);
}

int Plot(const PlotArgs& a) {
  // the stem names files inside --out: a path ("../x", "a/b") would write beside or outside it
  if (!a.name.empty()) eval::CheckOutputStem(io::Location{"", "--name"}, a.name);
  // --out is an image (.png, .svg) or a folder: a name of another image format is neither made
  // into that image nor silently made into a folder named like a file
  if (!IsImage(a.out) && LooksLikeImageFile(a.out) && !fs::is_directory(a.out)) {
    throw ConfigError("",
                      "--out",
                      a.out,
                      "names a file plot cannot draw: one log is drawn into a .png or .svg file, figure sets into a "
                      "folder");
  }
  const bool one_log = a.inputs.size() == 1 && !EndsWith(a.inputs[0], ".json");
  if (one_log && (a.out.empty() || IsImage(a.out))) {
    return PlotOneLog(a, a.out.empty() ? fs::path(a.inputs[0]).replace_extension(".png").string() : a.out);
  }
  if (a.out.empty())
    throw ConfigError("", "--out", "", "figures of several inputs or of reports need an output folder (--out DIR)");
  if (IsImage(a.out))
    throw ConfigError("", "--out", a.out, "one image takes one CSV log; give a folder for several inputs");
  return PlotFigures(a);
}

}  // namespace

Command AddPlotCommand(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  Arguments args = AddSubcommand(app,
                                 "plot",
                                 "Figures (gnuplot) of CSV logs and JSON reports into a folder (--out DIR), or one log "
                                 "into one image (--out FIG.png|.svg)");
  args.Positionals("inputs",
                   &a->inputs,
                   "CSV logs (`run --log`; one figure set, one curve per log, labelled by file name) and/or JSON "
                   "reports (tune: convergence; fit: residuals; compare: metrics)")
      .Option("--out,-o",
              &a->out,
              "Output folder of the figure set; or FIG.png / FIG.svg for one log (default for one log: LOG.png)")
      .Option("--columns",
              &a->columns,
              "One log: panels of columns against time, \"a,b;c\" gives two panels (e.g. \"rho1_1,y1_1;xi1_2\")")
      .Option("--title", &a->title, "Figure title")
      .Option("--name", &a->name, "File-name stem of the figure set (default: the input's name)")
      .Flag("--svg", &a->svg, "Also render SVG images beside the PNGs (figure sets)");
  return {args.app(), [a] { return Plot(*a); }};
}

}  // namespace auv::app
