// Time-series figures as PNG, drawn with OpenCV (no plotting library on the vehicle PC): stacked panels sharing
// one time axis, as in the papers' figures (fitness, x, y, z, yaw error, thrust against time), with the state
// changes marked as labelled vertical lines and the states as coloured bands.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace dualeye {

struct PlotSeries {
  std::string label;      // legend text
  std::vector<double> y;  // one value per TimeFigure::time_s entry; NaN leaves a gap
};

struct PlotPanel {
  std::string title;    // e.g. "y error (mm)"
  std::vector<PlotSeries> series;
  std::vector<double> guides = {};  // horizontal dashed lines (e.g. +-20 mm tolerance, the 0.6 threshold)
  // y range; when lo >= hi the range is the data's, padded, and always includes the guides
  double y_lo = 0, y_hi = 0;
};

struct TimeMarker {
  double time_s = 0;
  std::string label;  // drawn at the top of the first panel, e.g. "docking"
};

struct TimeBand {  // a shaded span of the time axis, e.g. one state
  double from_s = 0, to_s = 0;
  std::string label;
};

struct TimeFigure {
  std::string title;
  std::vector<double> time_s;  // increasing
  std::vector<PlotPanel> panels;
  std::vector<TimeMarker> markers;
  std::vector<TimeBand> bands;  // bands with the same label get the same colour; a legend lists them
  // Labels that take the first colours in this order, used or not, so that figures of different runs colour the
  // same label alike; other labels follow in order of first appearance.
  std::vector<std::string> band_order;
};

// Draws the figure: panel_height_px per panel plus title, axis labels and legends. Ticks at round numbers.
// Throws std::invalid_argument naming the panel and the series when a series' length is not time_s's, and when
// the size is too small to draw (host/io/plot_axes.hpp has the layout and the limits).
cv::Mat render_figure(const TimeFigure& figure, int width_px = 1400, int panel_height_px = 190);
// render_figure, written as PNG. Throws InputError naming the path when it cannot be written.
void write_figure_png(const TimeFigure& figure, const std::string& path);

}  // namespace dualeye
