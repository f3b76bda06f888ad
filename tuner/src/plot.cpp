#include "auv/tuner/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace auv {
namespace {

constexpr int kWidth = 900, kPanelHeight = 260, kLeft = 80, kRight = 20, kTop = 40, kBottom = 45;
const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

std::string Escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

// "nice" tick step for a range
double TickStep(double range) {
  const double raw = range / 5.0;
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10.0 * mag;
}

}  // namespace

std::vector<PlotPanel> DefaultPanels() {
  return {
      {"horizontal track (vehicle, reference)", "y", {"x"}, true},
      {"depth z [m] (vehicle, reference)", "t", {"z", "z_d"}, false},
      {"position error |eta_1 - eta_1d| [m]", "t", {"err_norm"}, false},
      {"surge force tau_1 [N]", "t", {"tau1"}, false},
      {"pitch and yaw moments tau_2, tau_3 [N m]", "t", {"tau2", "tau3"}, false},
  };
}

std::vector<PlotPanel> PanelsFromSpec(const std::string& spec) {
  std::vector<PlotPanel> panels;
  std::stringstream groups(spec);
  std::string group;
  while (std::getline(groups, group, ';')) {
    PlotPanel p;
    p.x = "t";
    std::stringstream cols(group);
    std::string c;
    while (std::getline(cols, c, ',')) {
      if (!c.empty()) p.ys.push_back(c);
    }
    if (p.ys.empty()) continue;
    for (const auto& y : p.ys) p.title += (p.title.empty() ? "" : ", ") + y;
    panels.push_back(p);
  }
  return panels;
}

