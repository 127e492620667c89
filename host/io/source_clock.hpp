// Every frame's time, as dualeye stamps its sources: `track` (host/io/frame_source) and the live capture
// (host/live) both take them from here, by the same rules.
#pragma once

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include "host/io/mono_source.hpp"

namespace dualeye {

inline double steady_s(std::chrono::steady_clock::time_point at) {
  return std::chrono::duration<double>(at.time_since_epoch()).count();
}

// A file's frame time, s from its first frame: a video's own (MonoSource::time_s: index / its rate), an image
// sequence's index / `fps`, since a sequence has no rate of its own.
inline double file_time_s(MonoSource& source, long frame, double fps) {
  return source.time_s(frame).value_or(static_cast<double>(frame) / fps);
}

// A camera's or pipeline's own time (each pipeline has its own base) is moved onto the steady clock by an
// offset, so the source's spacing is kept and both cameras share one clock. The offset is measured at the first
// frame with a time of its own, and lowered whenever a frame is grabbed sooner after its own time than any
// before: a first frame that waited in an appsink's queue would otherwise put the whole stream late. A frame
// without a time of its own, or with one that does not move on (OpenCV 4.6 answers CAP_PROP_POS_MSEC for
// GStreamer with the sink's position, which repeats while a queue drains), is stamped when grab() returned.
class SourceClock {
 public:
  double time_s(std::optional<double> source_s, std::chrono::steady_clock::time_point grabbed) {
    const double grabbed_s = steady_s(grabbed);
    if (!source_s || (last_source_s_ && *source_s <= *last_source_s_)) return grabbed_s;
    last_source_s_ = source_s;
    offset_s_ = std::min(offset_s_, grabbed_s - *source_s);
    return *source_s + offset_s_;
  }

 private:
  double offset_s_ = std::numeric_limits<double>::infinity();
  std::optional<double> last_source_s_;
};

// One source's frame times, by these rules: a file's own, a camera's or pipeline's clock on the steady clock.
// grab() is timed here, so the grab's moment is the one SourceClock falls back to. `track`'s stereo sources and
// `ledtrack`'s one camera read through it.
class StampedSource {
 public:
  StampedSource(std::unique_ptr<MonoSource> source, double fps) : source_(std::move(source)), fps_(fps) {}

  bool grab(long frame) {
    if (!source_->grab(frame)) return false;
    const auto grabbed = std::chrono::steady_clock::now();
    time_s_ = source_->real_time() ? clock_.time_s(source_->time_s(frame), grabbed)
                                   : file_time_s(*source_, frame, fps_);
    return true;
  }
  MonoSource& operator*() const { return *source_; }
  MonoSource* operator->() const { return source_.get(); }
  double time_s() const { return time_s_; }  // of the last frame grabbed

 private:
  std::unique_ptr<MonoSource> source_;
  double fps_;
  SourceClock clock_;
  double time_s_ = 0;
};

}  // namespace dualeye
