// Live stereo for `dualeye servo`: one capture thread per camera keeps only its newest frame, stamped on one
// steady clock for both cameras; left and right are paired by those times within a tolerance, and every frame
// that is not used is counted as unpaired or overwritten. Sources as `track` takes them (host/io/mono_source).
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace dualeye::live {

struct LivePair {
  cv::Mat left, right;             // 8-bit BGR, owned by the pair (never overwritten by a later grab)
  double left_s = 0, right_s = 0;  // each frame's capture time, s, on the steady clock (time_since_epoch)
  double time_s = 0;               // the pair's time: (left_s + right_s) / 2
  std::chrono::steady_clock::time_point grabbed;  // when the later of the two frames was grabbed (latency starts here)
  long index = 0;                                 // number of pairs delivered before this one (a replay: as recorded)
};

struct LiveCounters {
  long frames_left = 0, frames_right = 0;  // frames grabbed per camera
  long pairs = 0;                          // pairs delivered by next()
  long unpaired = 0;     // frames dropped because no frame of the other camera was within the tolerance
  long overwritten = 0;  // frames dropped because a newer frame of the same camera arrived before they were used
};

enum class LiveStatus { pair, timeout, ended };

struct LiveOptions {
  double pair_tolerance_s = 0.010;  // left and right pair when their times differ by at most this
  double fps = 0;                   // for sources without a rate of their own (image sequences); 0: 30
};

class LiveStereo {
 public:
  virtual ~LiveStereo() = default;
  // Waits up to `wait` for a pair newer than the last one returned. pair: `out` is filled. timeout: none came.
  // ended: a source has ended (a file's last frame, a pipeline's EOS) and every pair that could still be made
  // has been delivered. Throws InputError naming the source ("<source>: frame 12 cannot be decoded ...",
  // "<source>: stopped: <why>") when a capture thread failed: its exception is carried to the caller's thread,
  // and every later call throws it again.
  virtual LiveStatus next(LivePair& out, std::chrono::milliseconds wait) = 0;
  virtual double frame_period_s() const = 0;  // 1 / the source's frame rate; 1/30 when it gives none
  // True when a camera or pipeline delivers at its own rate: then its end is a device gone or a pipeline
  // finished, not a recording played to its last frame.
  virtual bool real_time() const = 0;
  // The sources as opened, for messages: "<left> and <right>", or the one side-by-side source.
  virtual const std::string& name() const = 0;
  virtual LiveCounters counters() const = 0;
};

// Timestamps: a camera's or pipeline's own time (CAP_PROP_POS_MSEC) mapped onto the steady clock, else the
// steady clock when grab() returned. Files (videos, image sequences) play in real time at their frame rate
// (options.fps for image sequences), as a camera would deliver them: frame k is due at the start + k / fps and
// stamped with that time, so a slow consumer sees overwritten frames, not a slowed film.
// Throws InputError "<source>: cannot open..." as `track` does.
std::unique_ptr<LiveStereo> open_live_pair(const std::string& left, const std::string& right, const LiveOptions& options);
// One thread; the halves of each frame are a pair by construction (both stamped with the frame's time).
std::unique_ptr<LiveStereo> open_live_side_by_side(const std::string& source, const LiveOptions& options);

}  // namespace dualeye::live
