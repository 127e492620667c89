// The per-frame path, one stage after the other (AprilTag style), each stage timed:
// Step 1 segment both images -> Step 2 evolve the population on them -> Step 3 refine the best gene below a pixel
// -> Step 4 learn the lighting from the pose and filter it.
#include "dualeye/tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/adaptation/hue_adaptation.hpp"
#include "engine/filter/pose_filter.hpp"
#include "engine/fitness/backend.hpp"
#include "engine/ga/elite_count.hpp"
#include "engine/geometry/sphere_projection.hpp"
#include "engine/parallel/worker_pool.hpp"
#include "engine/refine/refine_pose.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "engine/tracker/make_backend.hpp"
#include "engine/tracker/make_pose_search.hpp"
#include "engine/tracker/pose_uncertainty.hpp"

namespace dualeye {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDefaultFrameInterval_s = 1.0 / 30;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

void check_view(const ImageViewBGR& view, const CameraIntrinsics& camera, const char* side) {
  if (view.width_px != camera.width_px || view.height_px != camera.height_px)
    throw std::invalid_argument(std::string(side) + " image is " + std::to_string(view.width_px) + "x" +
                                std::to_string(view.height_px) + ", the calibration says " +
                                std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px));
}

// The marker's own checks (validate), named as the marker's for a caller who built it in code.
void check_marker(const Marker& marker) {
  try {
    validate(marker);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("marker: ") + e.what());
  }
}

std::vector<Eigen::Vector3d> sphere_centres(const Marker& marker) {
  std::vector<Eigen::Vector3d> centres;
  for (const Sphere& s : marker.spheres) centres.push_back(s.center_marker_mm);
  return centres;
}

}  // namespace

struct Tracker::Impl {
  Impl(const StereoRig& rig_in, const Marker& marker_in, const TrackerConfig& config_in)
      : rig(rig_in),
        marker((check_marker(marker_in), marker_in)),
        config((validate(config_in), config_in)),
        codec(config.search, config.ga.bits),
        stereo{CameraModel(rig.left), CameraModel(rig.right), rig.T_right_left},
        stages(config.cpu_threads),
        backend(make_backend(config.backend, rig, marker, config.fitness,
                             BackendOptions{config.device, config.cpu_threads, {}})),
        ga(make_pose_search(codec, config.ga, sphere_centres(marker), *backend,
                            WideCpuSetup{rig, marker, config.fitness, config.cpu_threads, &stages})),
        adaptation(marker, config.adaptation, config.fitness.ring_scale),
        filter(config.filter) {}

  StereoRig rig;
  Marker marker;
  TrackerConfig config;
  GeneCodec codec;
  StereoModel stereo;
  // The frame's stages that split without changing their result: the two images' segmentation, the spheres'
  // edge unmixing, the wide search's breeding and decoding. Its own threads, since the backend's pool is busy
  // only while the GA scores; before the search, which holds it.
  WorkerPool stages;
  std::unique_ptr<FitnessBackend> backend;
  std::unique_ptr<PoseSearch> ga;  // after the backend: a device search must go before the device it runs on
  SegmentedImage segmented[2];
  HueAdaptation adaptation;
  PoseFilter filter;
  std::optional<double> last_time_s;
  std::optional<Transform> last_fully_seen;  // the last refined pose with every sphere in view, for the hold

  // Seconds since the last frame; a time that does not advance restarts the filter rather than dividing by it.
  double frame_interval(std::optional<double> time_s) {
    double dt = kDefaultFrameInterval_s;
    if (time_s && last_time_s) dt = *time_s - *last_time_s;
    last_time_s = time_s ? *time_s : last_time_s.value_or(0) + kDefaultFrameInterval_s;
    if (!(dt > 0)) {
      filter.reset();
      dt = kDefaultFrameInterval_s;
    }
    return dt;
  }

  // Step 3 of track(): the GA's best gene, its refinement (the reported pose), both poses' fitness, the hold's
  // memory of the last fully seen pose, and the elites' spread around the reported pose.
  void refine_best_gene(TrackResult& result, const std::array<ImageViewBGR, 2>& frames) {
    Transform gene = codec.decode(ga->best());
    gene.rotation = canonical(gene.rotation);
    const RefineResult refined = refine_pose(stereo, marker, segmented[0], segmented[1], config.fitness.ring_scale,
                                             gene, config.refine, last_fully_seen ? &*last_fully_seen : nullptr,
                                             &frames, &stages);
    result.T_cam_marker_gene = gene;
    result.T_cam_marker = refined.T_cam_marker;  // canonical: the gene itself, or refine_pose's canonical moves of it
    result.hidden_sphere = refined.hidden_sphere;
    result.rotation_held = refined.held_rotation;
    result.T_H_marker = rig.T_H_cam * result.T_cam_marker;
    result.T_H_marker.rotation = canonical(result.T_H_marker.rotation);
    result.fitness = ga->best_fitness();
    result.smooth_fitness = refined.smooth_fitness;
    result.gene_smooth_fitness = refined.start_smooth_fitness;
    // One sphere of n hidden, the pose held to the last full view: the visible spheres can give at most (n - 1)/n of
    // a full view's fitness, and are asked for that share of the threshold.
    const double n = static_cast<double>(marker.spheres.size());
    result.detected = result.fitness >= config.fitness.detect_threshold * (refined.held_rotation ? (n - 1) / n : 1.0);
    if (result.detected && refined.hidden_count == 0) last_fully_seen = result.T_cam_marker;
    // Lost, the last full view says nothing of where the marker comes back. One sphere hidden is not lost, though
    // two matched spheres of three score about 2/3 of a full view, which can be under the threshold.
    if (!result.detected && refined.hidden_count != 1) last_fully_seen.reset();
    result.uncertainty =
        elite_spread(decoded_population(static_cast<std::size_t>(elite_count(config.ga))), result.T_cam_marker);
  }

