// Fitness of whole populations in one Vulkan compute dispatch: the frame's tables are uploaded once per frame,
// poses in, fitness out. Float arithmetic on the device; tests bound its difference from the reference.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/fitness/backend.hpp"

namespace dualeye {

namespace vk {
class VulkanContext;
class FitnessKernel;
}  // namespace vk

// No Vulkan loader, no device, no device matching the selector, or a device without what the shaders need.
struct VulkanUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The device was lost (VK_ERROR_DEVICE_LOST) during a call; the backend is unusable afterwards.
struct VulkanDeviceLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VulkanDeviceInfo {
  int index = 0;
  std::string name;
  bool discrete = false;
};
// Every physical device the loader reports, in its order. Throws VulkanUnavailable without a loader or driver.
std::vector<VulkanDeviceInfo> list_vulkan_devices();

class VulkanBackend final : public FitnessBackend {
 public:
  // selector: as BackendOptions::device. Throws VulkanUnavailable.
  static std::unique_ptr<VulkanBackend> create(const StereoRig& rig, const Marker& marker,
                                               const FitnessParams& params, const std::string& selector);
  ~VulkanBackend() override;
  const char* name() const override { return "vulkan"; }
  void set_frame(const SegmentedImage& left, const SegmentedImage& right) override;
  // Throws VulkanDeviceLost when the device is lost.
  void evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) override;
  PoseTraces trace(std::span<const Transform> T_cam_marker);
  const VulkanDeviceInfo& device() const;
  // The device and its fitness kernel (frame set by set_frame), for work that stays on the device across
  // calls (engine/tracker/wide_search.hpp keeps a whole population there).
  vk::VulkanContext& context();
  vk::FitnessKernel& kernel();
  // Runs `work`, which submits on this device. A loss there (or a simulated one) marks the backend lost as
  // one in evaluate does, so a FallbackBackend hands over on its next call; the VulkanDeviceLost is rethrown.
  void run_on_device(const std::function<void()>& work);
  // For tests of the fall-back: the next evaluate behaves as if the device had been lost.
  void simulate_device_loss();

 private:
  struct Impl;
  explicit VulkanBackend(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dualeye
