// Fitness of whole populations. A backend holds one stereo frame's tables and scores many poses at once, so
// SIMD and GPU backends can batch; the reference backend is the truth they are tested against.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/config.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "engine/fitness/disk_counts.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

class FitnessBackend {
 public:
  virtual ~FitnessBackend() = default;
  virtual const char* name() const = 0;
  // The tables stay owned by the caller and must outlive the evaluate calls of this frame.
  virtual void set_frame(const SegmentedImage& left, const SegmentedImage& right) = 0;
  // fitness[i] = (F_left + F_right) / 2 of T_cam_marker[i]; F_cam = mean over spheres of sphere_score.
  virtual void evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) = 0;
};

// What a backend computed for one (pose, camera, sphere), so equivalence tests can tell "same bounds, so the
// counts must be identical" from "bounds differ by a rounding, so only the fitness is compared".
struct SphereTrace {
  bool visible = false;
  Circle circle;                        // as the backend computed it (float on the GPU, widened)
  DiskCounts counts;                    // zeros when not visible
  std::uint32_t bounds_signature = 0;  // bounds_signature() of the spans the backend counted; 0 when not visible
};
// traces[(pose * 2 + camera) * spheres + sphere]
using PoseTraces = std::vector<SphereTrace>;

struct BackendOptions {
  // Vulkan device: an index into the device list ("1") or a case-insensitive substring of its name ("h100");
  // empty: the first discrete GPU, else the first device.
  std::string device;
  int threads = 0;  // simd worker threads for large populations; 0: one per hardware thread
  // Fallbacks (no Vulkan device, device lost mid-run) and the device chosen are reported here, one line each,
  // without the "dualeye: " prefix. Empty: written to stderr as "dualeye: <line>".
  std::function<void(const std::string&)> notice;
};

// name: auto | cpu | reference | simd | vulkan. cpu and reference are the scalar reference. vulkan falls back
// to simd, with a notice, when no Vulkan device can be used; auto is vulkan on a discrete GPU, else simd.
// Throws std::invalid_argument for an unknown name, listing backend_names().
std::unique_ptr<FitnessBackend> make_backend(const std::string& name, const StereoRig& rig, const Marker& marker,
                                             const FitnessParams& params, const BackendOptions& options = {});
const std::vector<std::string>& backend_names();

}  // namespace dualeye
