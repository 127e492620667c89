// What stands between the scene's radiance and the images the tracker gets besides the sensor: the lens's blur
// and the camera's JPEG encoder (Scene::optics).
#pragma once

#include <opencv2/core.hpp>

namespace dualeye::sim {

// Blurs a linear radiance image (CV_32FC3) in place with a Gaussian PSF of sigma_px pixels; 0 leaves it sharp.
// The image border is mirrored: the water goes on outside the frame.
void apply_psf(cv::Mat& radiance, double sigma_px);

// The 8-bit BGR image after a JPEG encoder and decoder at `quality` (1..100); quality 0 returns it as it is.
cv::Mat jpeg_round_trip(const cv::Mat& bgr, int quality);

}  // namespace dualeye::sim
