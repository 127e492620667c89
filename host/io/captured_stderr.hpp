// Third-party libraries print their own lines (libpng's warnings, OpenCV's imread and backends, GLib and
// GStreamer, FFmpeg) straight to file descriptor 2, beside the one `dualeye:` line a failure is allowed. While
// one of these objects lives, whatever is written to fd 2 lands in a temporary file instead; the caller turns
// what matters of it into its own message.
#pragma once

#include <mutex>
#include <string>

namespace dualeye {

class CapturedStderr {
 public:
  CapturedStderr();
  ~CapturedStderr();  // restores fd 2
  CapturedStderr(const CapturedStderr&) = delete;
  CapturedStderr& operator=(const CapturedStderr&) = delete;

  // The first non-empty line captured so far, without its line break; empty when nothing was printed.
  std::string first_line();

 private:
  std::unique_lock<std::mutex> lock_;  // one capture at a time in the process: fd 2 is shared by all threads
  int saved_ = -1;
  int file_ = -1;
};

}  // namespace dualeye
