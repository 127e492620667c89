// What the LED renderer draws (paper 004's scenes): one camera, the LED marker, the water with its daylight, the
// water surface and its reflections of the lights, sun rays, other lights, and the sensor with its exposure.
// docs/led-scenes.md says where each value comes from.
//
// Units: mm, and radiances in units of the sensor's clipping level at gain 1 (a pixel of radiance 1 reads 255 at
// the default exposure), per channel in OpenCV's B, G, R order. Frames: the camera frame is OpenCV's (x right,
// y down, z forward); the camera is level, so its y is the vertical, and it turns only about that y (a pan). The
// world frame is the camera frame at zero pan: the water surface and the distractor lights are fixed in it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dualeye/camera.hpp"
#include "dualeye/pose.hpp"
#include "engine/model/led_marker.hpp"

namespace dualeye::sim {

struct LedWater {
  // Beer-Lambert coefficient c per channel, 1/m: clear pool water, red absorbed fastest.
  Eigen::Vector3d attenuation_per_m{0.06, 0.08, 0.30};
  // The empty water's radiance looking straight up and straight down (daylight from the surface); between, it
  // follows (1 + sin elevation) / 2.
  Eigen::Vector3d background_up_bgr{0.29, 0.31, 0.23};
  Eigen::Vector3d background_down_bgr{0.07, 0.075, 0.05};
  // Small-angle (forward) scattering coefficient b, 1/m: the share 1 - exp(-b L) of a light's flux over a path L
  // that reaches the camera as a glow round it, and how much wider that glow gets per metre of path.
  double forward_scatter_per_m = 0.10;
  double glow_widening_px_per_m = 1.2;
};

// The lights' look before the water, per led::LedColour (red, green, blue).
struct LedLook {
  // The camera's response to each LED's light in its B, G, R channels, brightest 1: the Bayer filters overlap,
  // so a bright LED reaches every channel a little (its centre then clips white in all of them).
  std::array<Eigen::Vector3d, 3> response_bgr{Eigen::Vector3d{0.02, 0.05, 1.0}, Eigen::Vector3d{0.10, 1.0, 0.05},
                                              Eigen::Vector3d{1.0, 0.12, 0.05}};
  // The emitter's radiance in its brightest channel, seen squarely (it falls as the cosine off the LED's axis).
  // Red is twice as bright: the water takes it fastest.
  std::array<double, 3> radiance{2500, 1200, 1200};
};

// The sensor and lens.
struct LedSensor {
  double gain = 1.0;         // exposure (aperture, shutter and gain together), relative to the default
  double noise_sigma = 2.0;  // Gaussian sensor noise, 8-bit grey levels
  // The lens and the LED's dome spread this share of a light's flux into a glow of this e-folding width past
  // the disc's edge, whatever the water (the water adds its own, LedWater).
  double lens_glow_share = 0.01;
  double lens_glow_width_px = 2.0;
};

// The water surface, a plane height_mm above the camera (y = -height_mm). A light below it is mirrored across it;
// the camera sees the mirror image where the reflection is total (beyond the critical angle, 48.6 deg from the
// vertical); inside Snell's window the 2-7 % partial reflection is lost in the daylight coming through.
struct WaterSurface {
  bool present = false;  // reflections drawn at all (the camera near enough below the surface)
  double height_mm = 800;
  // Of the totally reflected light, the share that stays in the mirror image; the rest the ripples throw elsewhere.
  double image_share = 0.5;
  // Ripples: the surface's slope oscillates with this amplitude (rad) and period, which moves each light's
  // mirror image by twice the slope times its distance behind the surface, and stretches it vertically by up to
  // 1 + stretch (radiance spread over the streak).
  double ripple_slope_rad = 0.01;
  double ripple_period_s = 1.3;
  double ripple_stretch = 1.5;
};

// Sunlight entering through the surface above the image, as bright shafts: straight lines parallel to the
// direction toward the sun (seen from the water), so their images fan out from its vanishing point.
struct SunRays {
  int count = 0;
  double radiance = 0.3;                        // a shaft's peak at the image's top row
  Eigen::Vector3d colour_bgr{0.95, 1.0, 0.75};  // daylight after the water above
  double elevation_deg = 68, azimuth_deg = 15;  // toward the sun, world frame (refracted: at most 41.4 deg from up)
  double width_px = 18;                         // a shaft's mean half-width at the top row
  double fade_px = 260;                         // e-folding of the shafts' brightness down the image
  double drift_px = 30, period_s = 9;           // how far and how slowly each shaft sways
  std::uint64_t layout_seed = 7;                // where the shafts are
};

// A bright source that is not the marker: a lamp, another vehicle's light. Drawn like an LED (disc and glow).
struct Distractor {
  std::string name;
  Eigen::Vector3d position_world_mm = Eigen::Vector3d::Zero();
  double diameter_mm = 10;
  Eigen::Vector3d response_bgr{1, 1, 1};  // as LedLook's: the camera's response to its light
  double radiance = 1000;                 // in its brightest channel; it shines toward the camera
};

struct LedScene {
  CameraIntrinsics camera;
  led::LedMarker marker;
  LedWater water;
  LedLook look;
  LedSensor sensor;
  WaterSurface surface;
  SunRays sun;
  std::vector<Distractor> distractors;
};

// What changes from frame to frame.
struct LedView {
  double time_s = 0;
  Transform T_cam_marker;     // the marker in the camera frame, mm
  double camera_pan_deg = 0;  // the camera turned about its y from the world frame; positive looks toward +x
  bool lights_on = true;      // the marker's LEDs switched on
};

// A BlueROV2-like low-light camera: 800 x 600 (the paper's stream), horizontal field of view 80 deg
// (fx = fy = 477 px), principal point a little off centre, mild barrel distortion (k1 = -0.1).
CameraIntrinsics bluerov2_led_camera();

// That camera, the default LED marker, clear pool water in daylight, the default exposure; no surface, sun rays
// or distractors.
LedScene default_led_scene();

// The world-to-camera transform of a camera panned by pan_deg (a turn about its y).
Transform T_cam_world(double camera_pan_deg);

}  // namespace dualeye::sim
