// The full search as a figure, like the papers' "full search vs GA" plots: the grid's fitness as a heat map
// over its two axes, the GA's genes as dots, the GA's best as a cross and the grid's best as a circle, a
// colour bar with the fitness scale, and a two-line title with the frame and the numbers.
//
// Layout (px): kFigureWidthPx x kFigureHeightPx. The map is the kMapSizePx square at (kMapLeftPx, kMapTopPx);
// cell (i, j) of the grid covers 1/n of it each way, axes[0] increasing to the right, axes[1] upward. Tick
// labels (mm, or degrees from the GA's rotation) under and left of the map, the colour bar right of it.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "host/analysis/grid_search.hpp"
#include "host/io/plot_axes.hpp"

namespace dualeye::analysis {

inline constexpr int kFigureWidthPx = 800, kFigureHeightPx = 740;
inline constexpr int kMapLeftPx = 80, kMapTopPx = 80, kMapSizePx = 600;

// BGR. Genes on the viridis map: white dots ringed in black read on its dark blue and its yellow alike.
inline const cv::Scalar kGeneColour{255, 255, 255};
inline const cv::Scalar kGaBestColour{0, 0, 255};      // cross
inline const cv::Scalar kGridBestColour{255, 0, 255};  // circle

struct HeatmapAxes {
  plot::LinearAxis across, up;  // mm to pixel column / row
};
HeatmapAxes heatmap_axes(const GridResult& grid);

struct FullSearchFigure {
  const GridResult& grid;
  GridPoint ga_best;
  std::vector<GridPoint> genes;  // those outside the map are left out
  long frame = 0;
};

cv::Mat render_full_search(const FullSearchFigure& figure);
// Throws InputError naming the path when it cannot be written; the format follows its extension.
void write_full_search_png(const FullSearchFigure& figure, const std::string& path);

}  // namespace dualeye::analysis
