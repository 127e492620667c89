// Pairing left and right frames by their capture times, with no threads or cameras in it: the live capture
// feeds it under its lock, and tests feed it timestamps.
#pragma once

#include <array>
#include <chrono>
#include <optional>

#include <opencv2/core.hpp>

namespace dualeye::live {

struct LiveFrame {
  cv::Mat image;
  double time_s = 0;                              // capture time on the steady clock, s
  std::chrono::steady_clock::time_point grabbed;  // when grab() returned
};

enum class Camera { left = 0, right = 1 };

struct FramePair {
  LiveFrame left, right;
};

// Each camera has one slot for its newest frame not yet used, and there is one slot for the newest pair not
// yet taken. When a frame arrives:
//  - an unused frame of the same camera in its slot is dropped as overwritten;
//  - if the other camera's slot holds a frame within the tolerance, the two become the ready pair (an untaken
//    ready pair is dropped: its two frames count as overwritten);
//  - if it holds one further away, the older of the two is dropped as unpaired, right then: each camera's
//    times only grow, so every later frame of the other camera is further from it still.
// A frame of a camera that has ended therefore waits until the other camera pairs it or passes it.
class Pairing {
 public:
  explicit Pairing(double tolerance_s) : tolerance_s_(tolerance_s) {}

  void add(Camera camera, LiveFrame frame);
  std::optional<FramePair> take();  // the ready pair, once
  bool has_pair() const { return ready_.has_value(); }
  bool waiting(Camera camera) const { return slot(camera).has_value(); }  // a frame waits for a partner
  long unpaired() const { return unpaired_; }
  long overwritten() const { return overwritten_; }

 private:
  std::optional<LiveFrame>& slot(Camera camera) { return slots_[static_cast<int>(camera)]; }
  const std::optional<LiveFrame>& slot(Camera camera) const { return slots_[static_cast<int>(camera)]; }

  double tolerance_s_;
  std::array<std::optional<LiveFrame>, 2> slots_;
  std::optional<FramePair> ready_;
  long unpaired_ = 0, overwritten_ = 0;
};

}  // namespace dualeye::live
