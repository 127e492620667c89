#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dualeye/gene.hpp"

#include "engine/model/shown.hpp"

namespace dualeye {
namespace {

constexpr double kMaxEps = 0.57735026918962584;  // 1/sqrt(3): |eps| < 1 for every corner of the eps cube

void check_range(const char* key, const std::array<double, 2>& range) {
  if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1]))
    throw std::invalid_argument(std::string("search.") + key + ": needs lo < hi, got [" +
                                shown(range[0]) + ", " + shown(range[1]) + "]");
}

}  // namespace

GeneCodec::GeneCodec(const SearchBox& box, int bits) : box_(box), bits_(bits) {
  if (bits < 2 || bits > 16) throw std::invalid_argument("ga.bits: must be in 2..16, got " + std::to_string(bits));
  check_range("x_mm", box.x_mm);
  check_range("y_mm", box.y_mm);
  check_range("z_mm", box.z_mm);
  if (!(box.e_max > 0 && box.e_max <= kMaxEps + 1e-12))
    throw std::invalid_argument("search.e_max: must be in (0, 0.5774], got " + shown(box.e_max));
}

std::array<double, 6> GeneCodec::resolution() const {
  const double steps = max_field();
  return {(box_.x_mm[1] - box_.x_mm[0]) / steps, (box_.y_mm[1] - box_.y_mm[0]) / steps,
          (box_.z_mm[1] - box_.z_mm[0]) / steps, 2 * box_.e_max / steps,
          2 * box_.e_max / steps,                2 * box_.e_max / steps};
}

Transform GeneCodec::decode(const Gene& gene) const {
  const double steps = max_field();
  auto map = [&](int i, double lo, double hi) { return lo + (hi - lo) * gene.field[i] / steps; };
  const Eigen::Vector3d eps(map(3, -box_.e_max, box_.e_max), map(4, -box_.e_max, box_.e_max),
                            map(5, -box_.e_max, box_.e_max));
  const double w = std::sqrt(std::max(0.0, 1.0 - eps.squaredNorm()));
  Transform T_cam_marker;
  T_cam_marker.rotation = Eigen::Quaterniond(w, eps.x(), eps.y(), eps.z()).normalized();
  T_cam_marker.translation_mm = {map(0, box_.x_mm[0], box_.x_mm[1]), map(1, box_.y_mm[0], box_.y_mm[1]),
                                 map(2, box_.z_mm[0], box_.z_mm[1])};
  return T_cam_marker;
}

Gene GeneCodec::encode(const Transform& T_cam_marker) const {
  const double steps = max_field();
  auto quantise = [&](double v, double lo, double hi) {
    const double u = std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
    return static_cast<std::uint16_t>(std::lround(u * steps));
  };
  const Eigen::Quaterniond q = canonical(T_cam_marker.rotation);
  const Eigen::Vector3d& t = T_cam_marker.translation_mm;
  Gene gene;
  gene.field = {quantise(t.x(), box_.x_mm[0], box_.x_mm[1]), quantise(t.y(), box_.y_mm[0], box_.y_mm[1]),
                quantise(t.z(), box_.z_mm[0], box_.z_mm[1]), quantise(q.x(), -box_.e_max, box_.e_max),
                quantise(q.y(), -box_.e_max, box_.e_max),   quantise(q.z(), -box_.e_max, box_.e_max)};
  return gene;
}

bool GeneCodec::bit(const Gene& gene, int i) const {
  return (gene.field[i / bits_] >> (bits_ - 1 - i % bits_)) & 1u;
}

void GeneCodec::flip(Gene& gene, int i) const {
  gene.field[i / bits_] ^= static_cast<std::uint16_t>(1u << (bits_ - 1 - i % bits_));
}

}  // namespace dualeye
