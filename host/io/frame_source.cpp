#include "host/io/frame_source.hpp"

#include <string>
#include <tuple>
#include <utility>

#include "dualeye/errors.hpp"
#include "host/io/mono_source.hpp"
#include "host/io/source_clock.hpp"

namespace dualeye {
namespace {

class StereoPair final : public StereoSource {
 public:
  StereoPair(std::unique_ptr<MonoSource> left, std::unique_ptr<MonoSource> right, double fps)
      : left_(std::move(left), fps), right_(std::move(right), fps) {}

  bool read(cv::Mat& left, cv::Mat& right) override {
    const bool has_left = left_.grab(frame_), has_right = right_.grab(frame_);
    if (!has_left && !has_right) return false;
    if (!has_left) left_->fail(frame_, "missing");
    if (!has_right) right_->fail(frame_, "missing");
    left = left_->retrieve(frame_);
    right = right_->retrieve(frame_);
    if (left.size() != right.size())
      throw InputError("frame " + std::to_string(frame_) + ": left " + size_text(left.size()) + " and right " +
                       size_text(right.size()) + " differ");
    ++frame_;
    return true;
  }
  double fps() const override { return left_->fps(); }
  long frame_count() const override { return left_->frame_count(); }
  double time_s() const override { return (left_.time_s() + right_.time_s()) / 2; }

 private:
  StampedSource left_, right_;
  long frame_ = 0;
};

class SideBySide final : public StereoSource {
 public:
  SideBySide(std::unique_ptr<MonoSource> source, double fps) : source_(std::move(source), fps) {}

  // The halves are views into one freshly decoded frame, so no copy is made and none is overwritten later.
  bool read(cv::Mat& left, cv::Mat& right) override {
    if (!source_.grab(frame_)) return false;
    std::tie(left, right) = split_halves(*source_, frame_, source_->retrieve(frame_));
    ++frame_;
    return true;
  }
  double fps() const override { return source_->fps(); }
  long frame_count() const override { return source_->frame_count(); }
  double time_s() const override { return source_.time_s(); }

 private:
  StampedSource source_;
  long frame_ = 0;
};

}  // namespace

std::unique_ptr<StereoSource> open_stereo_pair(const std::string& left, const std::string& right, double fps) {
  auto left_source = open_mono(left);
  auto right_source = open_mono(right, left_source->first_index());
  return std::make_unique<StereoPair>(std::move(left_source), std::move(right_source), fps);
}

std::unique_ptr<StereoSource> open_side_by_side(const std::string& source, double fps) {
  return std::make_unique<SideBySide>(open_mono(source), fps);
}

}  // namespace dualeye
