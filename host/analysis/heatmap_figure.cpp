#include "host/analysis/heatmap_figure.hpp"

#include <algorithm>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dualeye/errors.hpp"

namespace dualeye::analysis {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kBlack(0, 0, 0);
constexpr int kBarGapPx = 24, kBarWidthPx = 22, kTickPx = 5;

void text(cv::Mat& canvas, const std::string& s, cv::Point baseline_left, double scale = plot::kTickFontScale) {
  cv::putText(canvas, s, baseline_left, kFont, scale, kInk, 1, cv::LINE_AA);
}

int text_width(const std::string& s, double scale = plot::kTickFontScale) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

struct FitnessScale {
  double lo = 0, hi = 1;
};

FitnessScale fitness_scale(const GridResult& grid) {
  const auto [lo, hi] = std::minmax_element(grid.fitness.begin(), grid.fitness.end());
  // A flat grid (nothing seen anywhere) still needs a span to colour and tick.
  return *hi > *lo ? FitnessScale{*lo, *hi} : FitnessScale{*lo - 0.5, *lo + 0.5};
}

std::uint8_t level(const FitnessScale& scale, double f) {
  return cv::saturate_cast<std::uint8_t>((f - scale.lo) / (scale.hi - scale.lo) * 255.0);
}

void draw_map(cv::Mat& canvas, const GridResult& grid, const FitnessScale& scale) {
  const int n0 = static_cast<int>(grid.n[0]), n1 = static_cast<int>(grid.n[1]);
  cv::Mat levels(n1, n0, CV_8U);
  for (int j = 0; j < n1; ++j)
    for (int i = 0; i < n0; ++i)
      levels.at<std::uint8_t>(n1 - 1 - j, i) = level(scale, grid.fitness[static_cast<std::size_t>(j) * n0 + i]);
  cv::Mat big, colour;
  cv::resize(levels, big, {kMapSizePx, kMapSizePx}, 0, 0, cv::INTER_NEAREST);
  cv::applyColorMap(big, colour, cv::COLORMAP_VIRIDIS);
  colour.copyTo(canvas(cv::Rect(kMapLeftPx, kMapTopPx, kMapSizePx, kMapSizePx)));
  cv::rectangle(canvas, cv::Rect(kMapLeftPx - 1, kMapTopPx - 1, kMapSizePx + 2, kMapSizePx + 2), kInk);
}

std::string axis_title(const GridResult& grid, int slot) {
  const int axis = grid.spec.axes[slot];
  return std::string(axis_name(axis)) + (is_rotation(axis) ? " (deg from the GA's rotation)" : " (mm)");
}

void draw_axes(cv::Mat& canvas, const GridResult& grid, const HeatmapAxes& axes) {
  const int bottom = kMapTopPx + kMapSizePx;
  const double lo0 = grid.value(0, 0), hi0 = grid.value(0, grid.n[0] - 1);
  const double step0 = plot::nice_step(hi0 - lo0, 6);
  for (const double v : plot::nice_ticks(lo0, hi0, 6)) {
    const int x = cvRound(axes.across.to_px(v));
    cv::line(canvas, {x, bottom}, {x, bottom + kTickPx}, kInk);
    const std::string label = plot::tick_label(v, step0);
    text(canvas, label, {x - text_width(label) / 2, bottom + kTickPx + 16});
  }
  const double lo1 = grid.value(1, 0), hi1 = grid.value(1, grid.n[1] - 1);
  const double step1 = plot::nice_step(hi1 - lo1, 6);
  for (const double v : plot::nice_ticks(lo1, hi1, 6)) {
    const int y = cvRound(axes.up.to_px(v));
    cv::line(canvas, {kMapLeftPx - kTickPx, y}, {kMapLeftPx, y}, kInk);
    const std::string label = plot::tick_label(v, step1);
    text(canvas, label, {kMapLeftPx - kTickPx - 4 - text_width(label), y + 5});
  }
  const std::string across = axis_title(grid, 0) + ", left camera frame";
  text(canvas, across, {kMapLeftPx + (kMapSizePx - text_width(across, 0.5)) / 2, bottom + 46}, 0.5);
  text(canvas, axis_title(grid, 1), {8, kMapTopPx - 8}, 0.5);
}

void draw_colour_bar(cv::Mat& canvas, const FitnessScale& scale) {
  const int left = kMapLeftPx + kMapSizePx + kBarGapPx;
  cv::Mat levels(kMapSizePx, 1, CV_8U), colour;
  for (int r = 0; r < kMapSizePx; ++r)
    levels.at<std::uint8_t>(r) = cv::saturate_cast<std::uint8_t>(255.0 * (kMapSizePx - 1 - r) / (kMapSizePx - 1));
  cv::applyColorMap(levels, colour, cv::COLORMAP_VIRIDIS);
  cv::resize(colour, colour, {kBarWidthPx, kMapSizePx}, 0, 0, cv::INTER_NEAREST);
  colour.copyTo(canvas(cv::Rect(left, kMapTopPx, kBarWidthPx, kMapSizePx)));
  cv::rectangle(canvas, cv::Rect(left - 1, kMapTopPx - 1, kBarWidthPx + 2, kMapSizePx + 2), kInk);
  const plot::LinearAxis axis{scale.lo, scale.hi, double(kMapTopPx + kMapSizePx - 1), double(kMapTopPx)};
  const double step = plot::nice_step(scale.hi - scale.lo, 8);
  for (const double v : plot::nice_ticks(scale.lo, scale.hi, 8)) {
    const int y = cvRound(axis.to_px(v));
    cv::line(canvas, {left + kBarWidthPx, y}, {left + kBarWidthPx + kTickPx, y}, kInk);
    text(canvas, plot::tick_label(v, step), {left + kBarWidthPx + kTickPx + 3, y + 5});
  }
  text(canvas, "fitness", {left - 6, kMapTopPx - 8}, 0.5);
}

void draw_points(cv::Mat& canvas, const FullSearchFigure& figure, const HeatmapAxes& axes) {
  const cv::Rect map(kMapLeftPx, kMapTopPx, kMapSizePx, kMapSizePx);
  const auto at = [&](const GridPoint& p) {
    return cv::Point(cvRound(axes.across.to_px(p.value[0])), cvRound(axes.up.to_px(p.value[1])));
  };
  // The map only: a gene far off the grid would otherwise be drawn over the ticks.
  cv::Mat inside = canvas(map);
  const cv::Point origin = map.tl();
  for (const GridPoint& gene : figure.genes) {
    const cv::Point p = at(gene);
    if (!map.contains(p)) continue;
    cv::circle(inside, p - origin, 4, kBlack, cv::FILLED, cv::LINE_AA);
    cv::circle(inside, p - origin, 2, kGeneColour, cv::FILLED, cv::LINE_8);
  }
  cv::drawMarker(inside, at(figure.ga_best) - origin, kGaBestColour, cv::MARKER_CROSS, 18, 2);
  cv::circle(inside, at(figure.grid.best) - origin, 10, kGridBestColour, 2, cv::LINE_AA);
}

std::string point_text(const GridResult& grid, const GridPoint& p) {
  char s[128];
  const int u = grid.spec.axes[0], v = grid.spec.axes[1];
  std::snprintf(s, sizeof s, "%s %.2f %s, %s %.2f %s, fitness %.4f", axis_name(u), p.value[0], axis_unit(u),
                axis_name(v), p.value[1], axis_unit(v), p.fitness);
  return s;
}

void draw_title(cv::Mat& canvas, const FullSearchFigure& figure) {
  const GridResult& grid = figure.grid;
  const std::string line = "full search, frame " + std::to_string(figure.frame) +
                           ": GA best to grid best " + gap_text(grid.spec, figure.ga_best, grid.best, GapStyle::prose) +
                           "; dots: GA genes";
  text(canvas, line, {kMapLeftPx, 22}, 0.6);
  const std::string numbers = "GA (cross) " + point_text(grid, figure.ga_best) + "   grid (circle) " +
                              point_text(grid, grid.best);
  text(canvas, numbers, {8, 46}, 0.4);
}

}  // namespace

