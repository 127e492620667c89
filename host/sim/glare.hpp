// Glare that turns hue white, drawn over rendered frames: the lamp's blown-out reflection on each sphere (where
// the mirror direction meets the camera, so it moves with the pose) and soft white glints in the water (sun or
// lamp light off particles and the housing ports), which drift and twinkle.
#pragma once

#include <cstdint>
#include <vector>

#include "dualeye/pose.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scene.hpp"

namespace dualeye::sim {

class GlareField {
 public:
  // `spots` glints in each camera (each housing port has its own), radius 5-30 px, some stretched into streaks.
  GlareField(int spots, std::uint64_t seed);
  // Draws the glare as it is at time_s. The scene gives the rig, the marker and the lamp; T_cam_marker is the
  // left camera's view of the marker this frame; `hidden` lists the sphere indices not drawn, as for render().
  void draw(const Scene& scene, const Transform& T_cam_marker, double time_s, StereoFrame& frame,
            const std::vector<int>& hidden = {}) const;
  int spots() const { return static_cast<int>(spots_[0].size()); }

 private:
  struct Spot {
    double u0, v0;            // start, as fractions of the image width and height
    double du_px_s, dv_px_s;  // drift
    double radius_px, elongation, angle_rad;
    double twinkle_hz, phase;
  };
  std::vector<Spot> spots_[2];  // per camera: left, right
};

}  // namespace dualeye::sim
