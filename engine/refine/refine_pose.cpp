#include "engine/refine/refine_pose.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "engine/refine/smooth_fitness.hpp"

namespace dualeye {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// The unmixed patch reaches past the ring by this factor, so that silhouette scales up to max_scale_change
// and a pose error of a few pixels keep the ring inside it.
constexpr double kEdgeReach = 1.3;
// The silhouette scales' initial step: 1 % of the radius, a quarter pixel on a 25 px disk.
constexpr double kScaleStep = 0.01;
// A dof's step grows after a success (the optimum is farther than one step) and halves after a failure both
// ways; the search ends when every step is this fraction of its initial one: 1/32 mm, far under the error left.
constexpr double kGrow = 1.5, kShrink = 0.5, kMinStepFraction = 1.0 / 32;
constexpr double kMaxStepFactor = 4;  // a grown step stays within this many initial steps

// Moves of the pose: X' = R(omega) (X - pivot) + pivot + t, all in the camera frame. Rotating about the marker
// (not the camera origin) keeps the rotation dofs from dragging the marker sideways, so the dofs are nearly
// independent and a coordinate-wise search does not zig-zag.
struct MoveBasis {
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 3> rotation_axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                               Eigen::Vector3d::UnitZ()};
  int rotations = 3;  // 2 when the rotation about the visible spheres' axis is frozen
  int dofs() const { return 3 + rotations; }
};

// The search's point: the pose's dofs (3 translations, then the rotations) and each camera's silhouette scale.
struct SearchPoint {
  std::array<double, 6> pose{};
  SilhouetteScale scale{1, 1};
};

Transform moved(const Transform& base, const MoveBasis& basis, const std::array<double, 6>& x) {
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  for (int j = 0; j < basis.rotations; ++j) omega += x[3 + j] * basis.rotation_axes[j];
  const double angle = omega.norm();
  const Eigen::Quaterniond q = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / angle))
                                         : Eigen::Quaterniond::Identity();
  const Transform delta{q, basis.pivot + Eigen::Vector3d(x[0], x[1], x[2]) - q * basis.pivot};
  Transform out = delta * base;
  out.rotation = canonical(out.rotation);
  return out;
}

// Rotates `start` about the line through its spheres a and b so that the hidden sphere h lies, seen along that
// line, in the direction it had in `previous` (both in the camera frame).
Transform hold_angle(const Transform& start, const Transform& previous, const Marker& marker, int a, int b, int h) {
  const Eigen::Vector3d A = start.apply(marker.spheres[a].center_marker_mm);
  const Eigen::Vector3d u = (start.apply(marker.spheres[b].center_marker_mm) - A).normalized();
  const auto across = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(u) * u); };
  const Eigen::Vector3d now = across(start.apply(marker.spheres[h].center_marker_mm) - A);
  const Eigen::Vector3d then =
      across(previous.apply(marker.spheres[h].center_marker_mm) - previous.apply(marker.spheres[a].center_marker_mm));
  if (now.norm() < 1e-9 || then.norm() < 1e-9) return start;
  const double angle = std::atan2(now.cross(then).dot(u), now.dot(then));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, u));
  Transform out = Transform{q, A - q * A} * start;
  out.rotation = canonical(out.rotation);
  return out;
}

// The spheres under params.hidden_score in both images; hidden_sphere is the one when there is exactly one.
void count_hidden(const SphereScores& scores, int spheres, const RefineParams& params, RefineResult& result) {
  for (int i = 0; i < spheres; ++i) {
    if (scores[0][i] < params.hidden_score && scores[1][i] < params.hidden_score) {
      ++result.hidden_count;
      result.hidden_sphere = i;
    }
  }
  if (result.hidden_count != 1) result.hidden_sphere = -1;
}

// With one of three spheres hidden: `base` turned so that the hidden sphere keeps its angle from `previous`, and
// the moves' rotations freed only about the two axes across the visible spheres' line, which they then fix.
void hold_hidden_rotation(const Marker& marker, const Transform& previous, int h, Transform& base, MoveBasis& basis) {
  const int a = (h + 1) % 3, b = (h + 2) % 3;
  base = hold_angle(base, previous, marker, a, b, h);
  const Eigen::Vector3d A = base.apply(marker.spheres[a].center_marker_mm);
  const Eigen::Vector3d B = base.apply(marker.spheres[b].center_marker_mm);
  const Eigen::Vector3d u = (B - A).normalized();
  basis.pivot = 0.5 * (A + B);  // on the frozen axis, so the two free rotations leave it in place
  basis.rotation_axes[0] = u.unitOrthogonal();
  basis.rotation_axes[1] = u.cross(basis.rotation_axes[0]);
  basis.rotations = 2;
}

