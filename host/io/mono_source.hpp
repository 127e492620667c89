// One camera's stream, as `track` (frame_source) and the live capture (host/live) read it: image sequences
// (printf patterns read with imread, signatures checked), video files, camera indices and GStreamer pipelines
// ending in appsink, with every failure an InputError naming the source and the frame.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <opencv2/core.hpp>

namespace dualeye {

// The rate a source without one of its own (an image sequence) is taken to have when the user gives none.
inline constexpr double kDefaultFps = 30;

// Reading is split into grab and retrieve so that two unsynchronised cameras are grabbed as close together in
// time as possible, as OpenCV recommends, before either frame is decoded.
class MonoSource {
 public:
  explicit MonoSource(std::string name) : name_(std::move(name)) {}
  virtual ~MonoSource() = default;

  virtual bool grab(long frame) = 0;         // false at the end of the stream
  virtual cv::Mat retrieve(long frame) = 0;  // the grabbed frame, 8-bit BGR, its own pixels; InputError when undecodable
  virtual double fps() const = 0;            // the rate the source gives now; 0 when it gives none
  virtual long frame_count() const = 0;
  virtual std::optional<long> first_index() const { return std::nullopt; }  // image sequences only
  virtual std::string file_of(long /*frame*/) const { return {}; }          // image sequences only
  // The grabbed frame's time on the source's own clock, s: a camera's or pipeline's CAP_PROP_POS_MSEC when it
  // is > 0, a video file's index / fps; none for image sequences (and whatever else does not say).
  virtual std::optional<double> time_s(long frame) = 0;
  // True for cameras and pipelines, which deliver frames at their own rate; files are read as fast as asked.
  virtual bool real_time() const = 0;

  const std::string& name() const { return name_; }
  // InputError "<source>: frame 12 <what> (<file>)": the counter from 0, as in the pose output, and the file.
  [[noreturn]] void fail(long frame, const std::string& what) const;

 private:
  std::string name_;
};

// "640x480", for messages about sizes that differ.
inline std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

// A side-by-side frame's halves, left then right: views into `both`, so no copy is made. InputError naming the
// source and frame when `both` is an odd number of pixels wide.
std::pair<cv::Mat, cv::Mat> split_halves(const MonoSource& source, long frame, const cv::Mat& both);

// Whether a grab runs inside a CapturedStderr. `track` captures it, so GStreamer's and FFmpeg's lines never
// reach the user; a live capture thread does not, because a grab blocks until the camera's next frame and
// fd 2 (and the capture lock, one for the process) would then be taken from every other thread nearly all the
// time: the other camera's thread would wait for it, and the program's own log lines would be swallowed.
enum class GrabStderr { captured, shown };

// `first`: for an image sequence, the index to start at (the other side's, so the two stay paired); else 0 or
// 1, as OpenCV finds it. Throws InputError "<source>: cannot open..." when the source does not open.
std::unique_ptr<MonoSource> open_mono(const std::string& source, std::optional<long> first = std::nullopt,
                                      GrabStderr grab_stderr = GrabStderr::captured);

}  // namespace dualeye
