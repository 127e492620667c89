// The engine's non-owning view of an OpenCV image: the one place where cv::Mat meets ImageViewBGR.
#pragma once

#include <stdexcept>

#include <opencv2/core.hpp>

#include "dualeye/image.hpp"

namespace dualeye {

// `bgr` must be 8-bit, 3-channel and outlive the view.
inline ImageViewBGR view_of(const cv::Mat& bgr) {
  if (!bgr.empty() && bgr.type() != CV_8UC3) throw std::invalid_argument("view_of: image is not 8-bit BGR");
  return {bgr.data, bgr.cols, bgr.rows, static_cast<std::ptrdiff_t>(bgr.step[0])};
}

}  // namespace dualeye
