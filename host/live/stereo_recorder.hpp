// Recording both raw streams of a live run, so that `servo --replay DIR` (host/live/replay.hpp) gets the same
// frames and times back. The folder holds:
//   left.mkv, right.mkv  FFV1 (VideoFormat::ffv1), or left.avi, right.avi uncompressed BGRA (VideoFormat::raw);
//                        both lossless, verified to read back bit-identical BGR through OpenCV's FFmpeg backend
//   frames.csv           one row per pair: pair,time_s,left_s,right_s (shortest text that reads back exactly)
//   recording.json       {"fps": <the rate the run was recorded at>, "video": "ffv1" or "raw"}
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include <opencv2/videoio.hpp>

#include "host/live/live_stereo.hpp"
#include "host/live/recording_files.hpp"

namespace dualeye::live {

class StereoRecorder {
 public:
  // InputError naming the path when the folder cannot be created or a file in it cannot be written.
  // FFV1 (the default) cannot keep up with two 640x480 streams at 30 fps on a 2-core machine; raw can, at
  // 74 MB/s of disk.
  StereoRecorder(const std::filesystem::path& dir, double fps, recording::VideoFormat format = recording::VideoFormat::ffv1);
  ~StereoRecorder();  // closes; an error at that point is lost, so call close() to see it
  StereoRecorder(const StereoRecorder&) = delete;
  StereoRecorder& operator=(const StereoRecorder&) = delete;

  // Queues the pair for the encoder thread; blocks while the queue is full (a recording never loses frames).
  // The pair's images are shared, not copied: the caller must not draw into them. Throws the encoder's
  // InputError (naming the file and pair) once it has failed.
  void write(const LivePair& pair);
  // Encodes what is queued and flushes the files; throws the encoder's error. Also done by the destructor.
  void close();
  long waits() const;  // how often write() found the queue full and waited

 private:
  void encode();
  void encode_pair(const LivePair& pair);

  std::filesystem::path dir_;
  double fps_;
  recording::VideoFormat format_;
  std::ofstream frames_;
  cv::VideoWriter left_, right_;
  cv::Size size_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<LivePair> queue_;
  std::exception_ptr error_;
  bool closing_ = false;
  long waits_ = 0;
  std::thread encoder_;
};

}  // namespace dualeye::live
