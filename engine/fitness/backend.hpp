// Fitness of whole populations. A backend holds one stereo frame's tables and scores many poses at once, so
// SIMD and GPU backends can batch; the reference backend is the truth they are tested against.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "dualeye/camera.hpp"
#include "dualeye/config.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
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

// name: auto | cpu | reference (more in later issues). Throws std::invalid_argument for an unknown name.
std::unique_ptr<FitnessBackend> make_backend(const std::string& name, const StereoRig& rig, const Marker& marker,
                                             const FitnessParams& params);

}  // namespace dualeye
