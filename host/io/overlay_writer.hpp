// Writes the stereo frames with the best model drawn: dashed circles per sphere in its class colour, as in the
// papers' figures, left and right side by side. A path ending in .avi/.mp4/.mkv is a video, else a PNG folder.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "dualeye/marker.hpp"
#include "dualeye/tracker.hpp"

namespace dualeye {

class OverlayWriter {
 public:
  OverlayWriter(const std::string& path, double fps);  // InputError when it cannot be created
  void write(const cv::Mat& left, const cv::Mat& right, const Marker& marker,
             const std::vector<ProjectedSphere>& model, double fitness);

 private:
  std::string path_;
  double fps_;
  bool video_ = false;
  long index_ = 0;
  cv::VideoWriter writer_;
};

}  // namespace dualeye
