#include "engine/vulkan/context.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <stdexcept>
#include <utility>
#include <vector>

namespace dualeye {
namespace {

VkInstance create_instance() {
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "dualeye";
  app.apiVersion = VK_API_VERSION_1_1;  // what the shaders target (glslang --target-env vulkan1.1)
  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pApplicationInfo = &app;
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult result = vkCreateInstance(&info, nullptr, &instance);
  if (result != VK_SUCCESS) {
    throw VulkanUnavailable(std::string("no Vulkan driver (vkCreateInstance: ") + vk::result_name(result) + ")");
  }
  return instance;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
  std::uint32_t count = 0;
  vk::check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  vk::check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
  devices.resize(count);
  return devices;
}

std::vector<VulkanDeviceInfo> describe(const std::vector<VkPhysicalDevice>& devices) {
  std::vector<VulkanDeviceInfo> infos;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(devices[i], &props);
    infos.push_back({static_cast<int>(i), props.deviceName, props.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU});
  }
  return infos;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Index into `devices` the selector picks, or -1.
int select(const std::vector<VulkanDeviceInfo>& devices, const std::string& selector) {
  if (devices.empty()) return -1;
  if (selector.empty()) {
    const auto discrete = std::find_if(devices.begin(), devices.end(), [](const auto& d) { return d.discrete; });
    return discrete != devices.end() ? discrete->index : 0;
  }
  if (std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const long index = selector.size() < 6 ? std::stol(selector) : -1;
    return index < static_cast<long>(devices.size()) ? static_cast<int>(index) : -1;
  }
  const std::string wanted = lower(selector);
  for (const VulkanDeviceInfo& d : devices) {
    if (lower(d.name).find(wanted) != std::string::npos) return d.index;
  }
  return -1;
}

std::string device_list(const std::vector<VulkanDeviceInfo>& devices) {
  std::string list = "devices found:";
  for (const VulkanDeviceInfo& d : devices) {
    list += " " + std::to_string(d.index) + " '" + d.name + "'" + (d.discrete ? " (discrete)" : "") + ";";
  }
  list.pop_back();
  return list;
}

int compute_queue_family(VkPhysicalDevice physical) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  for (std::uint32_t i = 0; i < count; ++i) {
    if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

std::vector<VulkanDeviceInfo> list_vulkan_devices() {
  VkInstance instance = create_instance();
  try {
    std::vector<VulkanDeviceInfo> infos = describe(physical_devices(instance));
    vkDestroyInstance(instance, nullptr);
    return infos;
  } catch (const std::runtime_error& e) {
    vkDestroyInstance(instance, nullptr);
    throw VulkanUnavailable(e.what());
  }
}

namespace vk {
namespace {
std::atomic<std::uint64_t> next_buffer_id{1};
}  // namespace

const char* result_name(VkResult result) {
  switch (result) {
#define DUALEYE_VK_RESULT(name) \
  case name:                    \
    return #name;
    DUALEYE_VK_RESULT(VK_SUCCESS)
    DUALEYE_VK_RESULT(VK_NOT_READY)
    DUALEYE_VK_RESULT(VK_TIMEOUT)
    DUALEYE_VK_RESULT(VK_INCOMPLETE)
    DUALEYE_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    DUALEYE_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    DUALEYE_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    DUALEYE_VK_RESULT(VK_ERROR_DEVICE_LOST)
    DUALEYE_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    DUALEYE_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    DUALEYE_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    DUALEYE_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    DUALEYE_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    DUALEYE_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    DUALEYE_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    DUALEYE_VK_RESULT(VK_ERROR_FRAGMENTED_POOL)
    DUALEYE_VK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
#undef DUALEYE_VK_RESULT
    default:
      return "VkResult (unnamed)";
  }
}

void check(VkResult result, const char* call) {
  if (result == VK_SUCCESS) return;
  if (result == VK_ERROR_DEVICE_LOST) throw VulkanDeviceLost(std::string("device lost in ") + call);
  throw std::runtime_error(std::string("vulkan: ") + call + " failed: " + result_name(result) + " (" +
                           std::to_string(static_cast<int>(result)) + ")");
}

VulkanContext::VulkanContext(const std::string& selector) {
  instance_ = create_instance();
  try {
    const std::vector<VkPhysicalDevice> devices = physical_devices(instance_);
    const std::vector<VulkanDeviceInfo> infos = describe(devices);
    const int chosen = select(infos, selector);
    if (infos.empty()) throw VulkanUnavailable("the Vulkan driver reports no devices");
    if (chosen < 0) {
      throw VulkanUnavailable("no Vulkan device matches '" + selector + "' (" + device_list(infos) + ")");
    }
    physical_ = devices[chosen];
    info_ = infos[chosen];
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical_, &props);
    limits_ = props.limits;
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
    const int family = compute_queue_family(physical_);
    if (family < 0) throw VulkanUnavailable("device '" + info_.name + "' has no compute queue");

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{};
    queue_info.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queue_info.queueFamilyIndex = static_cast<std::uint32_t>(family);
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;
    VkPhysicalDeviceFeatures supported{}, enabled{};
    vkGetPhysicalDeviceFeatures(physical_, &supported);
    enabled.shaderStorageImageExtendedFormats = supported.shaderStorageImageExtendedFormats;
    storage_image_extended_formats_ = supported.shaderStorageImageExtendedFormats == VK_TRUE;
    VkDeviceCreateInfo device_info{};
    device_info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    device_info.pEnabledFeatures = &enabled;
    check(vkCreateDevice(physical_, &device_info, nullptr, &device_), "vkCreateDevice");
    vkGetDeviceQueue(device_, queue_info.queueFamilyIndex, 0, &queue_);

    VkCommandPoolCreateInfo pool_info{};

    pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = queue_info.queueFamilyIndex;
    check(vkCreateCommandPool(device_, &pool_info, nullptr, &pool_), "vkCreateCommandPool");
  } catch (...) {
    if (device_ != VK_NULL_HANDLE) vkDestroyDevice(device_, nullptr);
    vkDestroyInstance(instance_, nullptr);
    throw;
  }
}

VulkanContext::~VulkanContext() {
  vkDestroyCommandPool(device_, pool_, nullptr);
  vkDestroyDevice(device_, nullptr);
  vkDestroyInstance(instance_, nullptr);
}

int VulkanContext::find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) return static_cast<int>(i);
  }
  return -1;
}

