// Paper 004's steps from the undistorted frame to colour-classified contours, each a function of its own
// (Algorithm 1 lines 6-11; sections II.C-II.G): HSV conversion, the white high-intensity mask, contour
// detection, the area and shape filters and the colour detection. The noise filter, which needs the past
// frames, is host/led/noise_filter.hpp.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "host/files/led_params.hpp"
#include "host/led/led_candidate.hpp"

namespace dualeye::led {

using Contour = std::vector<cv::Point>;

// II.C: 8-bit BGR to OpenCV's 8-bit HSV (H 0..179 in 2-degree steps, S and V 0..255). `hsv` is reused.
void to_hsv(const cv::Mat& bgr, cv::Mat& hsv);

// II.D: 255 where V >= white_v_min and S <= white_s_max (the saturated white centre of a light), else 0.
void white_mask(const cv::Mat& hsv, const LedParams& params, cv::Mat& mask);

// II.E: the outer contours of the mask (cv::findContours, RETR_EXTERNAL: a light's ring never counts twice).
void find_contours(const cv::Mat& mask, std::vector<Contour>& contours);

// The contour's centroid, enclosing radius and area.
Blob measure(const Contour& contour);

// II.F, the first two filters in the paper's order: area within [min_area_px, max_area_px] ...
bool passes_area(const Blob& blob, const LedParams& params);
// ... and the shape: area over the minimum enclosing circle's area at least min_circularity.
bool passes_shape(const Blob& blob, const LedParams& params);

// II.G: the pixels of the red, green and blue masks (hue within hue_half_width_deg of 0, 120, 240 degrees, S >=
// colour_s_min, V >= colour_v_min) inside the circle of colour_radius_factor x the blob's radius around its
// centre, in LedColour's order; when no colour has colour_min_px there, inside the circle grown a pixel at a
// time (up to colour_reach_px) to the first radius where one has. Counted on the HSV image directly, inside the
// circle's box only, so that no full-frame mask is built per colour.
std::array<int, 3> colour_counts(const cv::Mat& hsv, const Blob& blob, const LedParams& params);

// The colour with the most pixels; none when that count is under colour_min_px (the paper's "no predominant
// colour": the contour is dropped). A tie goes to the first in LedColour's order.
std::optional<LedColour> predominant_colour(const std::array<int, 3>& counts, const LedParams& params);

}  // namespace dualeye::led
