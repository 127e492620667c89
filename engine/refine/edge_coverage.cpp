#include "engine/refine/edge_coverage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace dualeye {
namespace {

constexpr int kSectors = 24;
constexpr double kSphereInner = 0.55, kSphereOuter = 0.85, kWaterInner = 1.6;
// Colours closer than this (squared, 0..255 per channel) are not two things to unmix: noise would decide.
constexpr double kMinContrast2 = 30.0 * 30.0;
constexpr double kMinChromaCosine = 0.5;

using DecodingTable = std::array<double, 256>;

DecodingTable decoding_table(bool srgb) {
  DecodingTable table;
  for (int v = 0; v < 256; ++v) {
    const double u = v / 255.0;
    table[v] = srgb ? 255.0 * (u <= 0.04045 ? u / 12.92 : std::pow((u + 0.055) / 1.055, 2.4)) : v;
  }
  return table;
}

// A pixel value in the scale it is unmixed in (0..255): as read, or decoded from sRGB to linear light. The two
// tables are built once, not per sphere and frame.
class Decoder {
 public:
  explicit Decoder(bool srgb) : linear_(srgb ? kSrgb : kAsRead) {}
  Eigen::Vector3d operator()(const std::uint8_t* p) const { return {linear_[p[0]], linear_[p[1]], linear_[p[2]]}; }
  // Per channel; a median of values as read is the median of their decoded values.
  Eigen::Vector3d operator()(const Eigen::Vector3d& as_read) const {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = linear_[static_cast<int>(as_read[k])];
    return v;
  }

 private:
  static inline const DecodingTable kSrgb = decoding_table(true), kAsRead = decoding_table(false);
  const DecodingTable& linear_;
};

// The sphere's colour round it: the mean as read (for the contrast test, in the scale the noise is in) and the
// mean of the decoded values (for the unmixing).
struct Mean {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), decoded_sum = Eigen::Vector3d::Zero();
  int n = 0;
  void add(const std::uint8_t* p, const Decoder& decode) {
    sum += Eigen::Vector3d(p[0], p[1], p[2]), decoded_sum += decode(p), ++n;
  }
  Eigen::Vector3d value() const { return sum / std::max(n, 1); }
  Eigen::Vector3d decoded() const { return decoded_sum / std::max(n, 1); }
};

// The water's colour round a sphere, per channel the median: a support rod or a neighbour's edge crossing the
// band would pull a mean.
struct Median {
  std::array<std::vector<std::uint8_t>, 3> channels;
  void add(const std::uint8_t* p) {
    for (int k = 0; k < 3; ++k) channels[k].push_back(p[k]);
  }
  int n() const { return static_cast<int>(channels[0].size()); }
  Eigen::Vector3d value() {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      auto& c = channels[k];
      std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
      v[k] = c[c.size() / 2];
    }
    return v;
  }
  void merge(const Median& other) {
    for (int k = 0; k < 3; ++k)
      channels[k].insert(channels[k].end(), other.channels[k].begin(), other.channels[k].end());
  }
};

// Whether a pixel's difference from the water points the sphere's way in colour, brightness aside: the
// chromatic parts (grey removed) of the two differences within 60 degrees. A blend of sphere and water does. A
// grey support rod, the mount or a white highlight differ from blue-green water towards less blue-green: a green
// or blue sphere's test refuses them, a red sphere's cannot tell them from red by chroma alone. A limb darkened
// nearly to black fails it too (its difference from the water is the water's complement): pixels darker than
// the water are not asked (below).
bool sphere_like(const Eigen::Vector3d& from_water, const Eigen::Vector3d& sphere_way) {
  const Eigen::Vector3d grey = Eigen::Vector3d::Ones().normalized();
  const Eigen::Vector3d a = from_water - from_water.dot(grey) * grey, b = sphere_way - sphere_way.dot(grey) * grey;
  return a.dot(b) >= kMinChromaCosine * a.norm() * b.norm();
}

// The sector of direction (dx, dy) and the weight of the next one. Binned with shift 0; blended with shift 0.5,
// so that a sector's colour stands at its middle and the blend varies smoothly round the centre.
void sector_of(double dx, double dy, double shift, int& sector, double& next_weight) {
  const double u = (std::atan2(dy, dx) / (2 * std::numbers::pi) + 1.0) * kSectors - shift + kSectors;
  const double f = std::floor(u);
  sector = static_cast<int>(f) % kSectors;
  next_weight = u - f;
}

}  // namespace

