#include "host/io/plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <utility>

#include "dualeye/errors.hpp"
#include "host/io/plot_axes.hpp"

namespace dualeye {
namespace {

using plot::FigureLayout;
using plot::PanelLayout;

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kInk(30, 30, 30);          // text
const cv::Scalar kFrameColour(70, 70, 70);  // frames and tick marks
const cv::Scalar kGridColour(228, 228, 228);
const cv::Scalar kGuideColour(120, 120, 120);
const cv::Scalar kMarkerColour(60, 60, 60);
constexpr double kTitleScale = 0.75, kPanelTitleScale = 0.55, kLegendScale = 0.5, kMarkerLabelScale = 0.45;
constexpr int kShift = 4;  // sub-pixel coordinates for the series, in 1/16 px
constexpr double kSubPixel = 1 << kShift;

cv::Size text_size(const std::string& text, double scale, int thickness, int* baseline = nullptr) {
  int unused = 0;
  return cv::getTextSize(text, kFont, scale, thickness, baseline ? baseline : &unused);
}

void text(cv::Mat& canvas, const std::string& s, cv::Point baseline_left, double scale, int thickness = 1,
          const cv::Scalar& colour = kInk) {
  cv::putText(canvas, s, baseline_left, kFont, scale, colour, thickness, cv::LINE_AA);
}

// canvas(area) = canvas(area) * (1 - alpha) + colour * alpha, clipped to the canvas.
void blend(cv::Mat& canvas, cv::Rect area, const cv::Scalar& colour, double alpha) {
  area &= cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (area.empty()) return;
  cv::Mat roi = canvas(area);
  cv::addWeighted(roi, 1 - alpha, cv::Mat(roi.size(), roi.type(), colour), alpha, 0, roi);
}

int column_of(const FigureLayout& layout, double t) { return cvRound(layout.time.to_px(t)); }

void check_lengths(const TimeFigure& figure) {
  for (const PlotPanel& panel : figure.panels)
    for (const PlotSeries& series : panel.series)
      if (series.y.size() != figure.time_s.size())
        throw std::invalid_argument("plot panel \"" + panel.title + "\": series \"" + series.label + "\" has " +
                                    std::to_string(series.y.size()) + " values for " +
                                    std::to_string(figure.time_s.size()) + " times");
}

// The distinct band labels: band_order first, then the others in order of first appearance; a band's colour is
// its label's index here.
std::vector<std::string> band_labels(const TimeFigure& figure) {
  std::vector<std::string> labels = figure.band_order;
  for (const TimeBand& band : figure.bands)
    if (std::find(labels.begin(), labels.end(), band.label) == labels.end()) labels.push_back(band.label);
  return labels;
}

int band_index(const std::vector<std::string>& labels, const std::string& label) {
  return static_cast<int>(std::find(labels.begin(), labels.end(), label) - labels.begin());
}

void draw_title(cv::Mat& canvas, const std::string& title) {
  if (title.empty()) return;
  const cv::Size size = text_size(title, kTitleScale, 2);
  text(canvas, title, {(canvas.cols - size.width) / 2, (plot::kTitleHeightPx + size.height) / 2 + 2}, kTitleScale,
       2);
}

// One row under the title: a swatch of each used band label's tint (edged in its colour) and the label.
void draw_band_legend(cv::Mat& canvas, const TimeFigure& figure, const std::vector<std::string>& labels, int left) {
  const int row_top = plot::kTitleHeightPx, swatch_w = 26, swatch_h = 14;
  int x = left;
  for (int i = 0; i < static_cast<int>(labels.size()); ++i) {
    const auto used = [&](const TimeBand& band) { return band.label == labels[i]; };
    if (std::none_of(figure.bands.begin(), figure.bands.end(), used)) continue;
    const cv::Rect swatch(x, row_top + (plot::kBandLegendHeightPx - swatch_h) / 2 - 2, swatch_w, swatch_h);
    cv::rectangle(canvas, swatch, plot::band_tint(i), cv::FILLED);
    cv::rectangle(canvas, swatch, plot::band_base_colour(i), 1);
    const cv::Size size = text_size(labels[i], kLegendScale, 1);
    text(canvas, labels[i], {x + swatch_w + 6, swatch.y + (swatch_h + size.height) / 2}, kLegendScale);
    x += swatch_w + 6 + size.width + 24;
  }
}

void draw_bands(cv::Mat& canvas, const TimeFigure& figure, const std::vector<std::string>& labels,
                const FigureLayout& layout, const cv::Rect& frame) {
  for (const TimeBand& band : figure.bands) {
    if (!std::isfinite(band.from_s) || !std::isfinite(band.to_s)) continue;
    const int first = std::max(frame.x, column_of(layout, std::min(band.from_s, band.to_s)));
    const int last = std::min(frame.x + frame.width - 1, column_of(layout, std::max(band.from_s, band.to_s)));
    if (first > last) continue;
    blend(canvas, {first, frame.y, last - first + 1, frame.height},
          plot::band_base_colour(band_index(labels, band.label)), plot::kBandAlpha);
  }
}

void draw_grid(cv::Mat& canvas, const FigureLayout& layout, const PanelLayout& panel) {
  const cv::Rect& f = panel.frame;
  for (const double t : layout.time_ticks) {
    const int x = column_of(layout, t);
    cv::line(canvas, {x, f.y}, {x, f.y + f.height - 1}, kGridColour, 1);
  }
  for (const double v : panel.y_ticks) {
    const int y = cvRound(panel.y.to_px(v));
    cv::line(canvas, {f.x, y}, {f.x + f.width - 1, y}, kGridColour, 1);
  }
}

void draw_guides(cv::Mat& canvas, const PlotPanel& data, const PanelLayout& panel) {
  constexpr int kDash = 8, kGap = 5;
  const cv::Rect& f = panel.frame;
  for (const double g : data.guides) {
    if (!std::isfinite(g)) continue;
    const int y = cvRound(panel.y.to_px(g));
    if (y < f.y || y >= f.y + f.height) continue;
    for (int x = f.x; x < f.x + f.width; x += kDash + kGap)
      cv::line(canvas, {x, y}, {std::min(x + kDash - 1, f.x + f.width - 1), y}, kGuideColour, 1);
  }
}

void draw_markers(cv::Mat& canvas, const TimeFigure& figure, const FigureLayout& layout, const cv::Rect& frame) {
  for (const TimeMarker& marker : figure.markers) {
    if (!std::isfinite(marker.time_s)) continue;
    const int x = column_of(layout, marker.time_s);
    if (x < frame.x || x >= frame.x + frame.width) continue;
    cv::line(canvas, {x, frame.y}, {x, frame.y + frame.height - 1}, kMarkerColour, 1);
  }
}

// Runs of finite points as anti-aliased polylines, clipped to the frame; a lone point as a dot.
void draw_series(cv::Mat& canvas, const std::vector<double>& time_s, const PlotSeries& series,
                 const FigureLayout& layout, const PanelLayout& panel, const cv::Scalar& colour) {
  cv::Mat area = canvas(panel.frame);
  const auto sub_pixel = [](double px, int origin) {
    return cvRound(std::clamp(px - origin, -1e5, 1e5) * kSubPixel);
  };
  std::vector<cv::Point> run;
  const auto flush = [&] {
    if (run.size() == 1) cv::circle(area, run[0], 3 << kShift, colour, cv::FILLED, cv::LINE_AA, kShift);
    if (run.size() > 1) cv::polylines(area, run, false, colour, 2, cv::LINE_AA, kShift);
    run.clear();
  };
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i]) || !std::isfinite(series.y[i])) {
      flush();
      continue;
    }
    run.emplace_back(sub_pixel(layout.time.to_px(time_s[i]), panel.frame.x),
                     sub_pixel(panel.y.to_px(series.y[i]), panel.frame.y));
  }
  flush();
}

