#include "host/sim/optics.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dualeye::sim {

void apply_psf(cv::Mat& radiance, double sigma_px) {
  if (sigma_px <= 0) return;
  // A zero kernel size lets OpenCV reach out to 4 sigma, where the Gaussian is under 1/2000 of its peak.
  cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), sigma_px, sigma_px, cv::BORDER_REFLECT_101);
}

cv::Mat jpeg_round_trip(const cv::Mat& bgr, int quality) {
  if (quality == 0) return bgr;
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw std::runtime_error("renderer: OpenCV cannot encode JPEG");
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

}  // namespace dualeye::sim