std::string PlotSvg(const Log& log, const std::vector<PlotPanel>& panels, const std::string& title, int max_points) {
  const std::size_t rows = log.rows();
  const std::size_t stride = std::max<std::size_t>(1, rows / std::max(1, max_points));
  const int height = kTop + static_cast<int>(panels.size()) * (kPanelHeight + kBottom) + 10;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(kWidth) + "\" height=\"" +
                    std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + std::to_string(kWidth / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" +
         Escape(title) + "</text>\n";
  for (std::size_t pi = 0; pi < panels.size(); ++pi) {
    const PlotPanel& p = panels[pi];
    // a track panel also draws the reference (x_d against y_d)
    std::vector<std::pair<std::size_t, std::size_t>> series;  // (x column, y column)
    const std::size_t xc = log.column(p.x);
    for (const std::string& y : p.ys) series.emplace_back(xc, log.column(y));
    if (p.equal_axes && p.x == "y" && p.ys.size() == 1 && p.ys[0] == "x") {
      series.emplace_back(log.column("y_d"), log.column("x_d"));
    }
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const auto& [cx, cy] : series) {
      for (std::size_t r = 0; r < rows; r += stride) {
        const double xv = log.at(r, cx), yv = log.at(r, cy);
        if (!std::isfinite(xv) || !std::isfinite(yv)) continue;
        x0 = std::min(x0, xv);
        x1 = std::max(x1, xv);
        y0 = std::min(y0, yv);
        y1 = std::max(y1, yv);
      }
    }
    if (!(x1 > x0)) x1 = x0 + 1.0;
    if (!(y1 > y0)) {
      y0 -= 0.5;
      y1 += 0.5;
    }
    const double top = kTop + static_cast<double>(pi) * (kPanelHeight + kBottom);
    const double w = kWidth - kLeft - kRight, h = kPanelHeight - 20;
    if (p.equal_axes) {
      // same metres per pixel on both axes, centred
      const double scale = std::max((x1 - x0) / w, (y1 - y0) / h);
      const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
      x0 = cx - 0.5 * w * scale;
      x1 = cx + 0.5 * w * scale;
      y0 = cy - 0.5 * h * scale;
      y1 = cy + 0.5 * h * scale;
    }
    auto X = [&](double v) { return kLeft + (v - x0) / (x1 - x0) * w; };
    auto Y = [&](double v) { return top + 20 + h - (v - y0) / (y1 - y0) * h; };
    svg += "<text x=\"" + Num(kLeft) + "\" y=\"" + Num(top + 12) + "\" font-size=\"13\">" + Escape(p.title) + "</text>\n";
    svg += "<rect x=\"" + Num(kLeft) + "\" y=\"" + Num(top + 20) + "\" width=\"" + Num(w) + "\" height=\"" + Num(h) +
           "\" fill=\"none\" stroke=\"#444\"/>\n";
    // ticks and grid
    const double sx = TickStep(x1 - x0), sy = TickStep(y1 - y0);
    // at most a dozen ticks, counted by index so that a degenerate range cannot loop forever
    const double fx = std::ceil(x0 / sx) * sx, fy = std::ceil(y0 / sy) * sy;
    for (int i = 0; i <= 12; ++i) {
      const double v = fx + i * sx;
      if (v > x1 + 1e-9 * sx) break;
      svg += "<line x1=\"" + Num(X(v)) + "\" y1=\"" + Num(top + 20) + "\" x2=\"" + Num(X(v)) + "\" y2=\"" +
             Num(top + 20 + h) + "\" stroke=\"#ddd\"/>\n";
      svg += "<text x=\"" + Num(X(v)) + "\" y=\"" + Num(top + 20 + h + 15) + "\" text-anchor=\"middle\">" +
             Num(std::abs(v) < 1e-12 * sx ? 0.0 : v) + "</text>\n";
    }
    for (int i = 0; i <= 12; ++i) {
      const double v = fy + i * sy;
      if (v > y1 + 1e-9 * sy) break;
      svg += "<line x1=\"" + Num(kLeft) + "\" y1=\"" + Num(Y(v)) + "\" x2=\"" + Num(kLeft + w) + "\" y2=\"" + Num(Y(v)) +
             "\" stroke=\"#ddd\"/>\n";
      svg += "<text x=\"" + Num(kLeft - 6) + "\" y=\"" + Num(Y(v) + 4) + "\" text-anchor=\"end\">" +
             Num(std::abs(v) < 1e-12 * sy ? 0.0 : v) + "</text>\n";
    }
    svg += "<text x=\"" + Num(kLeft + w / 2) + "\" y=\"" + Num(top + 20 + h + 32) + "\" text-anchor=\"middle\">" +
           Escape(p.x == "t" ? "t [s]" : p.x + " [m]") + "</text>\n";
    // series and legend
    for (std::size_t si = 0; si < series.size(); ++si) {
      const char* colour = kColours[si % 6];
      std::string pts;
      for (std::size_t r = 0; r < rows; r += stride) {
        const double xv = log.at(r, series[si].first), yv = log.at(r, series[si].second);
        if (!std::isfinite(xv) || !std::isfinite(yv)) continue;
        pts += Num(X(xv)) + "," + Num(Y(yv)) + " ";
      }
      svg += "<polyline fill=\"none\" stroke=\"" + std::string(colour) + "\" stroke-width=\"1.3\"" +
             (si > 0 && p.equal_axes ? " stroke-dasharray=\"5,3\"" : "") + " points=\"" + pts + "\"/>\n";
      const std::string label = p.equal_axes ? (si == 0 ? "vehicle" : "reference") : log.columns[series[si].second];
      const double lx = kLeft + w - 150, ly = top + 36 + 16 * static_cast<double>(si);
      svg += "<line x1=\"" + Num(lx) + "\" y1=\"" + Num(ly - 4) + "\" x2=\"" + Num(lx + 24) + "\" y2=\"" + Num(ly - 4) +
             "\" stroke=\"" + colour + "\" stroke-width=\"2\"/>\n";
      svg += "<text x=\"" + Num(lx + 30) + "\" y=\"" + Num(ly) + "\">" + Escape(label) + "</text>\n";
    }
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace auv
