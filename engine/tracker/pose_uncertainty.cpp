#include "engine/tracker/pose_uncertainty.hpp"

#include <cmath>

namespace dualeye {

PoseUncertainty elite_spread(std::span<const Transform> elites, const Transform& best) {
  PoseUncertainty u;
  if (elites.size() < 2) return u;
  const double n = static_cast<double>(elites.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Transform& e : elites) mean += e.translation_mm;
  mean /= n;
  Eigen::Vector3d var = Eigen::Vector3d::Zero();
  double angle_sq = 0;
  for (const Transform& e : elites) {
    var += (e.translation_mm - mean).cwiseAbs2();
    const double a = rotation_angle_deg(e.rotation, best.rotation);
    angle_sq += a * a;
  }
  // n - 1: the elites are a sample of the peak, and a handful of them is common (selection_rate * population).
  u.sigma_mm = (var / (n - 1)).cwiseSqrt();
  u.sigma_deg = std::sqrt(angle_sq / n);
  return u;
}

}  // namespace dualeye
