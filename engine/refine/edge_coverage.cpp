#include "engine/refine/edge_coverage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace dualeye {
namespace {

constexpr int kSectors = 24;
constexpr double kSphereInner = 0.55, kSphereOuter = 0.85, kWaterInner = 1.6;
// The water's bins are about this many pixels of arc at the band's middle, so that a bin follows what lies straight
// out from an edge pixel (water_bins). Over the band's depth (1.6 r to the reach, 7 px for a 21 px disk and the
// default ring) a bin holds about 20 pixels, enough for a median.
constexpr double kWaterBinArcPx = 3.0;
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
  void add(const std::uint8_t* p, const Eigen::Vector3d& decoded) {
    sum += Eigen::Vector3d(p[0], p[1], p[2]), decoded_sum += decoded, ++n;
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

// The sphere's colours as its shading varies, for the colour of its unlit limb. Lit by a lamp, a sphere's pixel is
// u + t L: L its colour in the lamp's light, t the shading, u what is left with the lamp's light gone, mostly the
// light the water between it and the camera scatters back. That veil is the water's own colour, dimmed by the
// share of the water's depth the path is: u = k ws, not black. Unmixed as black, an unlit limb reads as 1 - k
// covered, and the edge on the side away from the lamp moves in. The sphere band's pixels lie along the line
// u + t L: k is where it passes closest to the line from black through the water's colour. A pixel with a
// channel at 255 is left out: clipped, it no longer follows t.
class ShadingLine {
 public:
  void add(const std::uint8_t* p, const Eigen::Vector3d& decoded) {
    if (std::max({p[0], p[1], p[2]}) == 255) return;
    sum_ += decoded, scatter_ += decoded * decoded.transpose(), ++n_;
  }
  // k, unchecked (EdgeCoverage checks the pooled value); 0 when the shading does not vary by a grey level along
  // the line, which then has no direction.
  double veil_share(const Eigen::Vector3d& water) const {
    if (n_ < 2) return 0;
    const Eigen::Vector3d mean = sum_ / n_;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter_ / n_ - mean * mean.transpose());
    if (!(solver.eigenvalues()[2] >= 1.0)) return 0;
    Eigen::Matrix<double, 3, 2> lines;  // mean + s e = k water, solved for (k, s) in least squares
    lines << water, -solver.eigenvectors().col(2);
    return (lines.transpose() * lines).ldlt().solve(lines.transpose() * mean)[0];
  }

 private:
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter_ = Eigen::Matrix3d::Zero();
  int n_ = 0;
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

// The direction of (dx, dy) as a fraction of a turn, in [0, 1].
double turn_of(double dx, double dy) { return std::atan2(dy, dx) / (2 * std::numbers::pi) + (dy < 0 ? 1.0 : 0.0); }

// The bin of direction `turn` among `bins` round the centre, and the weight of the next one. Binned with shift 0;
// blended with shift 0.5, so that a bin's colour stands at its middle and the blend varies smoothly round.
void bin_of(double turn, int bins, double shift, int& bin, double& next_weight) {
  const double u = turn * bins - shift + bins;
  const double f = std::floor(u);
  bin = static_cast<int>(f) % bins;
  next_weight = u - f;
}

// A support rod leaves a sphere along a radius of its image (it starts at the centre), and a mount's edge can pass
// between the silhouette and the band: the background an edge pixel blends with is what lies straight out from
// it. The sphere's 24 sectors (15 degrees, 6 px of arc at a 22 px edge) would blend a 6 px rod with the water
// either side of it, and a dark mount beside the edge would then read as the sphere's unlit limb.
int water_bins(double band_radius_px) {
  const int bins = static_cast<int>(std::lround(2 * std::numbers::pi * band_radius_px / kWaterBinArcPx));
  return std::clamp(bins, kSectors, 1024);
}

}  // namespace

EdgeColours::EdgeColours(const ImageViewBGR& image, const SegmentedImage& segmented, int class_index,
                         const Circle& circle, double reach, bool srgb)
    : circle_(circle), reach_(reach), srgb_(srgb) {
  const double r = circle.r_px;
  if (!(r > 0) || !std::isfinite(circle.cx_px) || !std::isfinite(circle.cy_px)) return;
  const double extent = reach * r;
  x0_ = std::max(0, static_cast<int>(std::floor(circle.cx_px - extent)));
  y0_ = std::max(0, static_cast<int>(std::floor(circle.cy_px - extent)));
  x1_ = std::min(image.width_px - 1, static_cast<int>(std::ceil(circle.cx_px + extent)));
  y1_ = std::min(image.height_px - 1, static_cast<int>(std::ceil(circle.cy_px + extent)));
  if (x1_ < x0_ || y1_ < y0_) return;

  const Decoder decode(srgb);
  const int bins = water_bins(0.5 * (kWaterInner + reach) * r);
  std::array<Mean, kSectors> sphere;
  std::vector<Median> water(bins);
  Mean sphere_all;
  ShadingLine shading;
  const std::uint8_t* labels = segmented.labels().data();
  for (int y = y0_; y <= y1_; ++y)
    for (int x = x0_; x <= x1_; ++x) {
      const double dx = x - circle.cx_px, dy = y - circle.cy_px, d = std::hypot(dx, dy) / r;
      const bool sphere_band = d >= kSphereInner && d <= kSphereOuter, water_band = d >= kWaterInner && d <= reach;
      if (!sphere_band && !water_band) continue;  // the angle (atan2) is most of the cost: only where it is used
      const bool in_class = segmented.row_count(class_index, y, x, x) > 0;
      int b;
      double unused;
      if (in_class && sphere_band) {
        bin_of(turn_of(dx, dy), kSectors, 0, b, unused);
        const std::uint8_t* p = image.pixel(x, y);
        const Eigen::Vector3d decoded = decode(p);  // one pixel, three sums
        sphere[b].add(p, decoded), sphere_all.add(p, decoded), shading.add(p, decoded);
      } else if (!in_class && water_band && labels[static_cast<std::size_t>(y) * segmented.width() + x] == 0) {
        bin_of(turn_of(dx, dy), bins, 0, b, unused);
        water[b].add(image.pixel(x, y));
      }
    }
  // A direction without samples takes the whole band's colour, pooled only when one needs it.
  const bool water_gap = std::any_of(water.begin(), water.end(), [](const Median& m) { return m.n() == 0; });
  Median water_all;
  if (water_gap)
    for (const Median& m : water) water_all.merge(m);
  if (sphere_all.n == 0 || (water_gap && water_all.n() == 0)) return;
  const Eigen::Vector3d water_pooled = water_gap ? water_all.value() : Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> w(bins);
  for (int i = 0; i < bins; ++i) {
    const Eigen::Vector3d water_median = water[i].n() > 0 ? water[i].value() : water_pooled;
    int s;
    double unused;
    bin_of((i + 0.5) / bins, kSectors, 0, s, unused);  // the sector the bin's middle falls in
    if (((sphere[s].n > 0 ? sphere[s] : sphere_all).value() - water_median).squaredNorm() < kMinContrast2) return;
    w[i] = decode(water_median);
    water_mean_ += w[i] / bins;
  }
  sphere_.resize(kSectors);
  for (int s = 0; s < kSectors; ++s) sphere_[s] = (sphere[s].n > 0 ? sphere[s] : sphere_all).decoded();
  water_ = std::move(w);
  veil_estimate_ = shading.veil_share(water_mean_);
}

double shared_veil_share(std::vector<double> estimates) {
  if (estimates.empty()) return 0;
  const auto middle = estimates.begin() + estimates.size() / 2;
  std::nth_element(estimates.begin(), middle, estimates.end());
  return *middle;
}

EdgeCoverage::EdgeCoverage(const ImageViewBGR& image, const SegmentedImage& segmented, int class_index,
                           const Circle& circle, double reach, bool srgb) {
  const EdgeColours colours(image, segmented, class_index, circle, reach, srgb);
  *this = EdgeCoverage(image, segmented, class_index, colours, colours.veil_estimate());
}

EdgeCoverage::EdgeCoverage(const ImageViewBGR& image, const SegmentedImage& segmented, int class_index,
                           const EdgeColours& colours, double veil_share) {
  if (!colours.usable()) return;
  const double k = veil_share;
  const double veil =
      k > 0 && k < 1 && (1 - k) * (1 - k) * colours.water_mean_.squaredNorm() >= kMinContrast2 ? k : 0.0;
  const Circle& circle = colours.circle_;
  const double r = circle.r_px, extent = colours.reach_ * r;
  const std::vector<Eigen::Vector3d>& c = colours.sphere_;
  const std::vector<Eigen::Vector3d>& w = colours.water_;
  const int bins = static_cast<int>(w.size());
  const Decoder decode(colours.srgb_);
  x0_ = colours.x0_, y0_ = colours.y0_;
  width_ = colours.x1_ - x0_ + 1, height_ = colours.y1_ - y0_ + 1;
  prefix_.assign(static_cast<std::size_t>(height_) * (width_ + 1), 0.0);
  for (int y = y0_; y <= colours.y1_; ++y) {
    double* prefix = &prefix_[static_cast<std::size_t>(y - y0_) * (width_ + 1)];
    for (int x = x0_; x <= colours.x1_; ++x) {
      const double dx = x - circle.cx_px, dy = y - circle.cy_px;
      if (dx * dx + dy * dy > extent * extent) {  // the patch's corners: no disk or ring the search tries reaches
        prefix[x - x0_ + 1] = prefix[x - x0_];
        continue;
      }
      // Inside the band the sphere's colour was taken from, a pixel of its class is the sphere, whatever its
      // shade: unmixed, a highlight's white or the shading's gradient would read as part water, and that share
      // would follow the water's colour round the centre, which a rod or a mount behind the sphere changes.
      if (dx * dx + dy * dy < kSphereOuter * kSphereOuter * r * r && segmented.row_count(class_index, y, x, x) > 0) {
        prefix[x - x0_ + 1] = prefix[x - x0_] + 1.0;
        continue;
      }
      const double turn = turn_of(dx, dy);
      int s, i;
      double t, u;
      bin_of(turn, kSectors, 0.5, s, t);
      bin_of(turn, bins, 0.5, i, u);
      const Eigen::Vector3d cs = (1 - t) * c[s] + t * c[(s + 1) % kSectors];
      const Eigen::Vector3d ws = (1 - u) * w[i] + u * w[(i + 1) % bins];
      // A blend of the water and the sphere at any shading t: pixel = a (k ws + t (cs - k ws)) + (1 - a) ws, k
      // the veil share (ShadingLine). Solved in the plane of the two colours as pixel = x cs + y ws, the sphere's
      // share is a = (1 - y - k x) / (1 - k) whatever t, so a limb that darkens past the colour sampled inside
      // it still counts as covered (along the line from ws to cs, or by the distance from ws, a darker sphere
      // pixel reads as less sphere, and the edge moves towards the lamp). A pixel darker than the water is the
      // sphere's unlit limb or something dark beside it, never the water or a highlight: the chroma test, which
      // would refuse a green limb gone nearly black, is not asked.
      const Eigen::Vector3d pixel = decode(image.pixel(x, y));
      double alpha = 0;
      if (pixel.sum() < ws.sum() || sphere_like(pixel - ws, cs - ws)) {
        Eigen::Matrix<double, 3, 2> blend;
        blend << cs, ws;
        const Eigen::Vector2d xy = (blend.transpose() * blend).ldlt().solve(blend.transpose() * pixel);
        alpha = xy[0] > 0 ? (1.0 - xy[1] - veil * xy[0]) / (1 - veil) : 0.0;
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