EdgeCoverage::EdgeCoverage(const ImageViewBGR& image, const SegmentedImage& segmented, int class_index,
                           const Circle& circle, double reach, bool srgb) {
  const double r = circle.r_px;
  if (!(r > 0) || !std::isfinite(circle.cx_px) || !std::isfinite(circle.cy_px)) return;
  const double extent = reach * r;
  x0_ = std::max(0, static_cast<int>(std::floor(circle.cx_px - extent)));
  y0_ = std::max(0, static_cast<int>(std::floor(circle.cy_px - extent)));
  const int x1 = std::min(image.width_px - 1, static_cast<int>(std::ceil(circle.cx_px + extent)));
  const int y1 = std::min(image.height_px - 1, static_cast<int>(std::ceil(circle.cy_px + extent)));
  if (x1 < x0_ || y1 < y0_) return;
  width_ = x1 - x0_ + 1, height_ = y1 - y0_ + 1;

  const Decoder decode(srgb);
  std::array<Mean, kSectors> sphere;
  std::array<Median, kSectors> water;
  Mean sphere_all;
  const std::uint8_t* labels = segmented.labels().data();
  for (int y = y0_; y <= y1; ++y)
    for (int x = x0_; x <= x1; ++x) {
      const double dx = x - circle.cx_px, dy = y - circle.cy_px, d = std::hypot(dx, dy) / r;
      const bool sphere_band = d >= kSphereInner && d <= kSphereOuter, water_band = d >= kWaterInner && d <= reach;
      if (!sphere_band && !water_band) continue;  // the angle (atan2) is most of the cost: only where it is used
      const bool in_class = segmented.row_count(class_index, y, x, x) > 0;
      int s;
      double unused;
      sector_of(dx, dy, 0, s, unused);
      if (in_class && sphere_band) sphere[s].add(image.pixel(x, y), decode), sphere_all.add(image.pixel(x, y), decode);
      else if (!in_class && water_band && labels[static_cast<std::size_t>(y) * segmented.width() + x] == 0)
        water[s].add(image.pixel(x, y));
    }
  // A direction without samples takes the whole band's colour, pooled only when one needs it.
  const bool water_gap = std::any_of(water.begin(), water.end(), [](const Median& m) { return m.n() == 0; });
  Median water_all;
  if (water_gap)
    for (const Median& m : water) water_all.merge(m);
  if (sphere_all.n == 0 || (water_gap && water_all.n() == 0)) return;
  const Eigen::Vector3d water_pooled = water_gap ? water_all.value() : Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kSectors> c, w;
  for (int s = 0; s < kSectors; ++s) {
    const Mean& sphere_mean = sphere[s].n > 0 ? sphere[s] : sphere_all;
    const Eigen::Vector3d water_median = water[s].n() > 0 ? water[s].value() : water_pooled;
    if ((sphere_mean.value() - water_median).squaredNorm() < kMinContrast2) return;
    c[s] = sphere_mean.decoded(), w[s] = decode(water_median);
  }

  prefix_.assign(static_cast<std::size_t>(height_) * (width_ + 1), 0.0);
  for (int y = y0_; y <= y1; ++y) {
    double* prefix = &prefix_[static_cast<std::size_t>(y - y0_) * (width_ + 1)];
    for (int x = x0_; x <= x1; ++x) {
      const double dx = x - circle.cx_px, dy = y - circle.cy_px;
      if (dx * dx + dy * dy > extent * extent) {  // the patch's corners: no disk or ring the search tries reaches
        prefix[x - x0_ + 1] = prefix[x - x0_];
        continue;
      }
      int s;
      double t;
      sector_of(dx, dy, 0.5, s, t);
      const int n = (s + 1) % kSectors;
      const Eigen::Vector3d cs = (1 - t) * c[s] + t * c[n], ws = (1 - t) * w[s] + t * w[n];
      const std::uint8_t* p = image.pixel(x, y);
      // A blend of the water and the sphere at any shading t: pixel = a t cs + (1 - a) ws. Its water share,
      // pixel = x cs + y ws solved in the plane of the two colours, is 1 - a whatever t, so a limb that darkens
      // past the colour sampled inside it still counts as covered (along the line from ws to cs, or by the
      // distance from ws, a darker sphere pixel reads as less sphere, and the edge moves towards the lamp).
      // A pixel darker than the water is the sphere's unlit limb or something dark beside it, never the water
      // or a highlight: the chroma test, which would refuse a green limb gone nearly black, is not asked.
      const Eigen::Vector3d pixel = decode(p);
      double alpha = 0;
      if (pixel.sum() < ws.sum() || sphere_like(pixel - ws, cs - ws)) {
        Eigen::Matrix<double, 3, 2> colours;
        colours << cs, ws;
        const Eigen::Vector2d xy = (colours.transpose() * colours).ldlt().solve(colours.transpose() * pixel);
        alpha = xy[0] > 0 ? 1.0 - xy[1] : 0.0;
      }
      prefix[x - x0_ + 1] = prefix[x - x0_] + std::clamp(alpha, 0.0, 1.0);
    }
  }
}

double EdgeCoverage::left_of(int row, double x) const {
  if (row < y0_ || row >= y0_ + height_) return 0;
  const double* prefix = &prefix_[static_cast<std::size_t>(row - y0_) * (width_ + 1)];
  const double u = std::clamp(x + 0.5 - x0_, 0.0, static_cast<double>(width_));
  const int c = std::min(static_cast<int>(u), width_ - 1);
  return prefix[c] + (u - c) * (prefix[c + 1] - prefix[c]);
}

}  // namespace dualeye