HeatmapAxes heatmap_axes(const GridResult& grid) {
  const double half0 = grid.spec.step(0) / 2, half1 = grid.spec.step(1) / 2;
  const double lo0 = grid.value(0, 0) - half0, hi0 = grid.value(0, grid.n[0] - 1) + half0;
  const double lo1 = grid.value(1, 0) - half1, hi1 = grid.value(1, grid.n[1] - 1) + half1;
  return {{lo0, hi0, double(kMapLeftPx), double(kMapLeftPx + kMapSizePx)},
          {lo1, hi1, double(kMapTopPx + kMapSizePx), double(kMapTopPx)}};
}

cv::Mat render_full_search(const FullSearchFigure& figure) {
  cv::Mat canvas(kFigureHeightPx, kFigureWidthPx, CV_8UC3, cv::Scalar(255, 255, 255));
  const FitnessScale scale = fitness_scale(figure.grid);
  const HeatmapAxes axes = heatmap_axes(figure.grid);
  draw_map(canvas, figure.grid, scale);
  draw_axes(canvas, figure.grid, axes);
  draw_colour_bar(canvas, scale);
  draw_points(canvas, figure, axes);
  draw_title(canvas, figure);
  return canvas;
}

void write_full_search_png(const FullSearchFigure& figure, const std::string& path) {
  const cv::Mat image = render_full_search(figure);
  bool ok = false;
  try {
    // The figures go into docs/: the smallest PNG costs a few ms more here.
    ok = cv::imwrite(path, image, {cv::IMWRITE_PNG_COMPRESSION, 9});
  } catch (const cv::Exception&) {
    ok = false;  // an extension OpenCV has no encoder for
  }
  if (!ok) throw InputError(path + ": cannot write the image");
}

}  // namespace dualeye::analysis
