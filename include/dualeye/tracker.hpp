// The per-frame tracker: segment both images, evolve the surviving RM-GA population, report the best pose.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/config.hpp"
#include "dualeye/image.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

// How well the frame's pose is pinned down, from the spread of the GA's elites (the top ga.selection_rate
// share of the population the pose came from). Not a calibrated covariance: docs/tracking.md measures how it
// compares with the real error on rendered truth.
struct PoseUncertainty {
  // Standard deviation of the elites' positions per axis x, y, z of the left camera frame, mm.
  Eigen::Vector3d sigma_mm = Eigen::Vector3d::Zero();
  double sigma_deg = 0;  // RMS rotation angle of the elites from the reported pose, degrees
};

// Wall time of each stage of Tracker::track, milliseconds (engine/tracker/tracker.cpp's Steps 1-4).
struct StageTimes {
  double segment_ms = 0;       // Step 1: both images to per-class row prefix sums
  double evolve_ms = 0;        // Step 2: the GA's generations on this frame
  double refine_ms = 0;        // Step 3: refinement of the best gene, the occlusion hold and the elites' spread
  double adapt_filter_ms = 0;  // Step 4: the lighting adaptation's update and the temporal filter
  double frame_ms = 0;         // the whole call, the four steps and the checks between them
};

struct TrackResult {
  // The reported pose of the marker in the left camera frame, mm: the best gene, refined on the smooth fitness
  // when refine.enabled (include/dualeye/config.hpp), else the best gene's pose itself.
  Transform T_cam_marker;
  // The best gene's pose before the refinement (left camera frame, mm): the pose `fitness` scores, and what
  // `dualeye fullsearch` checks the GA by. Equal to T_cam_marker when refine.enabled is false.
  Transform T_cam_marker_gene;
  Transform T_H_marker;    // T_cam_marker in the vehicle frame H, mm
  double fitness = 0;      // T_cam_marker_gene's image fitness: 1.0 a perfect match, 0 nothing seen
  // fitness >= fitness.detect_threshold; with one sphere hidden and rotation_held, >= (n - 1)/n of it (n spheres)
  bool detected = false;
  // The smooth (fractional-coverage) fitness the refinement maximises (engine/refine/smooth_fitness.hpp), of
  // T_cam_marker and of T_cam_marker_gene: the refinement's gain on its own scale. Not comparable with `fitness`
  // term by term (the pixel fitness counts whole pixels), but close to it on a clean frame.
  double smooth_fitness = 0;
  double gene_smooth_fitness = 0;
  int generations = 0;     // generations evolved this frame
  long evaluations = 0;    // image-fitness evaluations this frame (the refinement's smooth ones not included)
  StageTimes times;
  PoseUncertainty uncertainty;  // of T_cam_marker, in the left camera frame
  // filter.enabled: T_cam_marker through the temporal filter (left camera frame, mm); else T_cam_marker itself.
  Transform T_cam_marker_filtered;
  // The hue classes each camera (0 left, 1 right) was segmented with this frame: the marker's, or as the lighting
  // adaptation left them after the last frame. Indexed like Marker::classes.
  std::array<std::vector<HueClass>, 2> hue_classes;
  bool adaptation_reset = false;  // this frame's update sent the classes back to the marker's (marker lost)
  int hidden_sphere = -1;         // index of the one sphere seen in neither image (occlusion), else -1
  bool rotation_held = false;     // T_cam_marker's angle about the two visible spheres' axis is the last full view's
};

// Where one sphere of a pose lands in one image: the circle the fitness uses.
struct ProjectedSphere {
  int camera = 0;  // 0 left, 1 right
  int sphere = 0;  // index into Marker::spheres
  bool visible = false;
  double cx_px = 0, cy_px = 0, r_px = 0;
};

class Tracker {
 public:
  // Throws std::invalid_argument (naming the parameter) when the rig, marker or config is unusable.
  Tracker(const StereoRig& rig, const Marker& marker, const TrackerConfig& config);
  ~Tracker();
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;

  // One stereo frame. Both views must have the rig's image sizes (std::invalid_argument otherwise). time_s, the
  // frame's time in seconds, paces the temporal filter; without it frames are taken 1/30 s apart.
  TrackResult track(const ImageViewBGR& left, const ImageViewBGR& right, std::optional<double> time_s = {});
  // Forget the population, the filter and the adapted classes: the next frame starts cold, uniformly over the
  // search box.
  void reset();
  // Generations per frame from the next frame on, for a loop with a deadline (`dualeye servo`): ga.
  // generations_per_frame becomes `per_frame` and ga.leader_generations follows in proportion (rounded). 1 up to
  // the config's ga.generations_per_frame; std::invalid_argument otherwise, or when the config's is 0 (`auto`
  // already fits the generations to ga.frame_budget_ms).
  void set_generations_per_frame(int per_frame);

  // After track(): T_cam_marker of every gene of the population the last pose came from (with islands, the
  // leading island's, ranked best first; the explorers roam the whole box; wide: the whole population). For
  // analysis (`dualeye fullsearch` draws them), not the per-frame path: a device population is read back.
  std::vector<Transform> population() const;
  // fitness[i] of T_cam_marker[i] on the last frame tracked, with the backend the GA scored it on, so a check
  // of the GA (a full search around its best) sees exactly the fitness the GA saw. Both spans have one size.
  void evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness);

  std::vector<ProjectedSphere> project(const Transform& T_cam_marker) const;
  const StereoRig& rig() const;
  const Marker& marker() const;
  const TrackerConfig& config() const;
  const char* backend_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dualeye
