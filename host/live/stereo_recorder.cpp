#include "host/live/stereo_recorder.hpp"

#include <charconv>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "host/io/captured_stderr.hpp"
#include "dualeye/errors.hpp"
#include "host/io/mono_source.hpp"

namespace dualeye::live {
namespace {

// Enough pairs to ride out a slow encode (FFV1 at 640x480 takes a few ms a frame) without holding much memory.
constexpr std::size_t kQueuedPairs = 16;

// The shortest text that reads back as exactly this double.
std::string exact(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

bool open_lossless(cv::VideoWriter& writer, const std::filesystem::path& file, recording::VideoFormat format,
                   double fps, cv::Size size) {
  const CapturedStderr library_lines;  // FFmpeg prints its own lines
  const int fourcc = format == recording::VideoFormat::ffv1 ? cv::VideoWriter::fourcc('F', 'F', 'V', '1')
                                                            : cv::VideoWriter::fourcc('R', 'G', 'B', 'A');
  return writer.open(file.string(), cv::CAP_FFMPEG, fourcc, fps, size);
}

}  // namespace

StereoRecorder::StereoRecorder(const std::filesystem::path& dir, double fps, recording::VideoFormat format)
    : dir_(dir), fps_(fps), format_(format) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError(dir.string() + ": cannot create: " + error.message());
  // The videos open at the first pair, when the size is known; a small one now finds an unwritable folder or
  // a missing encoder while the caller can still say so before the run.
  for (const char* side : {"left", "right"}) {
    const std::filesystem::path video = recording::video(dir, side, format);
    cv::VideoWriter probe;
    if (!open_lossless(probe, video, format, fps, {16, 16}))
      throw InputError(video.string() + ": cannot open for writing (" + recording::format_name(format) +
                       " through OpenCV's FFmpeg backend)");
    probe.release();
    std::filesystem::remove(video, error);
  }
  std::ofstream info(recording::info_json(dir));
  info << "{\"fps\": " << exact(fps) << ", \"video\": \"" << recording::format_name(format) << "\"}\n";
  if (!info.flush()) throw InputError(recording::info_json(dir).string() + ": cannot write");
  frames_.open(recording::frames_csv(dir));
  frames_ << "pair,time_s,left_s,right_s\n";
  if (!frames_.flush()) throw InputError(recording::frames_csv(dir).string() + ": cannot write");
  encoder_ = std::thread(&StereoRecorder::encode, this);
}

StereoRecorder::~StereoRecorder() {
  try {
    close();
  } catch (const std::exception&) {  // the caller who wanted it called close()
  }
}

void StereoRecorder::write(const LivePair& pair) {
  std::unique_lock lock(mutex_);
  if (!error_ && queue_.size() >= kQueuedPairs) {
    ++waits_;
    changed_.wait(lock, [&] { return error_ || queue_.size() < kQueuedPairs; });
  }
  if (error_) std::rethrow_exception(error_);
  if (closing_) throw std::logic_error("StereoRecorder::write after close()");  // the encoder has gone
  queue_.push_back(pair);
  changed_.notify_all();
}

void StereoRecorder::close() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  if (encoder_.joinable()) encoder_.join();
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

long StereoRecorder::waits() const {
  const std::lock_guard lock(mutex_);
  return waits_;
}

void StereoRecorder::encode() {
  try {
    for (;;) {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) break;  // closing, and everything is written
      const LivePair pair = queue_.front();  // stays queued while encoding, so the bound holds the encoded one too
      lock.unlock();
      encode_pair(pair);
      lock.lock();
      queue_.pop_front();
      changed_.notify_all();
    }
    left_.release();
    right_.release();
    frames_.close();
    if (!frames_) throw InputError(recording::frames_csv(dir_).string() + ": cannot write");
  } catch (const std::exception& e) {
    const std::lock_guard lock(mutex_);
    error_ = dynamic_cast<const InputError*>(&e) ? std::current_exception()
                                                  : std::make_exception_ptr(InputError(dir_.string() + ": " + e.what()));
    changed_.notify_all();
  }
}

void StereoRecorder::encode_pair(const LivePair& pair) {
  const std::string at = "pair " + std::to_string(pair.index);
  if (!left_.isOpened()) {
    size_ = pair.left.size();
    for (auto [writer, side] : {std::pair{&left_, "left"}, std::pair{&right_, "right"}}) {
      const std::filesystem::path video = recording::video(dir_, side, format_);
      if (!open_lossless(*writer, video, format_, fps_, size_))
        throw InputError(video.string() + ": cannot open for writing at " + at);
    }
  }
  if (pair.left.size() != size_ || pair.right.size() != size_ || pair.left.type() != CV_8UC3 ||
      pair.right.type() != CV_8UC3)
    throw InputError(dir_.string() + ": " + at + " is not 8-bit BGR of the recording's size " +
                     size_text(size_));
  left_.write(pair.left);
  right_.write(pair.right);
  frames_ << pair.index << ',' << exact(pair.time_s) << ',' << exact(pair.left_s) << ',' << exact(pair.right_s) << '\n';
  if (!frames_) throw InputError(recording::frames_csv(dir_).string() + ": cannot write at " + at);
}

}  // namespace dualeye::live
