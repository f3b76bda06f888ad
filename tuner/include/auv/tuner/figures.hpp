#pragma once
/// @file figures.hpp
/// The paper's figures, rendered by gnuplot from data files and scripts auvtune writes: 3-D
/// trajectories against the reference (paper Fig. 2/5), position-error components with the metric
/// windows shaded (Fig. 3/6), actuator outputs, speed and angles (Fig. 4/7), the GAPPC/PPC
/// envelopes rho with the errors inside them, the tuner's convergence and the fitter's residuals.
///
/// The data (`.dat`, whitespace-separated with a `#` header) and the scripts (`.gp`) are plain files,
/// so a figure can be restyled and re-rendered with `gnuplot NAME.gp` inside the output folder.

#include <string>
#include <utility>
#include <vector>

#include "auv/simulator.hpp"

namespace auv {

/// A file of a figure set, relative to the output folder.
struct FigureFile {
  std::string name;
  std::string content;
};

/// Files and the scripts among them to render.
struct FigureSet {
  std::vector<FigureFile> files;
  std::vector<std::string> scripts;  // names of the .gp files
  std::vector<std::string> images;   // names of the images the scripts write
};

struct FigureOptions {
  bool png{true};   // pngcairo, 1000 x 700
  bool svg{false};  // svg, same size
  int max_points{2500};  // rows per data file (the log is decimated, the last row kept)
  /// time windows shaded in the error figure, s (clipped to the logged time range)
  std::vector<std::pair<double, double>> windows{{450.0, 650.0}, {1900.0, 2200.0}};
};

/// One logged run, labelled (usually by the controller name).
struct LabelledLog {
  std::string label;
  const Log* log{nullptr};
};

/// Figures of one or more runs of the same scenario, file names starting with `stem`:
/// STEM_trajectory, STEM_position_error, STEM_inputs_speeds_angles and, for every run whose log
/// has envelope columns (rho1_*), STEM_envelopes_LABEL. Throws std::out_of_range naming a missing
/// column (the state, input and reference columns are required).
FigureSet RunFigures(const std::vector<LabelledLog>& runs,
                     const std::string& stem,
                     const std::string& title,
                     const FigureOptions& options);

/// Figures of a JSON report: "tune" -> STEM_convergence (best and current objective against the
/// evaluation count); "fit" -> STEM_residuals (RMS residual per channel, and the validation
/// prediction error when present); "compare" -> STEM_metrics (ours against the paper per metric).
/// Throws ConfigError (file, JSON path, value, rule) for a report that is malformed, does not
/// conform to the report schema, or is of a kind without figures (run: plot its CSV log).
FigureSet ReportFigures(const std::string& report_text,
                        const std::string& display_name,
                        const std::string& stem,
                        const FigureOptions& options);

/// Path of the gnuplot executable ($AUVTUNE_GNUPLOT if set, else `gnuplot` on $PATH), or "" if none.
std::string FindGnuplot();

/// Runs gnuplot on every script of `set` inside `folder`. Returns "" on success, else the message
/// of the first failure.
std::string RenderFigures(const std::string& gnuplot, const std::string& folder, const FigureSet& set);

/// Writes the data and scripts of `set` into `folder` (created if needed) and, when `gnuplot` is not
/// empty, renders the images. Files are staged in a private subfolder and renamed into place, so no
/// half-written figure is ever visible. Returns "" or the rendering error (data and scripts are
/// written anyway; images only when every script succeeded). Throws std::runtime_error on I/O failure.
std::string WriteFigures(const std::string& folder, const FigureSet& set, const std::string& gnuplot);

}  // namespace auv
