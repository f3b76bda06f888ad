#pragma once
/// @file figures.hpp
/// Every figure auvtune draws, rendered by gnuplot from data files and scripts it writes: the
/// paper's figures of a set of runs (3-D trajectories against the reference, position-error
/// components with the metric windows shaded, actuator outputs, speed and angles, the GAPPC/PPC
/// envelopes with the errors inside them), any panels of one log (`run --plot`, `plot LOG`), the
/// metrics of a comparison table, the tuner's convergence and the fitter's residuals.
///
/// The data (`.dat`, whitespace-separated with a `#` header) and the scripts (`.gp`) are plain files,
/// so a figure can be restyled and re-rendered with `gnuplot NAME.gp` inside the output folder.
/// Logs are thinned to a few thousand rows for the data files, keeping the first, last, smallest
/// and largest value of every plotted column in each stretch, so no peak is lost.

#include <string>
#include <utility>
#include <vector>

#include "auv/io/json.hpp"
#include "auv/log.hpp"

namespace auv::report {

/// A file of a figure set, relative to the output folder.
struct FigureFile {
  std::string name;
  std::string content;
};

/// One gnuplot script and the images it writes.
struct FigureScript {
  std::string name;                 // the .gp file
  std::vector<std::string> images;  // what it renders
};

/// Files, and the scripts among them to render.
struct FigureSet {
  std::vector<FigureFile> files;
  std::vector<FigureScript> scripts;
  void Append(FigureSet other);
  /// Every image of every script.
  std::vector<std::string> images() const;
};

struct FigureOptions {
  bool png{true};        // pngcairo, 1000 x 700
  bool svg{false};       // svg, same size
  int max_points{2500};  // stretches a log is thinned to (each keeps its extremes)
  /// time windows shaded in the error figure, s (clipped to the logged time range)
  std::vector<std::pair<double, double>> windows{{450.0, 650.0}, {1900.0, 2200.0}};
};

/// One logged run, labelled (a suite label, or a file name).
struct LabelledLog {
  std::string label;
  const Log* log{nullptr};
};

/// The colour of the i-th label of a table (the same in every figure of it), as "#rrggbb".
std::string LabelColour(std::size_t i);

/// Figures of one or more runs of the same scenario, file names starting with `stem`:
/// STEM_trajectory, STEM_position_error, STEM_inputs_speeds_angles and, for every run whose log
/// has envelope columns (rho1_*), STEM_envelopes_LABEL. Depth axes point down. Throws
/// std::out_of_range naming a missing column (the state, input and reference columns are required).
FigureSet RunFigures(const std::vector<LabelledLog>& runs,
                     const std::string& stem,
                     const std::string& title,
                     const FigureOptions& options);

/// One panel of a log figure: columns drawn against a common abscissa.
struct PlotPanel {
  std::string title;
  std::string x;                // column of the abscissa
  std::vector<std::string> ys;  // columns of the ordinates
  std::string ylabel;           // axis label ("" = the columns)
  bool track{false};            // the horizontal track: y east against x north with the reference, equal axes
  bool depth{false};            // the depth axis points down
};

/// The default panels: horizontal track with the reference, depth with the reference (pointing
/// down), position-error norm, surge force, pitch and yaw moments.
std::vector<PlotPanel> DefaultPanels();
/// One panel per `;`-separated group of comma-separated columns against time ("a,b;c").
std::vector<PlotPanel> PanelsFromSpec(const std::string& spec);

/// One figure of one log: the panels stacked, rendered to `image` (PNG or SVG by its extension),
/// with its data (STEM.dat) and script (STEM.gp), STEM the image's name without extension.
/// Throws std::out_of_range naming a column the log lacks.
FigureSet LogFigure(const Log& log,
                    const std::vector<PlotPanel>& panels,
                    const std::string& title,
                    const std::string& image);

/// Figures of a JSON report: "tune" -> STEM_convergence (best and current objective against the
/// evaluation count); "fit" -> STEM_residuals (RMS residual per channel, and the validation
/// prediction error when present); "compare" -> STEM_metrics (every paper metric per run label,
/// beside the paper's values when the suite has them). Throws ConfigError for a report that does
/// not conform to the report schema, or of a kind without figures (run: plot its CSV log).
/// One metric over many runs: values[label][scenario] (NaN: no value, e.g. a diverged run).
struct LabelledSamples {
  std::string metric, unit;
  std::vector<std::vector<double>> values;
};
/// Figures of many runs per label on a common scenario set: STEM_ecdf (a panel per metric, each
/// label's empirical distribution function) and, for each parameter (a value per scenario),
/// STEM_vs_NAME (each metric against the parameter, one colour per label).
FigureSet DistributionFigures(const std::vector<std::string>& labels,
                              const std::vector<LabelledSamples>& metrics,
                              const std::vector<std::pair<std::string, std::vector<double>>>& parameters,
                              const std::string& stem,
                              const std::string& title,
                              const FigureOptions& options);

FigureSet ReportFigures(io::JsonView report,
                        const std::string& display_name,
                        const std::string& stem,
                        const FigureOptions& options);

/// Path of the gnuplot executable ($AUVTUNE_GNUPLOT if set, else `gnuplot` on $PATH), or "" if none.
std::string FindGnuplot();

/// Writes the data and scripts of `set` into `folder` (created if needed) and, when `gnuplot` is
/// not empty, renders every script. Files are staged in a private subfolder (removed on SIGINT and
/// SIGTERM too) and renamed into place, so no half-written figure is ever visible. A script that
/// fails loses only its own images: the message of each failure is returned, the other figures are
/// written. Throws std::runtime_error on I/O failure.
std::vector<std::string> WriteFigures(const std::string& folder, const FigureSet& set, const std::string& gnuplot);

}  // namespace auv::report