void draw_axes(cv::Mat& canvas, const FigureLayout& layout, const PanelLayout& panel, bool time_labels) {
  const cv::Rect& f = panel.frame;
  cv::rectangle(canvas, f, kFrameColour, 1);
  for (const double v : panel.y_ticks) {
    const int y = cvRound(panel.y.to_px(v));
    cv::line(canvas, {f.x - 5, y}, {f.x - 1, y}, kFrameColour, 1);
    const std::string label = plot::tick_label(v, panel.y_step);
    const cv::Size size = text_size(label, plot::kTickFontScale, 1);
    text(canvas, label, {f.x - plot::kTickLabelGapPx - size.width, y + size.height / 2}, plot::kTickFontScale);
  }
  const int bottom = f.y + f.height - 1;
  for (const double t : layout.time_ticks) {
    const int x = column_of(layout, t);
    cv::line(canvas, {x, bottom + 1}, {x, bottom + 5}, kFrameColour, 1);
    if (!time_labels) continue;
    const std::string label = plot::tick_label(t, layout.time_step);
    const cv::Size size = text_size(label, plot::kTickFontScale, 1);
    text(canvas, label, {x - size.width / 2, bottom + 10 + size.height}, plot::kTickFontScale);
  }
  if (time_labels) {
    const std::string label = "time (s)";
    const cv::Size size = text_size(label, kLegendScale, 1);
    text(canvas, label, {f.x + (f.width - size.width) / 2, bottom + 44}, kLegendScale);
  }
}

