// Stereo frames from image sequences (printf patterns), video files, camera indices, GStreamer pipelines
// ending in appsink, or one side-by-side stream.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "host/io/mono_source.hpp"

namespace dualeye {

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  // Next pair, 8-bit BGR. False at the end of the stream. Throws InputError naming the frame index and source
  // when a frame cannot be decoded or the left and right sizes differ.
  virtual bool read(cv::Mat& left, cv::Mat& right) = 0;
  virtual double fps() const = 0;        // 0 when the source does not say
  virtual long frame_count() const = 0;  // -1 when unknown (cameras, pipelines)
  // The last pair's time, s, as the live capture stamps frames (host/io/source_clock.hpp): a file's from its
  // first frame (a video's index / its rate, an image sequence's index / the rate it was opened with), a
  // camera's or pipeline's own clock (CAP_PROP_POS_MSEC) moved onto the steady clock. A pair of sources: the mean
  // of the two.
  virtual double time_s() const = 0;
};

// `fps`: the rate of an image sequence, which has none of its own, for its times. Throws InputError naming the
// source when it does not open.
std::unique_ptr<StereoSource> open_stereo_pair(const std::string& left, const std::string& right,
                                               double fps = kDefaultFps);
std::unique_ptr<StereoSource> open_side_by_side(const std::string& source, double fps = kDefaultFps);

}  // namespace dualeye