std::uint32_t VulkanContext::memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  const int type = find_memory_type(type_bits, flags);
  if (type < 0) {
    throw VulkanUnavailable("device '" + info_.name + "' has no memory with property flags " + std::to_string(flags) +
                            " for storage buffers");
  }
  return static_cast<std::uint32_t>(type);
}

DeviceBuffer::DeviceBuffer(const VulkanContext& context, VkDeviceSize size, Memory memory,
                           VkBufferUsageFlags texel_usage)
    : device_(context.device()), size_(size), id_(next_buffer_id++) {
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = std::max<VkDeviceSize>(size, 4);  // Vulkan forbids empty buffers
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
               VK_BUFFER_USAGE_TRANSFER_DST_BIT | texel_usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  try {
    check(vkCreateBuffer(device_, &info, nullptr, &buffer_), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, buffer_, &req);
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    constexpr VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    constexpr VkMemoryPropertyFlags local = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    const int local_host =
        memory == Memory::kDeviceLocal ? context.find_memory_type(req.memoryTypeBits, local | host) : -1;
    bool map = true;
    if (local_host >= 0) {
      alloc.memoryTypeIndex = static_cast<std::uint32_t>(local_host);
    } else if (memory == Memory::kHostVisible) {
      alloc.memoryTypeIndex = context.memory_type(req.memoryTypeBits, host);
    } else {
      alloc.memoryTypeIndex = context.memory_type(req.memoryTypeBits, local);
      map = false;
    }
    check(vkAllocateMemory(device_, &alloc, nullptr, &memory_), "vkAllocateMemory");
    check(vkBindBufferMemory(device_, buffer_, memory_, 0), "vkBindBufferMemory");
    if (map) check(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory");
  } catch (...) {
    release();
    throw;
  }
}

void DeviceBuffer::release() noexcept {
  if (device_ == VK_NULL_HANDLE) return;
  if (mapped_ != nullptr) vkUnmapMemory(device_, memory_);
  vkDestroyBuffer(device_, buffer_, nullptr);
  vkFreeMemory(device_, memory_, nullptr);
  device_ = VK_NULL_HANDLE;
}

DeviceBuffer::~DeviceBuffer() { release(); }

DeviceBuffer::DeviceBuffer(DeviceBuffer&& other) noexcept { *this = std::move(other); }

DeviceBuffer& DeviceBuffer::operator=(DeviceBuffer&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

TexelView::TexelView(const VulkanContext& context, const DeviceBuffer& buffer, VkFormat format,
                     VkDescriptorType type)
    : device_(context.device()), type_(type) {
  VkBufferViewCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO;
  info.buffer = buffer.handle();
  info.format = format;
  info.offset = 0;
  info.range = VK_WHOLE_SIZE;
  check(vkCreateBufferView(device_, &info, nullptr, &view_), "vkCreateBufferView");
}

TexelView::~TexelView() { vkDestroyBufferView(device_, view_, nullptr); }

namespace {
std::vector<Binding> storage_bindings(std::initializer_list<const DeviceBuffer*> buffers) {
  return {buffers.begin(), buffers.end()};
}
}  // namespace

ComputePipeline::ComputePipeline(const VulkanContext& context, std::span<const std::uint32_t> spirv,
                                 std::uint32_t bindings, std::uint32_t push_constant_bytes, std::uint32_t max_sets)
    : ComputePipeline(context, spirv, std::vector<VkDescriptorType>(bindings, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                      push_constant_bytes, max_sets) {}

ComputePipeline::ComputePipeline(const VulkanContext& context, std::span<const std::uint32_t> spirv,
                                 std::span<const VkDescriptorType> types, std::uint32_t push_constant_bytes,
                                 std::uint32_t max_sets, std::span<const std::uint32_t> specialization)
    : device_(context.device()), types_(types.begin(), types.end()), push_bytes_(push_constant_bytes) {
  const auto bindings = static_cast<std::uint32_t>(types_.size());
  try {
    VkShaderModuleCreateInfo module_info{};
    module_info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    module_info.codeSize = spirv.size_bytes();
    module_info.pCode = spirv.data();
    check(vkCreateShaderModule(device_, &module_info, nullptr, &module_), "vkCreateShaderModule");

    std::vector<VkDescriptorSetLayoutBinding> layout_bindings(bindings);
    std::vector<VkDescriptorPoolSize> pool_sizes;
    for (std::uint32_t i = 0; i < bindings; ++i) {
      layout_bindings[i] = {i, types_[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
      const auto same = std::find_if(pool_sizes.begin(), pool_sizes.end(),
                                     [&](const VkDescriptorPoolSize& p) { return p.type == types_[i]; });
      if (same != pool_sizes.end()) {
        same->descriptorCount += max_sets;
      } else {
        pool_sizes.push_back({types_[i], max_sets});
      }
    }
    if (pool_sizes.empty()) pool_sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1});
    VkDescriptorSetLayoutCreateInfo set_info{};
    set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    set_info.bindingCount = bindings;
    set_info.pBindings = layout_bindings.data();
    check(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &set_layout_), "vkCreateDescriptorSetLayout");

    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes};
    VkPipelineLayoutCreateInfo layout_info{};
    layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout_;
    layout_info.pushConstantRangeCount = push_constant_bytes > 0 ? 1 : 0;
    layout_info.pPushConstantRanges = &range;
    check(vkCreatePipelineLayout(device_, &layout_info, nullptr, &layout_), "vkCreatePipelineLayout");

    std::vector<VkSpecializationMapEntry> entries(specialization.size());
    for (std::uint32_t i = 0; i < entries.size(); ++i) {
      entries[i] = {i, static_cast<std::uint32_t>(i * sizeof(std::uint32_t)), sizeof(std::uint32_t)};
    }
    const VkSpecializationInfo specialization_info{static_cast<std::uint32_t>(entries.size()), entries.data(),
                                                   specialization.size_bytes(), specialization.data()};
    VkComputePipelineCreateInfo pipeline_info{};
    pipeline_info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    pipeline_info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipeline_info.stage.module = module_;
    pipeline_info.stage.pName = "main";
    pipeline_info.stage.pSpecializationInfo = &specialization_info;
    pipeline_info.layout = layout_;
    check(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline_),
          "vkCreateComputePipelines");

    VkDescriptorPoolCreateInfo pool_info{};
    pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    pool_info.maxSets = max_sets;
    pool_info.poolSizeCount = static_cast<std::uint32_t>(pool_sizes.size());
    pool_info.pPoolSizes = pool_sizes.data();
    check(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_), "vkCreateDescriptorPool");
  } catch (...) {
    destroy();
    throw;
  }
}

