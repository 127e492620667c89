#include "host/io/mono_source.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <regex>
#include <utility>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "host/io/captured_stderr.hpp"
#include "host/io/gstreamer_pipeline.hpp"
#include "host/io/image_file.hpp"
#include "dualeye/errors.hpp"

namespace dualeye {
namespace {
// A library's complaint as the end of our message: ": libpng error: Read Error".
std::string reason(const std::string& library_line) { return library_line.empty() ? "" : ": " + library_line; }

// Longer paths than the system's own limit cannot name a file; checked before any pattern is matched.
constexpr std::size_t kMaxSourceLength = 4096;

// A printf pattern of image files read with imread, rather than OpenCV's CAP_IMAGES, which ends silently at
// a missing or corrupt file. The stream ends after the last file of the pattern in its folder: a missing file
// before it is a gap, an error, and a missing file on one side only is one too.
class ImageSequence final : public MonoSource {
 public:
  // `first`: the index to start at (the other side's, so the two stay paired); else 0 or 1, as OpenCV finds it.
  ImageSequence(const std::string& pattern, std::optional<long> first) : MonoSource(pattern) {
    static const std::regex one_integer("([^%]|%%)*%0?[0-9]?[0-9]?d([^%]|%%)*");
    if (pattern.size() > kMaxSourceLength || !std::regex_match(pattern, one_integer))
      throw InputError(pattern.substr(0, 64) + (pattern.size() > 64 ? "...": "") +
                       ": cannot open: an image sequence needs one integer field such as %04d (width up to 99), "
                       "in a path of up to " + std::to_string(kMaxSourceLength) + " characters");
    if (!exists(0) && !exists(1))
      throw InputError(pattern + ": cannot open: neither " + file(0) + " nor " + file(1) + " exists");
    first_ = first.value_or(exists(0) ? 0 : 1);
    while (exists(first_ + count_)) ++count_;
    last_ = last_index();
  }

  bool grab(long frame) override {
    if (exists(first_ + frame)) return true;
    if (first_ + frame < last_) fail(frame, "missing, but " + file(last_) + " exists: the sequence has a gap");
    return false;
  }
  cv::Mat retrieve(long frame) override {
    ImageFile read = read_image_file(file(first_ + frame));
    if (!read.problem.empty()) fail(frame, read.problem);
    return read.image;
  }
  double fps() const override { return 0; }
  long frame_count() const override { return count_; }
  std::optional<double> time_s(long) override { return std::nullopt; }
  bool real_time() const override { return false; }
  std::optional<long> first_index() const override { return first_; }
  std::string file_of(long frame) const override { return file(first_ + frame); }

 private:
  std::string file(long index) const {
    const int n = std::snprintf(nullptr, 0, name().c_str(), static_cast<int>(index));
    std::string path(static_cast<std::size_t>(n), '\0');
    std::snprintf(path.data(), path.size() + 1, name().c_str(), static_cast<int>(index));
    return path;
  }
  bool exists(long index) const {
    std::error_code error;
    return std::filesystem::is_regular_file(file(index), error);
  }

  // The largest index whose file exists in the pattern's folder (the field in the file name); -1 when the
  // field is in a folder's name, and then a sequence ends at its first missing file.
  long last_index() const {
    const std::filesystem::path pattern(name());
    const std::string leaf = pattern.filename().string();
    if (leaf.find('%') == std::string::npos) return -1;
    const std::filesystem::path folder = pattern.parent_path().empty() ? "." : pattern.parent_path();
    long last = -1;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
      const std::string entry_name = entry.path().filename().string();
      const std::size_t digit = entry_name.find_first_of("0123456789");
      if (digit == std::string::npos) continue;
      long index = 0;
      const auto parsed = std::from_chars(entry_name.data() + digit, entry_name.data() + entry_name.size(), index).ec;
      // The first run of digits is the field only if the pattern prints exactly this name for it.
      if (parsed == std::errc() && index > last && index <= std::numeric_limits<int>::max() &&
          std::filesystem::path(file(index)).filename() == entry_name)
        last = index;
    }
    return last;
  }

  long first_ = 0, count_ = 0, last_ = -1;
};

// A camera index is a text of digits only (no sign) that fits an int.
std::optional<int> camera_index(const std::string& source) {
  int index = 0;
  const char* end = source.data() + source.size();
  const auto [stop, error] = std::from_chars(source.data(), end, index);
  const bool digits_only = !source.empty() && std::isdigit(static_cast<unsigned char>(source.front()));
  if (!digits_only || error != std::errc() || stop != end) return std::nullopt;
  return index;
}

// OpenCV logs a warning from every backend that fails to open a source; the user gets one line from us instead.
class QuietOpenCvLog {
 public:
  QuietOpenCvLog() : previous_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR)) {}
  ~QuietOpenCvLog() { cv::utils::logging::setLogLevel(previous_); }
  QuietOpenCvLog(const QuietOpenCvLog&) = delete;
  QuietOpenCvLog& operator=(const QuietOpenCvLog&) = delete;

 private:
  cv::utils::logging::LogLevel previous_;
};

