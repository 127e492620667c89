#include "engine/ga/pivot_move.hpp"

#include <numbers>

namespace dualeye {

Gene pivot_move(const GeneCodec& codec, const Gene& parent, std::span<const Eigen::Vector3d> pivots_marker_mm,
                double max_deg, std::mt19937_64& rng) {
  const Transform T = codec.decode(parent);
  std::uniform_int_distribution<std::size_t> sphere(0, pivots_marker_mm.size() - 1);
  std::uniform_real_distribution<double> angle(-max_deg, max_deg);
  const Eigen::Vector3d pivot_marker = pivots_marker_mm[sphere(rng)];
  Eigen::Vector3d axis_cam;
  const Eigen::Vector3d other_marker = pivots_marker_mm[sphere(rng)];
  if (std::bernoulli_distribution(0.5)(rng) && (other_marker - pivot_marker).norm() > 1e-9) {
    axis_cam = T.rotation * (other_marker - pivot_marker).normalized();
  } else {
    std::normal_distribution<double> gauss;
    axis_cam = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
  }
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle(rng) * std::numbers::pi / 180.0, axis_cam));
  const Eigen::Vector3d pivot_cam = T.apply(pivot_marker);
  Transform moved;
  moved.rotation = (turn * T.rotation).normalized();
  moved.translation_mm = pivot_cam - moved.rotation * pivot_marker;
  return codec.encode(moved);
}

}  // namespace dualeye