ComputePipeline::~ComputePipeline() { destroy(); }

void ComputePipeline::destroy() noexcept {
  // Null handles are ignored by every vkDestroy*, so a half-built pipeline unwinds through here too.
  vkDestroyDescriptorPool(device_, pool_, nullptr);
  vkDestroyPipeline(device_, pipeline_, nullptr);
  vkDestroyPipelineLayout(device_, layout_, nullptr);
  vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
  vkDestroyShaderModule(device_, module_, nullptr);
}

VkDescriptorSet ComputePipeline::make_set(std::initializer_list<const DeviceBuffer*> buffers) {
  return make_set(storage_bindings(buffers));
}

VkDescriptorSet ComputePipeline::make_set(std::span<const Binding> bindings) {
  VkDescriptorSetAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  info.descriptorPool = pool_;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &set_layout_;
  VkDescriptorSet set = VK_NULL_HANDLE;
  check(vkAllocateDescriptorSets(device_, &info, &set), "vkAllocateDescriptorSets");
  update_set(set, bindings);
  return set;
}

void ComputePipeline::update_set(VkDescriptorSet set, std::initializer_list<const DeviceBuffer*> buffers) const {
  update_set(set, storage_bindings(buffers));
}

void ComputePipeline::update_set(VkDescriptorSet set, std::span<const Binding> bindings) const {
  const std::size_t n = types_.size();
  bool types_match = bindings.size() == n;
  for (std::size_t i = 0; types_match && i < n; ++i) types_match = bindings[i].type == types_[i];
  if (!types_match) {
    throw std::logic_error("vulkan: " + std::to_string(bindings.size()) +
                           " bindings do not match the pipeline's " + std::to_string(n) + " in number or type");
  }
  std::vector<VkDescriptorBufferInfo> infos(n);
  std::vector<VkWriteDescriptorSet> writes(n);
  for (std::size_t i = 0; i < n; ++i) {
    infos[i] = {bindings[i].buffer, 0, VK_WHOLE_SIZE};
    writes[i] = {};
    writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[i].dstSet = set;
    writes[i].dstBinding = static_cast<std::uint32_t>(i);
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = types_[i];
    if (types_[i] == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER || types_[i] == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER) {
      writes[i].pTexelBufferView = &bindings[i].view;
    } else {
      writes[i].pBufferInfo = &infos[i];
    }
  }
  vkUpdateDescriptorSets(device_, static_cast<std::uint32_t>(n), writes.data(), 0, nullptr);
}

