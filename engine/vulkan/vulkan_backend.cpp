// PLACEHOLDER until the vulkan helper lands its implementation.
#include "engine/vulkan/vulkan_backend.hpp"

namespace dualeye {
struct VulkanBackend::Impl {};
std::unique_ptr<VulkanBackend> VulkanBackend::create(const StereoRig&, const Marker&, const FitnessParams&,
                                                     const std::string&) {
  throw VulkanUnavailable("vulkan backend not built yet");
}
VulkanBackend::VulkanBackend(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VulkanBackend::~VulkanBackend() = default;
void VulkanBackend::set_frame(const SegmentedImage&, const SegmentedImage&) {}
void VulkanBackend::evaluate(std::span<const Transform>, std::span<double>) {}
PoseTraces VulkanBackend::trace(std::span<const Transform>) { return {}; }
const VulkanDeviceInfo& VulkanBackend::device() const {
  static VulkanDeviceInfo none;
  return none;
}
void VulkanBackend::simulate_device_loss() {}
}  // namespace dualeye
