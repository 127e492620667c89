#include "host/sim/led_scene.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace dualeye::sim {

CameraIntrinsics bluerov2_led_camera() {
  // fx = 400 / tan(40 deg) = 476.7: the 80 deg horizontal field the issue gives the BlueROV2's low-light camera.
  return {800, 600, 477, 477, 401.3, 298.2, {-0.10, 0, 0, 0, 0}};
}

LedScene default_led_scene() {
  LedScene scene;
  scene.camera = bluerov2_led_camera();
  scene.marker = led::default_led_marker();
  return scene;
}

Transform T_cam_world(double camera_pan_deg) {
  // A camera turned by +pan about y sees the world turned by -pan.
  Transform T;
  T.rotation = Eigen::AngleAxisd(-camera_pan_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY());
  return T;
}

}  // namespace dualeye::sim