void ComputePipeline::dispatch(VkCommandBuffer cmd, VkDescriptorSet set, const void* push, std::uint32_t groups_x,
                               std::uint32_t groups_y, std::uint32_t groups_z) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set, 0, nullptr);
  if (push_bytes_ > 0) vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_, push);
  vkCmdDispatch(cmd, groups_x, groups_y, groups_z);
}

void compute_barrier(VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr,
                       0, nullptr);
}

void record_copy(VkCommandBuffer cmd, const DeviceBuffer& from, const DeviceBuffer& to, VkDeviceSize bytes) {
  const VkBufferCopy region{0, 0, bytes};
  vkCmdCopyBuffer(cmd, from.handle(), to.handle(), 1, &region);
  VkMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
}

CommandStream::CommandStream(const VulkanContext& context) : context_(context) {
  VkCommandBufferAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  info.commandPool = context_.command_pool();
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  check(vkAllocateCommandBuffers(context_.device(), &info, &cmd_), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence_info{};
  fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  const VkResult result = vkCreateFence(context_.device(), &fence_info, nullptr, &fence_);
  if (result != VK_SUCCESS) {
    vkFreeCommandBuffers(context_.device(), context_.command_pool(), 1, &cmd_);
    check(result, "vkCreateFence");
  }
}

CommandStream::~CommandStream() {
  vkDestroyFence(context_.device(), fence_, nullptr);
  vkFreeCommandBuffers(context_.device(), context_.command_pool(), 1, &cmd_);
}

VkCommandBuffer CommandStream::begin() {
  check(vkResetCommandBuffer(cmd_, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd_, &info), "vkBeginCommandBuffer");
  return cmd_;
}

void CommandStream::submit_and_wait() {
  check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
  check(vkResetFences(context_.device(), 1, &fence_), "vkResetFences");
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd_;
  check(vkQueueSubmit(context_.queue(), 1, &submit, fence_), "vkQueueSubmit");
  check(vkWaitForFences(context_.device(), 1, &fence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

}  // namespace vk
}  // namespace dualeye
