// The lights of an LED scene as the camera sees them this frame: each marker LED that is on and faces the camera,
// each one's mirror image in the water surface where the reflection is total, and each distractor, as a disc of
// known radiance with a glow round it, after the water. The LED renderer draws these; tests read them.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "host/sim/led_scene.hpp"

namespace dualeye::sim {

struct SeenLight {
  enum class Kind { marker, reflection, distractor };
  Kind kind = Kind::marker;
  int index = 0;                  // into the marker's leds (marker, reflection) or the scene's distractors
  Eigen::Vector3d direction_cam;  // unit, toward the light's (or its mirror image's) centre, camera frame
  double path_mm = 0;             // the light's path through the water to the camera
  double radius_rad = 0;          // the disc's angular radius
  Eigen::Vector3d disc_bgr;       // the disc's radiance at the sensor, before the exposure gain
  Eigen::Vector3d glow_bgr;       // the glow's radiance at the disc's edge; it falls by e every glow_width_px
  double glow_width_px = 1;
  double stretch = 1;  // disc and glow drawn this much longer along image_up (ripples)
};

// Lights behind the camera are left out; the renderer clips the rest to the image.
std::vector<SeenLight> seen_lights(const LedScene& scene, const LedView& view);

// The image's upward direction at a unit ray `direction` (camera frame, level camera): the vertical made
// perpendicular to the ray. Reflections wobble and stretch along it.
Eigen::Vector3d image_up(const Eigen::Vector3d& direction);

// Where the water surface mirrors a point below it: across the plane y = -height_mm (camera frame, which is level).
Eigen::Vector3d mirrored_across_surface(const Eigen::Vector3d& p_cam_mm, double height_mm);

// Whether the camera sees a point's mirror image by total internal reflection: the point lies below the surface
// and the ray to its mirror image meets the surface more than the critical angle from the vertical.
bool totally_reflected(const Eigen::Vector3d& p_cam_mm, double height_mm);

// A marker LED's emission toward direction `toward_cam` (unit, from the LED) relative to seen squarely: the cosine
// off its axis (the marker's -z, toward a viewer it faces), 0 behind it.
double led_emission(const Transform& T_cam_marker, const Eigen::Vector3d& toward_cam);

}  // namespace dualeye::sim
