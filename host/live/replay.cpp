#include "host/live/replay.hpp"

#include <charconv>
#include <fstream>
#include <regex>
#include <string>

#include "host/io/csv_table.hpp"
#include "dualeye/errors.hpp"
#include "host/io/mono_source.hpp"
#include "host/live/recording_files.hpp"

namespace dualeye::live {
namespace {

// recording.json as StereoRecorder writes it: {"fps": 30, "video": "ffv1"}.
struct RecordingInfo {
  double fps = 0;
  recording::VideoFormat format = recording::VideoFormat::ffv1;
};

RecordingInfo read_info(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open");
  std::string text(4096, '\0');  // the recorder writes one short line; a longer file is not read to its end
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  RecordingInfo info;
  static const std::regex fps_field("\"fps\"\\s*:\\s*([^,}\\s]+)");
  std::smatch match;
  if (std::regex_search(text, match, fps_field)) {
    const std::string value = match[1];
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), info.fps);
    if (error != std::errc() || end != value.data() + value.size()) info.fps = 0;
  }
  if (!(info.fps > 0)) throw InputError(file.string() + ": no positive \"fps\" number");
  static const std::regex video_field("\"video\"\\s*:\\s*\"([^\"]*)\"");
  if (!std::regex_search(text, match, video_field)) throw InputError(file.string() + ": no \"video\" format");
  for (const auto format : {recording::VideoFormat::ffv1, recording::VideoFormat::raw})
    if (match[1] == recording::format_name(format)) {
      info.format = format;
      return info;
    }
  throw InputError(file.string() + ": \"video\" is '" + match[1].str() + "', not ffv1 or raw");
}

class Replay final : public LiveStereo {
 public:
  Replay(const std::filesystem::path& dir, const RecordingInfo& info)
      : name_(dir.string()),
        csv_name_(recording::frames_csv(dir).string()),
        frames_(csv_name_),
        pair_(frames_.column("pair")),
        time_(frames_.column("time_s")),
        left_time_(frames_.column("left_s")),
        right_time_(frames_.column("right_s")),
        period_s_(1 / info.fps),
        left_(open_mono(recording::video(dir, "left", info.format).string())),
        right_(open_mono(recording::video(dir, "right", info.format).string())) {}

  LiveStatus next(LivePair& out, std::chrono::milliseconds) override {
    const long rows = static_cast<long>(frames_.rows());
    if (row_ == rows) {
      for (MonoSource* video : {left_.get(), right_.get()})
        if (video->grab(row_))
          throw InputError(video->name() + ": has more frames than the " + std::to_string(rows) + " rows of " +
                           csv_name_);
      return LiveStatus::ended;
    }
    for (MonoSource* video : {left_.get(), right_.get()})
      if (!video->grab(row_))
        throw InputError(video->name() + ": ends after " + std::to_string(row_) + " frames, but " + csv_name_ +
                         " has " + std::to_string(rows) + " rows (row " + std::to_string(row_ + 1) + " has no frame)");
    out.left = left_->retrieve(row_);
    out.right = right_->retrieve(row_);
    const auto row = static_cast<std::size_t>(row_);
    out.index = static_cast<long>(frames_.at(row, pair_));
    out.time_s = frames_.at(row, time_);
    out.left_s = frames_.at(row, left_time_);
    out.right_s = frames_.at(row, right_time_);
    out.grabbed = std::chrono::steady_clock::now();
    ++row_;
    return LiveStatus::pair;
  }

  double frame_period_s() const override { return period_s_; }
  bool real_time() const override { return false; }
  const std::string& name() const override { return name_; }

  LiveCounters counters() const override {
    LiveCounters counters;
    counters.frames_left = counters.frames_right = counters.pairs = row_;
    return counters;
  }

 private:
  std::string name_;
  std::string csv_name_;
  CsvTable frames_;
  std::size_t pair_, time_, left_time_, right_time_;
  double period_s_;
  std::unique_ptr<MonoSource> left_, right_;
  long row_ = 0;
};

}  // namespace

std::unique_ptr<LiveStereo> open_replay(const std::filesystem::path& dir) {
  const std::string csv = recording::frames_csv(dir).string();
  if (!std::filesystem::is_regular_file(csv)) throw InputError(csv + ": cannot open");  // before recording.json
  return std::make_unique<Replay>(dir, read_info(recording::info_json(dir)));
}

}  // namespace dualeye::live
