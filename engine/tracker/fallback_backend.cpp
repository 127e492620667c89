#include "engine/tracker/fallback_backend.hpp"

#include <utility>

#include "engine/vulkan/vulkan_backend.hpp"

namespace dualeye {

FallbackBackend::FallbackBackend(std::unique_ptr<FitnessBackend> primary, Factory make_fallback, Notice notice)
    : primary_(std::move(primary)), make_fallback_(std::move(make_fallback)), notice_(std::move(notice)) {}

template <class Call>
void FallbackBackend::guarded(Call&& call) {
  if (!fallback_) {
    try {
      call(*primary_);
      return;
    } catch (const VulkanDeviceLost& e) {
      fallback_ = make_fallback_();
      notice_(std::string(primary_->name()) + ": " + e.what() + "; continuing on " + fallback_->name());
      // Taken out first: the hook may set a new one (or none) while it runs.
      if (const std::function<void()> hook = std::exchange(before_handover_, {})) hook();
      primary_.reset();
      // The new backend has not seen this frame yet.
      if (frame_[0] != nullptr) fallback_->set_frame(*frame_[0], *frame_[1]);
    }
  }
  call(*fallback_);
}

void FallbackBackend::set_frame(const SegmentedImage& left, const SegmentedImage& right) {
  frame_[0] = &left;
  frame_[1] = &right;
  guarded([&](FitnessBackend& b) { b.set_frame(left, right); });
}

void FallbackBackend::evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) {
  guarded([&](FitnessBackend& b) { b.evaluate(T_cam_marker, fitness); });
}

}  // namespace dualeye
