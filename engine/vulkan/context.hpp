// The small Vulkan layer the compute backends share: one device with a compute queue, host-visible buffers,
// compute pipelines over storage buffers, and one reusable command buffer submitted synchronously. Kernels
// record into a CommandStream so several of them (fitness, then the evolution steps) can chain in one
// submission. Everything here throws VulkanUnavailable (set-up) or VulkanDeviceLost / std::runtime_error
// (a failed call, named with its VkResult).
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/vulkan/vulkan_backend.hpp"

namespace dualeye::vk {

// Throws VulkanDeviceLost for VK_ERROR_DEVICE_LOST, std::runtime_error naming `call` and the result otherwise.
void check(VkResult result, const char* call);
const char* result_name(VkResult result);

class VulkanContext {
 public:
  // selector: "" (first discrete GPU, else the first device), an index ("1") or a case-insensitive substring
  // of the device name. Throws VulkanUnavailable naming the selector and listing the devices found.
  explicit VulkanContext(const std::string& selector);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkDevice device() const { return device_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkQueue queue() const { return queue_; }
  VkCommandPool command_pool() const { return pool_; }
  const VulkanDeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceLimits& limits() const { return limits_; }
  // Whether shaders may name the extended storage formats (r16ui among them): enabled wherever the device has it.
  bool storage_image_extended_formats() const { return storage_image_extended_formats_; }
  // A memory type with all of `flags` among `type_bits`; throws VulkanUnavailable when there is none.
  std::uint32_t memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  // The same, or -1 when there is none.
  int find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const;

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VulkanDeviceInfo info_;
  VkPhysicalDeviceLimits limits_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  bool storage_image_extended_formats_ = false;
};

// Where a DeviceBuffer's memory lives. kHostVisible: host-visible and coherent, mapped for the buffer's whole life:
// the host writes inputs and reads results through data() with no explicit flushes. kDeviceLocal: device-local,
// and mapped as well where the device has device-local memory the host can see (lavapipe and integrated GPUs
// have only that; discrete GPUs with a resizable BAR some); otherwise unmapped, filled by record_copy from a
// host-visible staging buffer. kDeviceOnly: device-local and never mapped, so always staged (any device can
// run the staging path this way).
enum class Memory { kHostVisible, kDeviceLocal, kDeviceOnly };

// A buffer for storage and transfer use, in the memory asked for; texel_usage adds the texel-buffer usages its views
// need (a view's format must support every texel usage of its buffer).
class DeviceBuffer {
 public:
  DeviceBuffer(const VulkanContext& context, VkDeviceSize size, Memory memory = Memory::kHostVisible,
               VkBufferUsageFlags texel_usage = 0);
  ~DeviceBuffer();
  DeviceBuffer(DeviceBuffer&& other) noexcept;
  DeviceBuffer& operator=(DeviceBuffer&& other) noexcept;
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  // Unique over the process's buffers, never reused (a VkBuffer handle may be), so a cached descriptor set
  // can tell whether it still points at this buffer.
  std::uint64_t id() const { return id_; }
  VkDeviceSize size() const { return size_; }
  // Whether the host can reach the memory through data(); null otherwise.
  bool mapped() const { return mapped_ != nullptr; }
  void* data() const { return mapped_; }
  template <class T>
  std::span<T> as() const {
    return {static_cast<T*>(mapped_), static_cast<std::size_t>(size_ / sizeof(T))};
  }

 private:
  void release() noexcept;
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  std::uint64_t id_ = 0;
};

// A view of a DeviceBuffer as a texel buffer, for tables read at scattered places: type is
// VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER (GLSL usamplerBuffer, texelFetch) or VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER
// (uimageBuffer, imageLoad). Lavapipe loads either lane by lane, but inline only for the storage kind (a texel fetch
// calls a sampling function), where a storage buffer would cost a loop with a branch per lane.
class TexelView {
 public:
  TexelView(const VulkanContext& context, const DeviceBuffer& buffer, VkFormat format, VkDescriptorType type);
  ~TexelView();
  TexelView(const TexelView&) = delete;
  TexelView& operator=(const TexelView&) = delete;
  VkBufferView handle() const { return view_; }
  VkDescriptorType type() const { return type_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkBufferView view_ = VK_NULL_HANDLE;
  VkDescriptorType type_;
};

// What one binding of a descriptor set points at: a whole storage buffer or a texel view.
struct Binding {
  Binding(const DeviceBuffer* buffer) : type(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER), buffer(buffer->handle()) {}
  Binding(const TexelView* view) : type(view->type()), view(view->handle()) {}
  VkDescriptorType type;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkBufferView view = VK_NULL_HANDLE;
};

// A compute shader over set 0, bindings 0..n-1, with one push-constant block. Descriptor sets come from the
// pipeline's own pool (max_sets of them, freed with the pipeline), so a kernel dispatched over different
// buffers in one submission simply holds several sets.
class ComputePipeline {
 public:
  // Every binding a storage buffer.
  ComputePipeline(const VulkanContext& context, std::span<const std::uint32_t> spirv, std::uint32_t bindings,
                  std::uint32_t push_constant_bytes, std::uint32_t max_sets = 4);
  // Binding i of type types[i] (storage buffers, uniform and storage texel buffers); specialization constant i
  // (4 bytes: an int, a float's bits or a bool as 0/1) is specialization[i], the shader's defaults past its end.
  ComputePipeline(const VulkanContext& context, std::span<const std::uint32_t> spirv,
                  std::span<const VkDescriptorType> types, std::uint32_t push_constant_bytes,
                  std::uint32_t max_sets = 4, std::span<const std::uint32_t> specialization = {});
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  // A set with buffers[i] (whole) at binding i; one per binding, of the binding's type.
  VkDescriptorSet make_set(std::initializer_list<const DeviceBuffer*> buffers);
  VkDescriptorSet make_set(std::span<const Binding> bindings);
  // Re-points an existing set (only while no pending submission uses it).
  void update_set(VkDescriptorSet set, std::initializer_list<const DeviceBuffer*> buffers) const;
  void update_set(VkDescriptorSet set, std::span<const Binding> bindings) const;
  // Binds the pipeline and set, pushes `push` (push_constant_bytes of it) and dispatches.
  void dispatch(VkCommandBuffer cmd, VkDescriptorSet set, const void* push, std::uint32_t groups_x,
                std::uint32_t groups_y = 1, std::uint32_t groups_z = 1) const;

 private:
  void destroy() noexcept;
  VkDevice device_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorType> types_;
  std::uint32_t push_bytes_ = 0;
  VkShaderModule module_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
};

// Makes every shader write before it visible to later shader reads and to the host (between chained kernels,
// and before reading results back).
void compute_barrier(VkCommandBuffer cmd);

// Copies the first `bytes` of `from` into `to` and makes them visible to later shader reads.
void record_copy(VkCommandBuffer cmd, const DeviceBuffer& from, const DeviceBuffer& to, VkDeviceSize bytes);

// One primary command buffer and its fence, reused call after call: begin(), record kernels into cmd(),
// submit_and_wait(). The context must outlive it.
class CommandStream {
 public:
  explicit CommandStream(const VulkanContext& context);
  ~CommandStream();
  CommandStream(const CommandStream&) = delete;
  CommandStream& operator=(const CommandStream&) = delete;

  VkCommandBuffer begin();
  VkCommandBuffer cmd() const { return cmd_; }
  // Ends recording, submits to the context's queue and waits. VulkanDeviceLost on VK_ERROR_DEVICE_LOST.
  void submit_and_wait();

 private:
  const VulkanContext& context_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace dualeye::vk
