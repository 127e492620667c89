#include "host/live/replay.hpp"

#include <charconv>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "host/io/csv_table.hpp"
#include "host/io/errors.hpp"
#include "host/io/mono_source.hpp"
#include "host/live/recording_files.hpp"

namespace dualeye::live {
namespace {

double recorded_fps(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  static const std::regex fps_field("\"fps\"\\s*:\\s*([^,}\\s]+)");
  std::smatch match;
  double fps = 0;
  if (std::regex_search(text, match, fps_field)) {
    const std::string value = match[1];
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), fps);
    if (error == std::errc() && end == value.data() + value.size() && fps > 0) return fps;
  }
  throw InputError(file.string() + ": no positive \"fps\" number");
}

class Replay final : public LiveStereo {
 public:
  explicit Replay(const std::filesystem::path& dir)
      : csv_name_(recording::frames_csv(dir).string()),
        frames_(csv_name_),
        pair_(frames_.column("pair")),
        time_(frames_.column("time_s")),
        left_time_(frames_.column("left_s")),
        right_time_(frames_.column("right_s")),
        period_s_(1 / recorded_fps(recording::info_json(dir))),
        left_(open_mono(recording::left_video(dir).string())),
        right_(open_mono(recording::right_video(dir).string())) {}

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

  LiveCounters counters() const override {
    LiveCounters counters;
    counters.frames_left = counters.frames_right = counters.pairs = row_;
    return counters;
  }

 private:
  std::string csv_name_;
  CsvTable frames_;
  std::size_t pair_, time_, left_time_, right_time_;
  double period_s_;
  std::unique_ptr<MonoSource> left_, right_;
  long row_ = 0;
};

}  // namespace

std::unique_ptr<LiveStereo> open_replay(const std::filesystem::path& dir) { return std::make_unique<Replay>(dir); }

}  // namespace dualeye::live
