// A log-log line chart drawn into a host_sim Image (and written as PNG): axes with decade
// (1-2-5) grid lines and labels, one polyline with square markers per series, a legend and a
// title. Owns: LogLogPlot. Text uses the console font (src/psf_font.hpp) when it is
// installed; without it the chart is drawn without text.
#pragma once

#include <string>
#include <vector>

#include "src/image.hpp"

namespace fixel::bench {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // same length; points with x <= 0 or y <= 0 are skipped
};

struct LogLogPlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  int width = 720, height = 480;

  // Renders the chart. Throws std::invalid_argument when no series has a positive point.
  host::Image draw() const;
};

// Straight line of `thickness` pixels from (x0, y0) to (x1, y1), clipped to the image.
void draw_line(host::Image& img, int x0, int y0, int x1, int y1, host::Rgb8 c, int thickness = 1);

}  // namespace fixel::bench
