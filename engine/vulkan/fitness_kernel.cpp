#include "engine/vulkan/fitness_kernel.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/fitness/class_tables.hpp"
#include "engine/geometry/camera_model.hpp"
#include "shaders/fitness.spv.h"
#include "shaders/fitness_2_spheres.spv.h"
#include "shaders/fitness_3_spheres.spv.h"
#include "shaders/fitness_4_spheres.spv.h"
#include "shaders/fitness_sampled.spv.h"

namespace dualeye::vk {
namespace {

// Mirrors of shaders/fitness_common.glsl's std430 blocks: 4-byte scalars only, so no padding on either side.
struct CameraParams {
  float fx, fy, cx, cy;
  float k[14];
  float tilt[9];
  float max_radius;
};
struct SphereParams {
  float x, y, z, radius;
  std::int32_t class_index;
};
struct ParamsHeader {
  CameraParams cameras[2];
  float R_right_left[9];
  float t_right_left[3];
};
static_assert(sizeof(CameraParams) == 28 * 4 && sizeof(SphereParams) == 5 * 4 && sizeof(ParamsHeader) == 68 * 4);

struct Push {
  std::uint32_t count, base_pose;
};

constexpr std::uint32_t kPosesPerGroup = 64;  // local_size_x of fitness.comp: one invocation per pose
constexpr VkFormat kTableFormat = VK_FORMAT_R16_UINT;
constexpr int kTablesBinding = 1;

// Whether the tables are read as a storage texel buffer: the shader's r16ui needs the extended storage formats.
bool storage_tables(const VulkanContext& context, TableReads reads) {
  if (reads == TableReads::kSampled || !context.storage_image_extended_formats()) return false;
  VkFormatProperties format;
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), kTableFormat, &format);
  return (format.bufferFeatures & VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT) != 0;
}

VkDescriptorType tables_type(bool storage_tables) {
  return storage_tables ? VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
}

// Bindings of fitness.comp: params, tables, poses, fitness, trace.
std::array<VkDescriptorType, 5> binding_types(bool storage_tables) {
  std::array<VkDescriptorType, 5> types;
  types.fill(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  types[kTablesBinding] = tables_type(storage_tables);
  return types;
}

// The kernel's build for the way it reads the tables and the marker's sphere count (shaders/CMakeLists.txt).
std::span<const std::uint32_t> fitness_spirv(bool storage_tables, std::size_t spheres) {
  if (!storage_tables) return fitness_sampled_spv;
  switch (spheres) {
    case 2:
      return fitness_2_spheres_spv;
    case 3:
      return fitness_3_spheres_spv;
    case 4:
      return fitness_4_spheres_spv;
    default:
      return fitness_spv;
  }
}

constexpr int kMaxTableWidth = 0xffff;  // a prefix count never exceeds the width; the tables hold 16 bits

int table_classes(const Marker& marker) {
  int classes = 0;
  for (std::size_t i = 0; i < marker.spheres.size(); ++i) {
    const int k = marker.spheres[i].class_index;
    if (k < 0 || k >= static_cast<int>(marker.classes.size())) {
      throw std::invalid_argument("fitness: sphere " + std::to_string(i) + " has class_index " + std::to_string(k) +
                                  ", outside the marker's " + std::to_string(marker.classes.size()) + " classes");
    }
    classes = std::max(classes, k + 1);
  }
  return classes;
}

// A camera's class tables: rows, columns and squares (class_tables.hpp).
std::size_t camera_entries(const CameraIntrinsics& in, int classes) {
  return class_tables_layout(in.width_px, in.height_px, classes).size;
}

VkDeviceSize table_bytes(const VulkanContext& context, const StereoRig& rig, const Marker& marker, bool storage) {
  const int classes = table_classes(marker);
  for (const CameraIntrinsics* in : {&rig.left, &rig.right}) {
    if (in->width_px > kMaxTableWidth) {
      throw VulkanUnavailable("frames " + std::to_string(in->width_px) + " px wide exceed the 16-bit tables");
    }
  }
  VkFormatProperties format;
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), kTableFormat, &format);
  if (!storage && !(format.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT)) {
    throw VulkanUnavailable("device '" + context.info().name + "' cannot read R16_UINT texel buffers");
  }
  const std::size_t entries = camera_entries(rig.left, classes) + camera_entries(rig.right, classes);
  if (entries > context.limits().maxTexelBufferElements) {
    throw VulkanUnavailable("frame tables of " + std::to_string(entries) + " entries exceed device '" +
                            context.info().name + "''s texel buffer limit of " +
                            std::to_string(context.limits().maxTexelBufferElements));
  }
  return entries * sizeof(std::uint16_t);
}

VkDeviceSize params_bytes(const Marker& marker) {
  // The mean over no spheres has no value (and Vulkan no empty buffer).
  if (marker.spheres.empty()) throw VulkanUnavailable("the fitness kernel needs a marker with spheres");
  return sizeof(ParamsHeader) + marker.spheres.size() * sizeof(SphereParams);
}

