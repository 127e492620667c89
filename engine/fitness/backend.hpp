// Fitness of whole populations. A backend holds one stereo frame's tables and scores many poses at once, so
// SIMD and GPU backends can batch; the reference backend is the truth they are tested against.
#pragma once

#include <cstdint>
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

// The names `backend` takes (TrackerConfig::backend), here in the core so the config's key table can check them;
// engine/tracker/make_backend.hpp makes each.
const std::vector<std::string>& backend_names();

}  // namespace dualeye
