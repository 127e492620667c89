// Sub-pixel refinement of the GA's best pose: a deterministic pattern search on the smooth fitness
// (smooth_fitness.hpp) over 3 translations and 3 small rotations, and the occlusion hold. With one sphere hidden
// the rotation about the line through the two visible sphere centres moves nothing the fitness sees, so the GA's
// angle about it is noise; the hold replaces it with the last fully seen pose's and searches the other 5 dof.
#pragma once

#include <array>

#include "dualeye/config.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "engine/geometry/sphere_projection.hpp"
#include "engine/parallel/worker_pool.hpp"
#include "engine/refine/smooth_fitness.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

struct RefineResult {
  Transform T_cam_marker;
  SilhouetteScale silhouette_scale{1, 1};  // each camera's, found beside T_cam_marker (smooth_fitness.hpp)
  double smooth_fitness = 0;        // of T_cam_marker at silhouette_scale; never below the start pose's
  double start_smooth_fitness = 0;  // of start_T_cam_marker, the GA's best as it came in (before any hold)
  int hidden_sphere = -1;      // the one sphere under params.hidden_score in both images, else -1
  int hidden_count = 0;        // spheres under params.hidden_score in both images (at the start pose)
  bool held_rotation = false;  // the hidden sphere's angle was taken from *previous_T_cam_marker
  int evaluations = 0;         // smooth-fitness evaluations
};

// start_T_cam_marker: the GA's best. previous_T_cam_marker: the last frame's refined pose with every sphere seen
// (hidden_count == 0), or null. With params.enabled false the start pose comes back, scored and classified.
// images: the frames, for params.unmix_edges (edge_coverage.hpp), which unmixes each sphere's edge around the
// start pose. When held, the search starts from the held pose, so smooth_fitness may be under the GA pose's: the
// hidden sphere's score there is noise by definition. pool: the spheres' edges are unmixed on its threads (the
// result is the same without it).
RefineResult refine_pose(const StereoModel& stereo, const Marker& marker, const SegmentedImage& left,
                         const SegmentedImage& right, double ring_scale, const Transform& start_T_cam_marker,
                         const RefineParams& params, const Transform* previous_T_cam_marker,
                         const std::array<ImageViewBGR, 2>* images = nullptr, WorkerPool* pool = nullptr);

}  // namespace dualeye