// The panel's title at the left of the strip above its frame, the series legend at the right of it; the legend
// goes inside the frame's top-right corner, on a white box, when the strip has no room for both: that box is
// returned (an empty one otherwise).
cv::Rect draw_panel_labels(cv::Mat& canvas, const PlotPanel& data, const PanelLayout& panel) {
  const cv::Rect& f = panel.frame;
  const int strip_baseline = f.y - 8;
  int title_end = f.x;
  if (!data.title.empty()) {
    text(canvas, data.title, {f.x, strip_baseline}, kPanelTitleScale);
    title_end = f.x + text_size(data.title, kPanelTitleScale, 1).width;
  }
  constexpr int kLine = 22, kLineGap = 6, kEntryGap = 20;
  std::vector<std::pair<int, int>> entries;  // series index, label width
  int width = 0;
  for (int i = 0; i < static_cast<int>(data.series.size()); ++i) {
    if (data.series[i].label.empty()) continue;
    const int w = text_size(data.series[i].label, kLegendScale, 1).width;
    width += (entries.empty() ? 0 : kEntryGap) + kLine + kLineGap + w;
    entries.emplace_back(i, w);
  }
  if (entries.empty()) return {};
  int x = f.x + f.width - width, baseline = strip_baseline;
  cv::Rect inside;
  if (x < title_end + 30) {
    x = std::max(f.x + 8, f.x + f.width - 8 - width);
    baseline = f.y + 20;
    inside = cv::Rect(x - 6, f.y + 4, width + 12, 22) & f;
    blend(canvas, inside, kWhite, 0.85);
  }
  for (const auto& [i, w] : entries) {
    const int y = baseline - 5;
    cv::line(canvas, {x, y}, {x + kLine, y}, plot::series_colour(i), 2, cv::LINE_AA);
    text(canvas, data.series[i].label, {x + kLine + kLineGap, baseline}, kLegendScale);
    x += kLine + kLineGap + w + kEntryGap;
  }
  return inside;
}

