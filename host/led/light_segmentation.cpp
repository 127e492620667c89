#include "host/led/light_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <numeric>

#include <opencv2/imgproc.hpp>

namespace dualeye::led {

void to_hsv(const cv::Mat& bgr, cv::Mat& hsv) { cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV); }

void white_mask(const cv::Mat& hsv, const LedParams& params, cv::Mat& mask) {
  cv::inRange(hsv, cv::Scalar(0, 0, params.white_v_min), cv::Scalar(255, params.white_s_max, 255), mask);
}

void find_contours(const cv::Mat& mask, std::vector<Contour>& contours) {
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
}

namespace {

// The pixels on the contour's closed path, its vertices included: an edge from (x0, y0) to (x1, y1) passes
// through gcd(|dx|, |dy|) of them past its start (CHAIN_APPROX_SIMPLE keeps only horizontal, vertical and
// diagonal runs, whose every step is a pixel).
double boundary_pixels(const Contour& contour) {
  double n = 0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const cv::Point d = contour[(i + 1) % contour.size()] - contour[i];
    n += std::gcd(std::abs(d.x), std::abs(d.y));
  }
  return n;
}

}  // namespace

Blob measure(const Contour& contour) {
  Blob blob;
  cv::Point2f centre;
  float radius = 0;
  cv::minEnclosingCircle(contour, centre, radius);
  // The contour runs through the centres of its outermost pixels, and each pixel reaches half a pixel further.
  blob.radius_px = radius + 0.5;
  // cv::contourArea is the area inside the path through the pixel centres: 0 for a core of one pixel or a
  // line, 1 for a 2x2 square, about a core's perimeter / 2 short of its pixels at any size, which is most of a
  // far light's few. Pick's theorem gives the pixels themselves, inside the path and on it: A + B / 2 + 1.
  blob.area_px = cv::contourArea(contour) + boundary_pixels(contour) / 2 + 1;
  const cv::Moments m = cv::moments(contour);
  // A contour of one pixel or one line has no area: its enclosing circle's centre is the best there is.
  blob.centre_px = m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(centre);
  return blob;
}

bool passes_area(const Blob& blob, const LedParams& params) {
  return blob.area_px >= params.min_area_px && blob.area_px <= params.max_area_px;
}

bool passes_shape(const Blob& blob, const LedParams& params) {
  const double circle = std::numbers::pi * blob.radius_px * blob.radius_px;
  return circle > 0 && blob.area_px / circle >= params.min_circularity;
}

namespace {

// The colour a hue (OpenCV's 0..179, 2 degrees a step) falls in, or -1; the windows never overlap, as
// hue_half_width_deg is at most 60.
int hue_class(int hue, double half_width_deg) {
  const double deg = 2.0 * hue;
  for (int c = 0; c < 3; ++c) {
    const double d = std::abs(std::remainder(deg - 120.0 * c, 360.0));
    if (d <= half_width_deg) return c;
  }
  return -1;
}

}  // namespace

std::array<int, 3> colour_counts(const cv::Mat& hsv, const Blob& blob, const LedParams& params) {
  // A lookup per hue: 180 entries, so each pixel costs a comparison pair and one load.
  std::array<signed char, 180> class_of{};
  for (int h = 0; h < 180; ++h) class_of[h] = static_cast<signed char>(hue_class(h, params.hue_half_width_deg));
  // Ring 0 is the paper's circle; ring k the k-th pixel of growth past it.
  const double r0 = params.colour_radius_factor * blob.radius_px;
  const int rings = static_cast<int>(std::ceil(params.colour_reach_px)) + 1;
  const double r = r0 + params.colour_reach_px;
  std::vector<std::array<int, 3>> per_ring(rings, std::array<int, 3>{});
  const int x0 = std::max(0, static_cast<int>(std::floor(blob.centre_px.x - r)));
  const int x1 = std::min(hsv.cols - 1, static_cast<int>(std::ceil(blob.centre_px.x + r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(blob.centre_px.y - r)));
  const int y1 = std::min(hsv.rows - 1, static_cast<int>(std::ceil(blob.centre_px.y + r)));
  for (int y = y0; y <= y1; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    const double dy = y - blob.centre_px.y;
    for (int x = x0; x <= x1; ++x) {
      const double dx = x - blob.centre_px.x;
      const double d2 = dx * dx + dy * dy;
      if (d2 > r * r) continue;
      const cv::Vec3b& p = row[x];
      if (p[1] < params.colour_s_min || p[2] < params.colour_v_min) continue;
      const int c = class_of[std::min<int>(p[0], 179)];
      if (c < 0) continue;
      const int ring = d2 <= r0 * r0 ? 0 : std::min(rings - 1, static_cast<int>(std::ceil(std::sqrt(d2) - r0)));
      ++per_ring[ring][c];
    }
  }
  // Outward from the core until a colour has colour_min_px: the nearest hue is the light's own, a neighbour's
  // glow lies farther out (the halos of the default marker's lights 14 px apart at 4 m overlap).
  std::array<int, 3> counts{};
  for (const auto& ring : per_ring) {
    for (int c = 0; c < 3; ++c) counts[c] += ring[c];
    if (*std::max_element(counts.begin(), counts.end()) >= params.colour_min_px) break;
  }
  return counts;
}

std::optional<LedColour> predominant_colour(const std::array<int, 3>& counts, const LedParams& params) {
  const auto best = std::max_element(counts.begin(), counts.end());
  if (*best < params.colour_min_px) return std::nullopt;
  return static_cast<LedColour>(best - counts.begin());  // counts are in LedColour's order: red, green, blue
}

}  // namespace dualeye::led
