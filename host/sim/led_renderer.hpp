// Renders an LED scene (host/sim/led_scene.hpp) to the 8-bit BGR frame its camera delivers: the water's daylight
// gradient, sun rays, every seen light (host/sim/led_sources.hpp) as an anti-aliased disc with its glow, the
// exposure gain, sensor noise and the 8-bit clip. A light's disc is far brighter than the clip level in every
// channel, so its middle reads white; its glow is bright in the LED's own channel alone, so round the white core
// the colour shows (paper 004, II.D and II.G).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "host/sim/led_scene.hpp"
#include "host/sim/led_sources.hpp"

namespace dualeye::sim {

class LedRenderer {
 public:
  // Precomputes each pixel's ray through the lens (OpenCV's undistortPoints) and the water's background.
  // Throws std::invalid_argument for a camera without pixels or a marker that fails led::validate.
  explicit LedRenderer(const LedScene& scene);
  // The frame for this view; noise_seed makes the sensor noise repeatable.
  cv::Mat render(const LedView& view, std::uint64_t noise_seed) const;
  const LedScene& scene() const { return scene_; }

 private:
  // The image point the sun shafts converge to, (u, v) px, above the image.
  std::pair<double, double> sun_vanishing_point(double camera_pan_deg) const;
  void add_sun_rays(const LedView& view, cv::Mat& radiance) const;
  void add_light(const SeenLight& light, cv::Mat& radiance) const;

  LedScene scene_;
  cv::Mat rays_;         // CV_32FC3 unit ray per pixel centre, camera frame
  cv::Mat background_;   // CV_32FC3 the empty water's radiance
  double field_radius_;  // the largest normalised image radius a pixel sees
  struct Shaft {
    double top_px, half_width_px, phase;  // where it crosses the top row at zero pan, its half-width there
  };
  std::vector<Shaft> shafts_;
  std::vector<float> noise_table_;  // unit Gaussian values the sensor noise is drawn from
};

}  // namespace dualeye::sim
