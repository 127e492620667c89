#include "engine/fitness/simd/simd_backend.hpp"

#include <stdexcept>
#include <string>

#include "engine/fitness/reference_backend.hpp"
#include "engine/fitness/simd/kernel_tables.hpp"
#include "engine/fitness/simd/simd_kernels.hpp"
#include "engine/parallel/worker_pool.hpp"
#include "engine/geometry/camera_model.hpp"

namespace dualeye {
namespace {

// Below this many poses a population stays on the calling thread: waking the workers costs more than it saves.
constexpr std::size_t kParallelMinPoses = 256;
constexpr std::size_t kPartGranularity = 64;
// See Impl::run.
constexpr std::size_t kPartsTablesAfterPoses = 4096;

simd::KernelCamera kernel_camera(const CameraIntrinsics& intrinsics) {
  const CameraModel model(intrinsics);
  simd::KernelCamera cam;
  std::copy(model.distortion_coefficients(), model.distortion_coefficients() + 14, cam.k);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) cam.tilt[3 * i + j] = model.tilt_matrix()(i, j);
  }
  cam.fx = intrinsics.fx_px, cam.fy = intrinsics.fy_px, cam.cx = intrinsics.cx_px, cam.cy = intrinsics.cy_px;
  cam.max_valid_radius = model.max_valid_radius();
  cam.width = intrinsics.width_px, cam.height = intrinsics.height_px;
  return cam;
}

}  // namespace

struct SimdBackend::Impl {
  Impl(const StereoRig& rig, const Marker& marker, const FitnessParams& params, int threads)
      : checks(rig, marker, params), pool(threads) {
    model.cameras[0] = kernel_camera(rig.left);
    model.cameras[1] = kernel_camera(rig.right);
    const Eigen::Quaterniond& q = rig.T_right_left.rotation;
    const double q_rl[4] = {q.x(), q.y(), q.z(), q.w()};
    std::copy(q_rl, q_rl + 4, model.right_left_q);
    for (int i = 0; i < 3; ++i) model.right_left_t[i] = rig.T_right_left.translation_mm[i];
    for (const Sphere& s : marker.spheres) {
      model.spheres.push_back({s.center_marker_mm.x(), s.center_marker_mm.y(), s.center_marker_mm.z(),
                               0.5 * s.diameter_mm, s.class_index});
    }
    model.ring_scale = params.ring_scale;
    model.definition = FitnessDefinition(rig, marker, params);
  }

  void run(std::span<const Transform> poses, double* fitness, SphereTrace* traces) {
    if (!has_frame) throw std::logic_error("fitness: evaluate before set_frame");
    const std::size_t n = poses.size();
    // The parts' tables cost about 0.5 ms a camera to write (bound by memory bandwidth) and the parts save about
    // 0.5 us an evaluation on a thread, so they are written once a frame has scored this many poses: a default
    // tracker frame (2,160) never writes them, a large population writes them on its first call. The two cameras'
    // are written on two threads where there are two.
    frame_poses += n;
    if (frame_poses >= kPartsTablesAfterPoses && model.cameras[0].columns_offset == 0) {
      pool.run(2, [&](std::size_t cam) { simd::attach_parts_tables(*images[cam], tables[cam], model.cameras[cam]); });
    }
    const std::size_t spheres = model.spheres.size();
    pool.run_ranges(n, kParallelMinPoses, kPartGranularity, [&](std::size_t begin, std::size_t end) {
      simd::evaluate_poses(model, poses.data() + begin, end - begin, fitness + begin,
                           traces ? traces + begin * 2 * spheres : nullptr);
    });
  }

  ReferenceBackend checks;  // set_frame's validation and its messages are the reference's
  simd::KernelModel model;
  std::vector<std::uint16_t> tables[2];
  const SegmentedImage* images[2] = {nullptr, nullptr};  // the frame's, for the parts' tables
  std::size_t frame_poses = 0;
  WorkerPool pool;
  bool has_frame = false;
};

SimdBackend::SimdBackend(const StereoRig& rig, const Marker& marker, const FitnessParams& params, int threads)
    : impl_(std::make_unique<Impl>(rig, marker, params, threads)) {}

SimdBackend::~SimdBackend() = default;

void SimdBackend::set_frame(const SegmentedImage& left, const SegmentedImage& right) {
  impl_->checks.set_frame(left, right);
  impl_->images[0] = &left, impl_->images[1] = &right;
  // Writing a camera's tables is bound by memory bandwidth, so the two cameras are written on two threads where
  // there are two.
  impl_->pool.run(2, [&](std::size_t cam) {
    simd::attach_row_tables(*impl_->images[cam], impl_->tables[cam], impl_->model.cameras[cam]);
  });
  impl_->frame_poses = 0;
  impl_->has_frame = true;
}

void SimdBackend::evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) {
  if (T_cam_marker.size() != fitness.size()) {
    throw std::invalid_argument("fitness: " + std::to_string(T_cam_marker.size()) + " poses but " +
                                std::to_string(fitness.size()) + " fitness slots");
  }
  impl_->run(T_cam_marker, fitness.data(), nullptr);
}

PoseTraces SimdBackend::trace(std::span<const Transform> T_cam_marker) {
  PoseTraces traces(T_cam_marker.size() * 2 * impl_->model.spheres.size());
  std::vector<double> fitness(T_cam_marker.size());
  impl_->run(T_cam_marker, fitness.data(), traces.data());
  for (SphereTrace& t : traces) {
    if (!t.visible) continue;
    const std::size_t cam = (&t - traces.data()) / impl_->model.spheres.size() % 2;
    const simd::KernelCamera& camera = impl_->model.cameras[cam];
    t.bounds_signature = bounds_signature(t.circle, impl_->model.ring_scale, camera.width, camera.height);
  }
  return traces;
}

const char* SimdBackend::target() const { return simd::dispatched_target(); }

}  // namespace dualeye
