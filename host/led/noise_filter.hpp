// Paper 004, section II.F, the third filter: "the previous positions of the detected contours are stored in an
// array so drastic changes of position from a frame to another are filtered". Our reading, which the paper
// leaves open: a contour survives when it lies within max_jump_px of any contour that reached this filter in
// the last history_frames frames. Every contour's position is remembered, the dropped ones too, so a light that
// persists is taken from its second frame on, and a sporadic one (a glint, a bubble) never. With nothing in the
// history (the first frame, or history_frames frames without a contour) every contour passes: there is no
// past to compare with, and the marker must be acquired.
#pragma once

#include <deque>
#include <vector>

#include "host/files/led_params.hpp"
#include "host/led/led_candidate.hpp"

namespace dualeye::led {

class NoiseFilter {
 public:
  explicit NoiseFilter(const LedParams& params) : max_jump_px_(params.max_jump_px), frames_(params.history_frames) {}

  // One frame: removes from `blobs` those that jumped, and remembers all of them.
  void apply(std::vector<Blob>& blobs);
  void reset() { history_.clear(); }

 private:
  bool near_history(const cv::Point2d& p) const;

  double max_jump_px_;
  std::size_t frames_;
  std::deque<std::vector<cv::Point2d>> history_;  // newest last; at most frames_ frames
  std::vector<cv::Point2d> spare_;                // the oldest frame's buffer, reused
};

}  // namespace dualeye::led