// Coordinate-wise pattern search from `base` over the basis's dofs and, with max_scale_change > 0, the two
// silhouette scales, starting at fitness `best`; returns the best point found and sets `best` to its fitness.
SearchPoint pattern_search(const SmoothFitness& fitness, const Transform& base, const MoveBasis& basis,
                           const RefineParams& params, double& best, int& evaluations) {
  const int pose_dofs = basis.dofs(), dofs = pose_dofs + (params.max_scale_change > 0 ? 2 : 0);
  std::array<double, 8> initial{}, step{};
  for (int i = 0; i < dofs; ++i)
    initial[i] = i < 3 ? params.step_mm : i < pose_dofs ? params.step_deg * kDegToRad : kScaleStep;
  step = initial;
  const auto coordinate = [&](SearchPoint& p, int i) -> double& {
    return i < pose_dofs ? p.pose[i] : p.scale[i - pose_dofs];
  };
  SearchPoint x;
  for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
    for (int i = 0; i < dofs; ++i) {
      bool improved = false;
      for (double sign : {1.0, -1.0}) {
        SearchPoint trial = x;
        double& value_i = coordinate(trial, i);
        value_i += sign * step[i];
        if (i >= pose_dofs && std::abs(value_i - 1) > params.max_scale_change) continue;
        const double value = fitness(moved(base, basis, trial.pose), trial.scale);
        ++evaluations;
        if (value > best) {
          best = value, x = trial, improved = true;
          break;
        }
      }
      step[i] = improved ? std::min(step[i] * kGrow, initial[i] * kMaxStepFactor) : step[i] * kShrink;
    }
    bool converged = true;
    for (int i = 0; i < dofs; ++i) converged = converged && step[i] < initial[i] * kMinStepFraction;
    if (converged) break;
  }
  return x;
}

}  // namespace

RefineResult refine_pose(const StereoModel& stereo, const Marker& marker, const SegmentedImage& left,
                         const SegmentedImage& right, double ring_scale, const Transform& start_T_cam_marker,
                         const RefineParams& params, const Transform* previous_T_cam_marker,
                         const std::array<ImageViewBGR, 2>* images, WorkerPool* pool) {
  const bool unmixed = params.unmix_edges && images;  // else every sphere is scored by its class
  EdgeCoverages edges;
  if (unmixed) {
    const MarkerSilhouettes silhouettes = project_marker(stereo, marker, start_T_cam_marker);
    const SegmentedImage* segmented[2] = {&left, &right};
    const std::size_t n = marker.spheres.size();
    std::vector<EdgeColours> colours(2 * n);
    // Most of a refinement's time: each sphere's patch is a few thousand pixels' angles and unmixing solves. Two
    // passes, so that the spheres' veil estimates are pooled before any coverage is built.
    run_parts(pool, 2 * n, [&](std::size_t part) {
      const int cam = static_cast<int>(part / n);
      const SphereSilhouette& s = silhouettes[cam][part % n];
      if (s.visible)
        colours[part] = EdgeColours((*images)[cam], *segmented[cam], marker.spheres[part % n].class_index, s.circle,
                                    kEdgeReach * ring_scale, params.pixel_encoding == "srgb");
    });
    std::vector<double> estimates;
    for (const EdgeColours& c : colours)
      if (c.usable()) estimates.push_back(c.veil_estimate());
    const double veil_share = shared_veil_share(std::move(estimates));
    for (auto& camera_edges : edges) camera_edges.resize(n);
    run_parts(pool, 2 * n, [&](std::size_t part) {
      const int cam = static_cast<int>(part / n);
      edges[cam][part % n] = EdgeCoverage((*images)[cam], *segmented[cam], marker.spheres[part % n].class_index,
                                          colours[part], veil_share);
    });
  }
  const SmoothFitness fitness(stereo, marker, left, right, ring_scale, unmixed ? &edges : nullptr);
  RefineResult result;
  result.T_cam_marker = start_T_cam_marker;
  SphereScores scores;
  result.smooth_fitness = fitness.evaluate(start_T_cam_marker, &scores);
  result.start_smooth_fitness = result.smooth_fitness;
  result.evaluations = 1;
  const int n = static_cast<int>(marker.spheres.size());
  count_hidden(scores, n, params, result);
  if (!params.enabled || n == 0) return result;

  MoveBasis basis;
  Transform base = start_T_cam_marker;
  for (const Sphere& s : marker.spheres) basis.pivot += base.apply(s.center_marker_mm);
  basis.pivot /= n;
  // The hold needs exactly two visible spheres to define the line; a marker of more spheres keeps its angle
  // observable with one hidden.
  if (params.hold_hidden_rotation && previous_T_cam_marker && result.hidden_sphere >= 0 && n == 3) {
    hold_hidden_rotation(marker, *previous_T_cam_marker, result.hidden_sphere, base, basis);
    result.held_rotation = true;
    result.T_cam_marker = base;
    result.smooth_fitness = fitness(base);
    ++result.evaluations;
  }

  double best = result.smooth_fitness;
  const SearchPoint x = pattern_search(fitness, base, basis, params, best, result.evaluations);
  result.T_cam_marker = moved(base, basis, x.pose);
  result.silhouette_scale = x.scale;
  result.smooth_fitness = best;
  return result;
}

}  // namespace dualeye
