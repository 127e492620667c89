// A device backend that hands over to a CPU backend when its device is lost mid-run, so tracking goes on:
// the frame being scored is re-scored on the fallback and every later call goes there.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "engine/fitness/backend.hpp"

namespace dualeye {

class FallbackBackend final : public FitnessBackend {
 public:
  using Factory = std::function<std::unique_ptr<FitnessBackend>()>;
  using Notice = std::function<void(const std::string&)>;
  FallbackBackend(std::unique_ptr<FitnessBackend> primary, Factory make_fallback, Notice notice);
  const char* name() const override { return active().name(); }
  void set_frame(const SegmentedImage& left, const SegmentedImage& right) override;
  void evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) override;
  bool fell_back() const { return fallback_ != nullptr; }
  // Called on the hand-over just before the primary goes, so that what was built on its device (the wide
  // search's device-resident population) can go first, while the device it was made on still exists. One hook;
  // an empty function removes it.
  void set_before_handover(std::function<void()> hook) { before_handover_ = std::move(hook); }
  FitnessBackend& active() const { return fallback_ ? *fallback_ : *primary_; }

 private:
  // Runs call on the primary; on VulkanDeviceLost switches to the fallback for good and runs it there.
  template <class Call>
  void guarded(Call&& call);

  std::unique_ptr<FitnessBackend> primary_, fallback_;
  Factory make_fallback_;
  Notice notice_;
  std::function<void()> before_handover_;
  const SegmentedImage* frame_[2] = {nullptr, nullptr};
};

}  // namespace dualeye
