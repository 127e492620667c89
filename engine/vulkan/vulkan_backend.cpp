#include "engine/vulkan/vulkan_backend.hpp"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/vulkan/context.hpp"
#include "engine/vulkan/fitness_kernel.hpp"

namespace dualeye {

struct VulkanBackend::Impl {
  Impl(const StereoRig& rig, const Marker& marker, const FitnessParams& params, const std::string& selector)
      : context(selector), kernel(context, rig, marker, params), stream(context) {}

  vk::VulkanContext context;
  vk::FitnessKernel kernel;
  vk::CommandStream stream;
  // Grown to the largest population seen, so steady-state calls allocate nothing.
  std::optional<vk::DeviceBuffer> poses, fitness, trace;
  std::string lost;  // why the device was lost; empty while it works
  bool simulate_loss = false;

  static void ensure(std::optional<vk::DeviceBuffer>& buffer, const vk::VulkanContext& context, VkDeviceSize bytes) {
    if (!buffer || buffer->size() < bytes) buffer.emplace(context, bytes);
  }

  // Every submission goes through here, so a loss is seen once and repeated to every later call.
  void guarded(const std::function<void()>& work) {
    if (!lost.empty()) throw VulkanDeviceLost(lost);
    if (simulate_loss) {
      lost = "device '" + context.info().name + "' lost (simulated)";
      throw VulkanDeviceLost(lost);
    }
    try {
      work();
    } catch (const VulkanDeviceLost& e) {
      lost = "device '" + context.info().name + "' lost: " + e.what();
      throw VulkanDeviceLost(lost);
    }
  }

  // Uploads the poses and runs the kernel; the results are in `fitness` (and `trace`) afterwards.
  void run(std::span<const Transform> T_cam_marker, bool with_trace) {
    guarded([&] {
      const std::size_t n = T_cam_marker.size();
      ensure(poses, context, n * vk::FitnessKernel::kPoseFloats * sizeof(float));
      ensure(fitness, context, n * sizeof(float));
      if (with_trace) {
        ensure(trace, context, n * 2 * kernel.spheres() * vk::FitnessKernel::kTraceWords * sizeof(std::uint32_t));
      }
      vk::FitnessKernel::pack_poses(T_cam_marker, poses->as<float>());
      const VkCommandBuffer cmd = stream.begin();
      kernel.record(cmd, *poses, *fitness, static_cast<std::uint32_t>(n), with_trace ? &*trace : nullptr);
      vk::compute_barrier(cmd);
      stream.submit_and_wait();
    });
  }
};

std::unique_ptr<VulkanBackend> VulkanBackend::create(const StereoRig& rig, const Marker& marker,
                                                     const FitnessParams& params, const std::string& selector) {
  try {
    return std::unique_ptr<VulkanBackend>(new VulkanBackend(std::make_unique<Impl>(rig, marker, params, selector)));
  } catch (const VulkanUnavailable&) {
    throw;
  } catch (const std::runtime_error& e) {
    // A device that fails while setting up (pipeline, memory) cannot run the kernel: the caller falls back.
    throw VulkanUnavailable(e.what());
  }
}

VulkanBackend::VulkanBackend(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VulkanBackend::~VulkanBackend() = default;

void VulkanBackend::set_frame(const SegmentedImage& left, const SegmentedImage& right) {
  if (!impl_->lost.empty()) throw VulkanDeviceLost(impl_->lost);
  impl_->kernel.set_frame(left, right);
}

void VulkanBackend::evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) {
  if (T_cam_marker.size() != fitness.size()) {
    throw std::invalid_argument("fitness: " + std::to_string(T_cam_marker.size()) + " poses but " +
                                std::to_string(fitness.size()) + " fitness slots");
  }
  if (T_cam_marker.empty()) return;
  impl_->run(T_cam_marker, false);
  const std::span<const float> out = impl_->fitness->as<const float>();
  for (std::size_t i = 0; i < fitness.size(); ++i) fitness[i] = out[i];
}

PoseTraces VulkanBackend::trace(std::span<const Transform> T_cam_marker) {
  if (T_cam_marker.empty()) return {};
  impl_->run(T_cam_marker, true);
  PoseTraces traces(T_cam_marker.size() * 2 * impl_->kernel.spheres());
  const std::uint32_t* words = impl_->trace->as<const std::uint32_t>().data();
  for (std::size_t i = 0; i < traces.size(); ++i) {
    traces[i] = vk::FitnessKernel::unpack_trace(words + i * vk::FitnessKernel::kTraceWords);
  }
  return traces;
}

const VulkanDeviceInfo& VulkanBackend::device() const { return impl_->context.info(); }

vk::VulkanContext& VulkanBackend::context() { return impl_->context; }
vk::FitnessKernel& VulkanBackend::kernel() { return impl_->kernel; }
void VulkanBackend::run_on_device(const std::function<void()>& work) { impl_->guarded(work); }

void VulkanBackend::simulate_device_loss() { impl_->simulate_loss = true; }

}  // namespace dualeye