CameraParams camera_params(const CameraIntrinsics& intrinsics) {
  const CameraModel model(intrinsics);
  CameraParams c{};
  c.fx = static_cast<float>(intrinsics.fx_px);
  c.fy = static_cast<float>(intrinsics.fy_px);
  c.cx = static_cast<float>(intrinsics.cx_px);
  c.cy = static_cast<float>(intrinsics.cy_px);
  for (int i = 0; i < 14; ++i) c.k[i] = static_cast<float>(model.distortion_coefficients()[i]);
  for (int i = 0; i < 9; ++i) c.tilt[i] = static_cast<float>(model.tilt_matrix()(i / 3, i % 3));
  c.max_radius = static_cast<float>(model.max_valid_radius());
  return c;
}

void write_params(const DeviceBuffer& buffer, const StereoRig& rig, const Marker& marker) {
  ParamsHeader h{};
  h.cameras[0] = camera_params(rig.left);
  h.cameras[1] = camera_params(rig.right);
  const Eigen::Matrix3d R = rig.T_right_left.rotation_matrix();
  for (int i = 0; i < 9; ++i) h.R_right_left[i] = static_cast<float>(R(i / 3, i % 3));
  for (int i = 0; i < 3; ++i) h.t_right_left[i] = static_cast<float>(rig.T_right_left.translation_mm[i]);
  auto* out = static_cast<unsigned char*>(buffer.data());
  std::memcpy(out, &h, sizeof h);
  for (std::size_t i = 0; i < marker.spheres.size(); ++i) {
    const Sphere& s = marker.spheres[i];
    const SphereParams p{static_cast<float>(s.center_marker_mm.x()), static_cast<float>(s.center_marker_mm.y()),
                         static_cast<float>(s.center_marker_mm.z()), static_cast<float>(0.5 * s.diameter_mm),
                         s.class_index};
    std::memcpy(out + sizeof h + i * sizeof p, &p, sizeof p);
  }
}

using Specialization = std::array<std::uint32_t, FitnessKernel::kSpecializationConstants>;

// fitness_common.glsl's specialization constants: num_spheres, ring_scale (float bits), kTrace, whether some
// camera uses the rational terms, the thin prism or a tilt, the frames' sizes and the table's classes.
Specialization specialization(const StereoRig& rig, const Marker& marker, const FitnessParams& params, bool trace) {
  bool rational = false, thin_prism = false, tilted = false;
  for (const CameraIntrinsics* in : {&rig.left, &rig.right}) {
    const CameraModel model(*in);
    const double* k = model.distortion_coefficients();
    rational = rational || k[5] != 0 || k[6] != 0 || k[7] != 0;
    thin_prism = thin_prism || k[8] != 0 || k[9] != 0 || k[10] != 0 || k[11] != 0;
    tilted = tilted || !model.tilt_matrix().isIdentity(0);
  }
  return {static_cast<std::uint32_t>(marker.spheres.size()),
          std::bit_cast<std::uint32_t>(static_cast<float>(params.ring_scale)),
          trace,
          rational,
          thin_prism,
          tilted,
          static_cast<std::uint32_t>(rig.left.width_px),
          static_cast<std::uint32_t>(rig.left.height_px),
          static_cast<std::uint32_t>(rig.right.width_px),
          static_cast<std::uint32_t>(rig.right.height_px),
          static_cast<std::uint32_t>(table_classes(marker))};
}

}  // namespace

FitnessKernel::FitnessKernel(const VulkanContext& context, const StereoRig& rig, const Marker& marker,
                             const FitnessParams& params, Memory tables, TableReads reads)
    : context_(context),
      spheres_(marker.spheres.size()),
      table_classes_(table_classes(marker)),
      width_{rig.left.width_px, rig.right.width_px},
      height_{rig.left.height_px, rig.right.height_px},
      table_offset_{0, camera_entries(rig.left, table_classes(marker))},
      storage_tables_(storage_tables(context, reads)),
      params_(context, params_bytes(marker)),
      pipeline_(context, fitness_spirv(storage_tables_, spheres_), binding_types(storage_tables_), sizeof(Push),
                kRecordsPerSubmission, specialization(rig, marker, params, false)),
      trace_specialization_(specialization(rig, marker, params, true)),
      tables_(context, table_bytes(context, rig, marker, storage_tables_), tables,
              storage_tables_ ? VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT : VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT),
      no_trace_(context, 4),
      tables_view_(context, tables_, kTableFormat, tables_type(storage_tables_)) {
  write_params(params_, rig, marker);
  if (!tables_.mapped()) staging_.emplace(context, tables_.size());
  for (std::uint32_t i = 0; i < kRecordsPerSubmission; ++i) {
    const Binding bindings[] = {&params_, &tables_view_, &no_trace_, &no_trace_, &no_trace_};
    sets_.push_back({0, 0, 0, pipeline_.make_set(bindings)});
  }
}

