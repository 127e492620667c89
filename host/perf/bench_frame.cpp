#include "host/perf/bench_frame.hpp"

#include <random>

#include "host/io/image_view.hpp"

namespace dualeye::perf {

const BenchFrame& bench_frame() {
  static const BenchFrame frame = [] {
    BenchFrame f;
    f.scene = sim::default_scene();
    f.T_cam_marker_truth.translation_mm = {10, 15, 650};
    f.T_cam_marker_truth.rotation = from_rpy_deg({3, -4, 5});
    f.images = sim::StereoRenderer(f.scene).render(f.T_cam_marker_truth, 1);
    f.left = segment(view_of(f.images.left), f.scene.marker.classes);
    f.right = segment(view_of(f.images.right), f.scene.marker.classes);
    return f;
  }();
  return frame;
}

std::vector<Transform> population_near(const Transform& T_cam_marker_truth, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> mm(0, 10), deg(0, 3);
  std::vector<Transform> poses(n);
  for (Transform& T : poses) {
    T.translation_mm = T_cam_marker_truth.translation_mm + Eigen::Vector3d(mm(rng), mm(rng), mm(rng));
    T.rotation = (T_cam_marker_truth.rotation * from_rpy_deg({deg(rng), deg(rng), deg(rng)})).normalized();
  }
  if (!poses.empty()) poses.front() = T_cam_marker_truth;
  return poses;
}

std::vector<Transform> population_anywhere(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-600, 600), y(-400, 400), z(-300, 3000), unit(-1, 1);
  std::vector<Transform> poses(n);
  for (Transform& T : poses) {
    T.translation_mm = {x(rng), y(rng), z(rng)};
    T.rotation = canonical(Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)));
  }
  return poses;
}

}  // namespace dualeye::perf