// Each marker's label at the top of the first frame, right of its line (left of it near the right edge), on a
// white box; a label that would overlap one already placed (or the legend box `avoid`) goes a row lower, up to
// four rows.
void draw_marker_labels(cv::Mat& canvas, const TimeFigure& figure, const FigureLayout& layout,
                        const cv::Rect& frame, const cv::Rect& avoid) {
  constexpr int kRowHeight = 18, kPad = 3;
  const auto row_top = [&](int row) { return frame.y + 3 + row * kRowHeight; };
  const int rows = std::clamp((frame.height - 8) / kRowHeight, 1, 4);
  std::vector<std::vector<std::pair<int, int>>> taken(static_cast<std::size_t>(rows));  // x extents per row
  for (int r = 0; r < rows; ++r)
    if (!avoid.empty() && row_top(r) < avoid.y + avoid.height && avoid.y < row_top(r) + kRowHeight - 2)
      taken[static_cast<std::size_t>(r)].emplace_back(avoid.x, avoid.x + avoid.width - 1);
  std::vector<const TimeMarker*> markers;
  for (const TimeMarker& m : figure.markers)
    if (std::isfinite(m.time_s) && !m.label.empty()) markers.push_back(&m);
  std::stable_sort(markers.begin(), markers.end(),
                   [](const TimeMarker* a, const TimeMarker* b) { return a->time_s < b->time_s; });
  for (const TimeMarker* marker : markers) {
    const int x_line = column_of(layout, marker->time_s);
    if (x_line < frame.x || x_line >= frame.x + frame.width) continue;
    int baseline_offset = 0;
    const cv::Size size = text_size(marker->label, kMarkerLabelScale, 1, &baseline_offset);
    int x = x_line + 5;
    if (x + size.width + kPad > frame.x + frame.width - 2) x = x_line - 5 - size.width;
    const std::pair<int, int> extent{x - kPad, x + size.width + kPad};
    int row = -1, least_crowded = 0, least_end = std::numeric_limits<int>::max();
    for (int r = 0; r < rows && row < 0; ++r) {
      bool free = true;
      int end = std::numeric_limits<int>::min();
      for (const auto& [a, b] : taken[static_cast<std::size_t>(r)]) {
        free = free && (extent.second + 4 < a || extent.first > b + 4);
        end = std::max(end, b);
      }
      if (free) row = r;
      if (end < least_end) least_end = end, least_crowded = r;
    }
    if (row < 0) row = least_crowded;
    taken[static_cast<std::size_t>(row)].push_back(extent);
    const int top = row_top(row);
    blend(canvas, {extent.first, top, extent.second - extent.first, kRowHeight - 2}, kWhite, 0.7);
    text(canvas, marker->label, {x, top + (kRowHeight - 2 + size.height) / 2 - 1}, kMarkerLabelScale, 1,
         kMarkerColour);
  }
}

}  // namespace

cv::Mat render_figure(const TimeFigure& figure, int width_px, int panel_height_px) {
  check_lengths(figure);
  const FigureLayout layout = plot::layout_figure(figure, width_px, panel_height_px);
  cv::Mat canvas(layout.size, CV_8UC3, kWhite);
  draw_title(canvas, figure.title);
  const std::vector<std::string> labels = band_labels(figure);
  const int left = layout.panels.empty() ? plot::kRightMarginPx : layout.panels.front().frame.x;
  if (!figure.bands.empty()) draw_band_legend(canvas, figure, labels, left);

  cv::Rect first_legend;  // the first panel's legend, when it is inside the frame
  for (std::size_t p = 0; p < layout.panels.size(); ++p) {
    const PanelLayout& panel = layout.panels[p];
    const PlotPanel& data = figure.panels[p];
    draw_bands(canvas, figure, labels, layout, panel.frame);
    draw_grid(canvas, layout, panel);
    draw_guides(canvas, data, panel);
    draw_markers(canvas, figure, layout, panel.frame);
    for (std::size_t s = 0; s < data.series.size(); ++s)
      draw_series(canvas, figure.time_s, data.series[s], layout, panel, plot::series_colour(static_cast<int>(s)));
    draw_axes(canvas, layout, panel, p + 1 == layout.panels.size());
    const cv::Rect legend = draw_panel_labels(canvas, data, panel);
    if (p == 0) first_legend = legend;
  }
  if (!layout.panels.empty())
    draw_marker_labels(canvas, figure, layout, layout.panels.front().frame, first_legend);
  return canvas;
}

void write_figure_png(const TimeFigure& figure, const std::string& path) {
  const cv::Mat image = render_figure(figure);
  // Encoded here and written with a stream rather than cv::imwrite: PNG whatever the path's extension, and a
  // failure to open or write is reported rather than logged by OpenCV.
  std::vector<unsigned char> png;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, png);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (ok) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    ok = static_cast<bool>(out);
  }
  if (!ok) throw InputError(path + ": cannot write PNG");
}

}  // namespace dualeye
