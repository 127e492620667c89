#include "engine/adaptation/hue_adaptation.hpp"

#include <algorithm>
#include <cmath>

#include "engine/adaptation/hue_sampling.hpp"
#include "engine/stats/quantile.hpp"

namespace dualeye {
namespace {

// The core stays clear of the limb, which the lamp leaves dark and the water veils; the ring starts clear of
// the edge pixels, which mix sphere and water.
constexpr double kCoreScale = 0.9, kRingInnerScale = 1.15;
// A sphere teaches its class only when most of its core is plausibly that class: a hidden sphere's disk is water.
constexpr double kMinCoreShare = 0.5;
constexpr std::size_t kMinSamples = 20;
// The floors sit this far under the darkest, palest tenth of the core, so that the limb outside the sampled core,
// darker and veiled, stays in too: a class that keeps only the lit centre makes the fitness prefer a smaller
// disk, a marker placed too far. docs/tracking.md ("Lighting adaptation") has how the factor was chosen.
constexpr double kFloorFactor = 0.6;
// ...and this far above the water of the ring that has the class's hue, so the water stays out.
constexpr double kGuardSat = 0.03, kGuardVal = 0.02;

double wrap180(double deg) { return deg - 360.0 * std::round(deg / 360.0); }
double wrap360(double deg) { return deg - 360.0 * std::floor(deg / 360.0); }

// A class's hue range as offsets from its centre, so a range through 0/360 (red) is an ordinary interval.
struct HueFrame {
  double centre_deg, lo_off, hi_off;
};
HueFrame hue_frame(const HueClass& c) {
  const double width = wrap360(c.hue_hi_deg - c.hue_lo_deg);
  return {wrap360(c.hue_lo_deg + width / 2), -width / 2, width / 2};
}

// What one camera's spheres of one class say the class should be, or false when they say too little.
bool target_class(const HueClass& base, const AdaptationParams& p, const std::vector<SphereSamples>& spheres,
                  HueClass& target) {
  const HueFrame f = hue_frame(base);
  const double window_lo = f.lo_off - p.max_hue_shift_deg, window_hi = f.hi_off + p.max_hue_shift_deg;
  auto plausible = [&](const Hsv& h) {
    const double off = wrap180(h.h_deg - f.centre_deg);
    return off >= window_lo && off <= window_hi && h.s >= p.sat_floor && h.v >= p.val_floor;
  };
  std::vector<double> hue_off, sat, val;
  std::vector<const Hsv*> ring;
  for (const SphereSamples& s : spheres) {
    const auto n = std::count_if(s.core.begin(), s.core.end(), plausible);
    if (s.core.empty() || n < kMinCoreShare * s.core.size()) continue;
    for (const Hsv& h : s.core)
      if (plausible(h)) {
        hue_off.push_back(wrap180(h.h_deg - f.centre_deg));
        sat.push_back(h.s);
        val.push_back(h.v);
      }
    for (const Hsv& h : s.ring) ring.push_back(&h);
  }
  if (hue_off.size() < kMinSamples) return false;

  // Widened or moved out, never narrowed inside the marker's own range: a narrower range cuts the spheres' edge
  // pixels, whose hue leans to the water's, and a correct pose can then score under a wrong one
  // (docs/tracking.md, "Lighting adaptation").
  const double lo = std::clamp(stats::quantile(hue_off, 0.05) - p.hue_margin_deg, f.lo_off - p.max_hue_shift_deg,
                               f.lo_off);
  const double hi = std::clamp(stats::quantile(hue_off, 0.95) + p.hue_margin_deg, f.hi_off,
                               f.hi_off + p.max_hue_shift_deg);
  if (!(lo < hi)) return false;
  auto in_range = [&](const Hsv& h) {
    const double off = wrap180(h.h_deg - f.centre_deg);
    return off >= lo && off <= hi;
  };
  std::vector<double> ring_sat;
  for (const Hsv* h : ring)
    if (in_range(*h)) ring_sat.push_back(h->s);
  double sat_min = kFloorFactor * stats::quantile(sat, 0.1);
  if (!ring_sat.empty()) sat_min = std::max(sat_min, stats::quantile(ring_sat, 0.95) + kGuardSat);
  sat_min = std::clamp(sat_min, std::min(p.sat_floor, base.sat_min), base.sat_min);
  std::vector<double> ring_val;
  for (const Hsv* h : ring)
    if (in_range(*h) && h->s >= sat_min) ring_val.push_back(h->v);
  double val_min = kFloorFactor * stats::quantile(val, 0.1);
  if (!ring_val.empty()) val_min = std::max(val_min, stats::quantile(ring_val, 0.95) + kGuardVal);
  val_min = std::clamp(val_min, std::min(p.val_floor, base.val_min), base.val_min);

  target = base;
  target.hue_lo_deg = f.centre_deg + lo;  // offsets, unwrapped: smoothed in this frame, wrapped when used
  target.hue_hi_deg = f.centre_deg + hi;
  target.sat_min = sat_min;
  target.val_min = val_min;
  return true;
}

}  // namespace

HueAdaptation::HueAdaptation(const Marker& marker, const AdaptationParams& params, double ring_scale)
    : marker_(marker), params_(params), ring_scale_(ring_scale), adapted_{marker.classes, marker.classes} {}

void HueAdaptation::update(const std::array<ImageViewBGR, 2>& images, const MarkerSilhouettes& silhouettes,
                           double fitness, double detect_threshold) {
  reset_ = false;
  lost_frames_ = fitness < detect_threshold ? lost_frames_ + 1 : 0;
  if (lost_frames_ >= params_.reset_frames) {
    adapted_ = {marker_.classes, marker_.classes};
    lost_frames_ = 0;
    reset_ = true;
    return;
  }
  if (fitness < params_.min_fitness) return;
  for (int cam = 0; cam < 2; ++cam)
    for (std::size_t k = 0; k < marker_.classes.size(); ++k) {
      std::vector<SphereSamples> spheres;
      for (std::size_t i = 0; i < marker_.spheres.size(); ++i) {
        const SphereSilhouette& s = silhouettes[cam][i];
        if (s.visible && marker_.spheres[i].class_index == static_cast<int>(k))
          spheres.push_back(sample_sphere(images[cam], s.circle, kCoreScale, kRingInnerScale, ring_scale_));
      }
      HueClass target;
      if (!target_class(marker_.classes[k], params_, spheres, target)) continue;
      // Smoothed as unwrapped angles about the present range, so a step through 0/360 is a small step.
      HueClass& now = adapted_[cam][k];
      const double a = params_.smoothing;
      const double lo = now.hue_lo_deg + a * wrap180(target.hue_lo_deg - now.hue_lo_deg);
      const double width = wrap360(now.hue_hi_deg - now.hue_lo_deg);
      const double target_width = target.hue_hi_deg - target.hue_lo_deg;
      now.hue_lo_deg = wrap360(lo);
      now.hue_hi_deg = wrap360(lo + width + a * (target_width - width));
      now.sat_min += a * (target.sat_min - now.sat_min);
      now.val_min += a * (target.val_min - now.val_min);
    }
}

}  // namespace dualeye