void FitnessKernel::set_frame(const SegmentedImage& left, const SegmentedImage& right) {
  const SegmentedImage* images[2] = {&left, &right};
  auto* entries = static_cast<std::uint16_t*>(staging_ ? staging_->data() : tables_.data());
  for (int cam = 0; cam < 2; ++cam) {
    const SegmentedImage& image = *images[cam];
    if (image.width() != width_[cam] || image.height() != height_[cam] || image.num_classes() < table_classes_) {
      throw std::invalid_argument(std::string("fitness: ") + (cam == 0 ? "left" : "right") + " frame is " +
                                  std::to_string(image.width()) + "x" + std::to_string(image.height()) + " with " +
                                  std::to_string(image.num_classes()) + " classes, the kernel expects " +
                                  std::to_string(width_[cam]) + "x" + std::to_string(height_[cam]) + " with " +
                                  std::to_string(table_classes_));
    }
    write_class_tables(image, table_classes_, entries + table_offset_[cam]);
  }
  upload_pending_ = staging_.has_value();
  has_frame_ = true;
}

void FitnessKernel::record(VkCommandBuffer cmd, const DeviceBuffer& poses, const DeviceBuffer& fitness,
                           std::uint32_t count, const DeviceBuffer* trace) {
  if (!has_frame_) throw std::logic_error("fitness: record before set_frame");
  if (count == 0) return;
  const DeviceBuffer& trace_out = trace != nullptr ? *trace : no_trace_;
  auto bound = std::find_if(sets_.begin(), sets_.end(), [&](const BoundSet& b) {
    return b.poses == poses.id() && b.fitness == fitness.id() && b.trace == trace_out.id();
  });
  if (bound == sets_.end()) {
    bound = sets_.begin() + next_set_;
    next_set_ = (next_set_ + 1) % kRecordsPerSubmission;
    const Binding bindings[] = {&params_, &tables_view_, &poses, &fitness, &trace_out};
    pipeline_.update_set(bound->set, bindings);
    *bound = {poses.id(), fitness.id(), trace_out.id(), bound->set};
  }
  const VkDescriptorSet set = bound->set;
  // The staged tables go up in the first submission that reads them, so set_frame never submits (nor loses the
  // device) itself: every submission stays with the caller, as the backend's device-loss handling expects.
  if (upload_pending_) {
    record_copy(cmd, *staging_, tables_, tables_.size());
    upload_pending_ = false;
  }
  // The trace variant is compiled on first use: most backends never trace. Its bindings are defined as the
  // evaluation pipeline's, so the sets made from that one's layout are compatible with it.
  if (trace != nullptr && !trace_pipeline_) {
    trace_pipeline_.emplace(context_, fitness_spirv(storage_tables_, spheres_), binding_types(storage_tables_),
                            sizeof(Push), 1, trace_specialization_);
  }
  const ComputePipeline& pipeline = trace != nullptr ? *trace_pipeline_ : pipeline_;
  const std::uint32_t max_groups = context_.limits().maxComputeWorkGroupCount[0];
  for (std::uint32_t base = 0; base < count;) {
    const std::uint32_t groups = std::min((count - base + kPosesPerGroup - 1) / kPosesPerGroup, max_groups);
    const Push push{count, base};
    pipeline.dispatch(cmd, set, &push, groups);
    base += groups * kPosesPerGroup;
  }
}

void FitnessKernel::pack_poses(std::span<const Transform> T_cam_marker, std::span<float> out) {
  for (std::size_t i = 0; i < T_cam_marker.size(); ++i) {
    const Transform& T = T_cam_marker[i];
    const double values[kPoseFloats] = {T.rotation.x(),      T.rotation.y(),      T.rotation.z(),     T.rotation.w(),
                                        T.translation_mm.x(), T.translation_mm.y(), T.translation_mm.z()};
    for (std::size_t j = 0; j < kPoseFloats; ++j) out[i * kPoseFloats + j] = static_cast<float>(values[j]);
  }
}

SphereTrace FitnessKernel::unpack_trace(const std::uint32_t* w) {
  SphereTrace t;
  t.visible = w[0] != 0;
  t.circle = {std::bit_cast<float>(w[1]), std::bit_cast<float>(w[2]), std::bit_cast<float>(w[3])};
  t.counts.inside_class = static_cast<std::int32_t>(w[4]);
  t.counts.ring_class = static_cast<std::int32_t>(w[5]);
  t.counts.inside_area = static_cast<std::int64_t>((static_cast<std::uint64_t>(w[7]) << 32) | w[6]);
  t.bounds_signature = w[8];
  return t;
}

}  // namespace dualeye::vk
