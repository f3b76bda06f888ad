#pragma once
/// @file plot.hpp
/// Self-contained SVG plots of a run log: track, error, inputs and any chosen signals.

#include <string>
#include <vector>

#include "auv/simulator.hpp"

namespace auv {

/// One panel: several series drawn against a common x column.
struct PlotPanel {
  std::string title;
  std::string x;                  // column name of the abscissa
  std::vector<std::string> ys;    // column names of the ordinates
  bool equal_axes{false};         // same scale on both axes (for tracks)
};

/// The default figure: horizontal track (y east vs x north, vehicle and reference), depth,
/// position-error norm, surge force, pitch and yaw moments.
std::vector<PlotPanel> DefaultPanels();
/// One panel per comma-separated group "a,b;c" of columns against time.
std::vector<PlotPanel> PanelsFromSpec(const std::string& spec);

/// Renders the panels (stacked vertically) as an SVG document. Series are decimated to at most
/// `max_points` points each. Throws std::out_of_range naming a column the log lacks.
std::string PlotSvg(const Log& log, const std::vector<PlotPanel>& panels, const std::string& title,
                    int max_points = 2000);

}  // namespace auv
