// Stereo frames from image sequences (printf patterns), video files, camera indices, GStreamer pipelines
// ending in appsink, or one side-by-side stream.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace dualeye {

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  // Next pair, 8-bit BGR. False at the end of the stream. Throws InputError naming the frame index and source
  // when a frame cannot be decoded or the left and right sizes differ.
  virtual bool read(cv::Mat& left, cv::Mat& right) = 0;
  virtual double fps() const = 0;        // 0 when the source does not say
  virtual long frame_count() const = 0;  // -1 when unknown (cameras, pipelines)
};

// Throws InputError naming the source when it does not open.
std::unique_ptr<StereoSource> open_stereo_pair(const std::string& left, const std::string& right);
std::unique_ptr<StereoSource> open_side_by_side(const std::string& source);

}  // namespace dualeye