  // The first `count` genes of the population the pose came from (best first; wide: its elites' slots).
  std::vector<Transform> decoded_population(std::size_t count) const {
    const std::vector<Gene> genes = ga->population();
    std::vector<Transform> poses;
    for (std::size_t i = 0; i < std::min(count, genes.size()); ++i) {
      poses.push_back(codec.decode(genes[i]));
      poses.back().rotation = canonical(poses.back().rotation);
    }
    return poses;
  }
};

Tracker::Tracker(const StereoRig& rig, const Marker& marker, const TrackerConfig& config)
    : impl_(std::make_unique<Impl>(rig, marker, config)) {}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

TrackResult Tracker::track(const ImageViewBGR& left, const ImageViewBGR& right, std::optional<double> time_s) {
  Impl& s = *impl_;
  check_view(left, s.rig.left, "left");
  check_view(right, s.rig.right, "right");
  TrackResult result;
  const auto t0 = Clock::now();

  // Step 1: segment both images into per-class row prefix sums.
  result.hue_classes = {s.adaptation.classes(0), s.adaptation.classes(1)};
  const ImageViewBGR* frames[2] = {&left, &right};
  s.stages.run(2, [&](std::size_t cam) { segment_into(*frames[cam], result.hue_classes[cam], s.segmented[cam]); });
  const auto t1 = Clock::now();

  // Step 2: evolve the surviving population on this frame (ga.search picks the GA).
  s.backend->set_frame(s.segmented[0], s.segmented[1]);
  s.ga->set_frame(s.segmented[0], s.segmented[1]);
  const EvolveStats stats = s.ga->evolve_frame(*s.backend, s.config.fitness.detect_threshold);
  result.generations = stats.generations;
  result.evaluations = stats.evaluations;
  const auto t2 = Clock::now();

  // Step 3: the best gene, refined on the smooth fitness (and held about a hidden sphere's axis), is the pose.
  s.refine_best_gene(result, {left, right});
  const auto t3 = Clock::now();

  // Step 4: the pose teaches the next frame's classes, and is filtered.
  if (s.config.adaptation.enabled) {
    s.adaptation.update({left, right}, project_marker(s.stereo, s.marker, result.T_cam_marker), result.fitness,
                        s.config.fitness.detect_threshold);
    result.adaptation_reset = s.adaptation.reset_last_update();
  }
  const double dt_s = s.frame_interval(time_s);
  result.T_cam_marker_filtered =
      s.config.filter.enabled ? s.filter.update(result.T_cam_marker, result.detected, dt_s) : result.T_cam_marker;
  const auto t4 = Clock::now();

  result.times = {.segment_ms = ms_between(t0, t1),
                  .evolve_ms = ms_between(t1, t2),
                  .refine_ms = ms_between(t2, t3),
                  .adapt_filter_ms = ms_between(t3, t4),
                  .frame_ms = ms_between(t0, t4)};
  return result;
}

void Tracker::reset() {
  Impl& s = *impl_;
  s.ga->reset();
  s.filter.reset();
  s.last_time_s.reset();
  s.last_fully_seen.reset();
  s.adaptation = HueAdaptation(s.marker, s.config.adaptation, s.config.fitness.ring_scale);
}

void Tracker::set_generations_per_frame(int per_frame) {
  const GaParams& ga = impl_->config.ga;
  if (ga.generations_per_frame == 0)
    throw std::invalid_argument("set_generations_per_frame: ga.generations_per_frame is auto (0)");
  if (per_frame < 1 || per_frame > ga.generations_per_frame)
    throw std::invalid_argument("set_generations_per_frame: " + std::to_string(per_frame) + " is not in 1.." +
                                std::to_string(ga.generations_per_frame));
  const int leader = static_cast<int>(
      std::lround(static_cast<double>(ga.leader_generations) * per_frame / ga.generations_per_frame));
  impl_->ga->set_generations(per_frame, leader);
}

std::vector<Transform> Tracker::population() const {
  return impl_->decoded_population(std::numeric_limits<std::size_t>::max());
}

void Tracker::evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) {
  if (T_cam_marker.size() != fitness.size())
    throw std::invalid_argument("Tracker::evaluate: " + std::to_string(T_cam_marker.size()) + " poses but " +
                                std::to_string(fitness.size()) + " fitness slots");
  if (T_cam_marker.empty()) return;
  impl_->backend->evaluate(T_cam_marker, fitness);
}

std::vector<ProjectedSphere> Tracker::project(const Transform& T_cam_marker) const {
  const MarkerSilhouettes silhouettes = project_marker(impl_->stereo, impl_->marker, T_cam_marker);
  std::vector<ProjectedSphere> out;
  for (int cam = 0; cam < 2; ++cam)
    for (std::size_t k = 0; k < silhouettes[cam].size(); ++k) {
      const SphereSilhouette& s = silhouettes[cam][k];
      out.push_back({cam, static_cast<int>(k), s.visible, s.circle.cx_px, s.circle.cy_px, s.circle.r_px});
    }
  return out;
}

const StereoRig& Tracker::rig() const { return impl_->rig; }
const Marker& Tracker::marker() const { return impl_->marker; }
const TrackerConfig& Tracker::config() const { return impl_->config; }
const char* Tracker::backend_name() const { return impl_->backend->name(); }

}  // namespace dualeye
