// The fitness compute kernel (shaders/fitness.comp) and the device copies of what it reads: the rig and the
// marker (uploaded once; the constants among them specialize the pipeline), the frame's prefix tables
// (uploaded by set_frame, into device-local memory). record() only appends a dispatch, so other kernels
// (GPU-resident evolution) can run before and after it in one submission.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/config.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "engine/fitness/backend.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "engine/vulkan/context.hpp"

namespace dualeye::vk {

// How the kernel reads the frame's tables. kStorageWhereSupported: as a storage texel buffer (imageLoad) where the
// device can, which lavapipe compiles inline where a texel fetch calls a sampling function per lookup (a quarter
// more evaluations a second); else, and with kSampled, as a uniform texel buffer (texelFetch), which every device
// can.
enum class TableReads { kStorageWhereSupported, kSampled };

class FitnessKernel {
 public:
  // Poses on the device: T_cam_marker (left camera) as 7 floats, quaternion x y z w then translation in mm.
  static constexpr std::size_t kPoseFloats = 7;
  // Trace words per (pose, camera, sphere), at ((pose * 2 + camera) * spheres + sphere) * kTraceWords.
  static constexpr std::size_t kTraceWords = 9;
  // Distinct (poses, fitness, trace) buffer combinations one submission may record: each has its own
  // descriptor set, from a ring of this many (records over buffers already bound reuse their set, so any
  // number of generations over the same buffers fit in one submission).
  static constexpr std::uint32_t kRecordsPerSubmission = 16;

  // Throws VulkanUnavailable when the rig's frames or the marker exceed what the kernel handles (16-bit
  // tables, the device's texel buffer size, a marker without spheres), std::invalid_argument for a sphere with
  // an unknown class.
  // The tables live in `tables` memory (Memory::kDeviceLocal: written in place where the host can map it, else
  // through a staging buffer; Memory::kDeviceOnly always stages).
  FitnessKernel(const VulkanContext& context, const StereoRig& rig, const Marker& marker,
                const FitnessParams& params, Memory tables = Memory::kDeviceLocal,
                TableReads reads = TableReads::kStorageWhereSupported);

  // Uploads both frames' tables, once: in place, or where the tables are not mapped into the staging buffer,
  // which the next record() copies to the tables before its dispatches. They must match the calibrated sizes
  // (std::invalid_argument otherwise). Only while no submission that reads them is pending.
  void set_frame(const SegmentedImage& left, const SegmentedImage& right);

  // Appends the dispatches scoring poses[0, count) into fitness[0, count) (floats); with `trace`, also writes
  // the per-sphere trace there. Buffers are sized by the caller (poses kPoseFloats floats each). Throws
  // std::logic_error before the first set_frame.
  void record(VkCommandBuffer cmd, const DeviceBuffer& poses, const DeviceBuffer& fitness, std::uint32_t count,
              const DeviceBuffer* trace = nullptr);

  // Of fitness_common.glsl, constant_id 0 up.
  static constexpr std::size_t kSpecializationConstants = 11;

  std::size_t spheres() const { return spheres_; }
  // Whether the tables are read as a storage texel buffer (TableReads).
  bool reads_storage_texels() const { return storage_tables_; }
  static void pack_poses(std::span<const Transform> T_cam_marker, std::span<float> out);
  static SphereTrace unpack_trace(const std::uint32_t* words);

 private:
  const VulkanContext& context_;
  std::size_t spheres_ = 0;
  int table_classes_ = 0;
  int width_[2] = {}, height_[2] = {};
  std::size_t table_offset_[2] = {};  // 16-bit entries
  bool storage_tables_;
  DeviceBuffer params_;
  ComputePipeline pipeline_;
  std::array<std::uint32_t, kSpecializationConstants> trace_specialization_;
  std::optional<ComputePipeline> trace_pipeline_;  // built by the first record() with a trace
  DeviceBuffer tables_, no_trace_;
  std::optional<DeviceBuffer> staging_;  // where the tables are not mapped: the host writes here, then copies
  bool upload_pending_ = false;          // staging_ holds a frame the next record() copies first
  TexelView tables_view_;
  struct BoundSet {
    std::uint64_t poses = 0, fitness = 0, trace = 0;  // DeviceBuffer ids; 0 for none
    VkDescriptorSet set = VK_NULL_HANDLE;
  };
  std::vector<BoundSet> sets_;
  std::uint32_t next_set_ = 0;
  bool has_frame_ = false;
};

}  // namespace dualeye::vk
