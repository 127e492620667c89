// Writes the overlay pictures (host/io/overlay_drawing): a path ending in .avi/.mp4/.mkv is a video, else a
// folder of PNGs, 0000.png on.
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace dualeye {

class OverlayWriter {
 public:
  OverlayWriter(const std::string& path, double fps);  // InputError when it cannot be created
  void write(const cv::Mat& canvas);  // InputError when it cannot be written

 private:
  std::string path_;
  double fps_;
  bool video_ = false;
  long index_ = 0;
  cv::VideoWriter writer_;
};

}  // namespace dualeye
