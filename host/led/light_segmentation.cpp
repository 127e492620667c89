#include "host/led/light_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace dualeye::led {

void to_hsv(const cv::Mat& bgr, cv::Mat& hsv) { cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV); }

void white_mask(const cv::Mat& hsv, const LedParams& params, cv::Mat& mask) {
  cv::inRange(hsv, cv::Scalar(0, 0, params.white_v_min), cv::Scalar(255, params.white_s_max, 255), mask);
}

void find_contours(const cv::Mat& mask, std::vector<Contour>& contours) {
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
}

Blob measure(const Contour& contour) {
  Blob blob;
  cv::Point2f centre;
  float radius = 0;
  cv::minEnclosingCircle(contour, centre, radius);
  blob.radius_px = radius;
  blob.area_px = cv::contourArea(contour);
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
  std::array<int, 3> counts{};
  const double r = params.colour_radius_factor * std::max(blob.radius_px, 0.5);
  const int x0 = std::max(0, static_cast<int>(std::floor(blob.centre_px.x - r)));
  const int x1 = std::min(hsv.cols - 1, static_cast<int>(std::ceil(blob.centre_px.x + r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(blob.centre_px.y - r)));
  const int y1 = std::min(hsv.rows - 1, static_cast<int>(std::ceil(blob.centre_px.y + r)));
  for (int y = y0; y <= y1; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    const double dy = y - blob.centre_px.y;
    for (int x = x0; x <= x1; ++x) {
      const double dx = x - blob.centre_px.x;
      if (dx * dx + dy * dy > r * r) continue;
      const cv::Vec3b& p = row[x];
      if (p[1] < params.colour_s_min || p[2] < params.colour_v_min) continue;
      const int c = class_of[std::min<int>(p[0], 179)];
      if (c >= 0) ++counts[c];
    }
  }
  return counts;
}

std::optional<LedColour> predominant_colour(const std::array<int, 3>& counts, const LedParams& params) {
  const auto best = std::max_element(counts.begin(), counts.end());
  if (*best < params.colour_min_px) return std::nullopt;
  return static_cast<LedColour>(best - counts.begin());  // counts are in LedColour's order: red, green, blue
}

}  // namespace dualeye::led