// A video file, a camera index or a GStreamer pipeline, through cv::VideoCapture.
class Capture final : public MonoSource {
 public:
  Capture(const std::string& source, GrabStderr grab_stderr) : MonoSource(source), grab_stderr_(grab_stderr) {
    if (source.size() > kMaxSourceLength)
      throw InputError(source.substr(0, 64) + "...: cannot open: longer than " + std::to_string(kMaxSourceLength) +
                       " characters");
    const QuietOpenCvLog quiet;
    const CapturedStderr library_lines;  // GStreamer, GLib and FFmpeg print their own errors
    if (source.find("appsink") != std::string::npos) {
      if (const std::optional<std::string> error = gstreamer_pipeline_error(source))
        throw InputError(source + ": cannot open: " + *error);
      capture_.open(source, cv::CAP_GSTREAMER);
      real_time_ = true;
    } else if (const std::optional<int> index = camera_index(source)) {
      capture_.open(*index);
      real_time_ = true;
    } else if (std::filesystem::is_regular_file(source)) {  // not worth trying every backend on a missing file
      capture_.open(source);
    }
    // What the backends printed is theirs (OpenCV's own log lines among it), not a reason a user can act on.
    if (!capture_.isOpened()) throw InputError(source + ": cannot open");
  }

  bool grab(long) override {
    if (grab_stderr_ == GrabStderr::shown) return capture_.grab();
    const CapturedStderr library_lines;
    return capture_.grab();
  }
  cv::Mat retrieve(long frame) override {
    cv::Mat image;
    CapturedStderr library_lines;
    if (!capture_.retrieve(image) || image.empty())
      fail(frame, "cannot be decoded" + reason(library_lines.first_line()));
    return to_bgr8(image, frame);
  }
  double fps() const override {
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    return std::isfinite(fps) && fps > 0 ? fps : 0;
  }
  long frame_count() const override {
    const double count = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    return count > 0 ? static_cast<long>(count) : -1;
  }
  std::optional<double> time_s(long frame) override {
    if (!real_time_) {
      const double rate = fps();
      return rate > 0 ? std::optional(static_cast<double>(frame) / rate) : std::nullopt;
    }
    const CapturedStderr library_lines;  // OpenCV warns once that GStreamer's position may be unreliable
    const double msec = capture_.get(cv::CAP_PROP_POS_MSEC);
    return std::isfinite(msec) && msec > 0 ? std::optional(msec / 1000) : std::nullopt;
  }
  bool real_time() const override { return real_time_; }

 private:
  // Cameras may deliver grey or BGRA; the tracker takes 8-bit BGR.
  cv::Mat to_bgr8(const cv::Mat& image, long frame) const {
    if (image.type() == CV_8UC3) return image;
    cv::Mat bgr;
    if (image.type() == CV_8UC1)
      cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
    else if (image.type() == CV_8UC4)
      cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
    else
      fail(frame, "has an unsupported pixel format (not 8-bit grey, BGR or BGRA)");
    return bgr;
  }

  mutable cv::VideoCapture capture_;  // get() is not const in OpenCV
  GrabStderr grab_stderr_;
  bool real_time_ = false;
};


}  // namespace

void MonoSource::fail(long frame, const std::string& what) const {
  const std::string file = file_of(frame);
  throw InputError(name_ + ": frame " + std::to_string(frame) + " " + what + (file.empty() ? "" : " (" + file + ")"));
}

std::pair<cv::Mat, cv::Mat> split_halves(const MonoSource& source, long frame, const cv::Mat& both) {
  if (both.cols % 2 != 0)
    source.fail(frame, "is " + std::to_string(both.cols) + " pixels wide, odd, so it cannot be split into halves");
  const int half = both.cols / 2;
  return {both.colRange(0, half), both.colRange(half, both.cols)};
}

std::unique_ptr<MonoSource> open_mono(const std::string& source, std::optional<long> first, GrabStderr grab_stderr) {
  const bool pattern = source.find('%') != std::string::npos && source.find("appsink") == std::string::npos;
  if (pattern) return std::make_unique<ImageSequence>(source, first);
  return std::make_unique<Capture>(source, grab_stderr);
}

}  // namespace dualeye
