#include "host/sim/led_truth.hpp"

#include <cmath>

#include <opencv2/calib3d.hpp>

#include "host/sim/camera_rays.hpp"
#include "host/sim/led_sources.hpp"

namespace dualeye::sim {

LedTruth led_truth(const LedScene& scene, const LedView& view) {
  const CameraIntrinsics& cam = scene.camera;
  const double field = field_radius(cam);
  LedTruth truth;
  for (const led::Led& led : scene.marker.leds) {
    LedLightTruth light;
    light.name = led.name;
    const Eigen::Vector3d p = view.T_cam_marker.apply(led.position_mm);
    light.lit = view.lights_on && led_emission(view.T_cam_marker, -p.normalized()) > 0;
    if (p.z() > 0) {
      std::vector<cv::Point2d> pixel;
      cv::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                        camera_matrix(cam), cv::Mat(cam.distortion), pixel);
      light.pixel = {pixel[0].x, pixel[0].y};
      light.in_view = std::hypot(p.x() / p.z(), p.y() / p.z()) <= field && pixel[0].x >= -0.5 &&
                      pixel[0].x < cam.width_px - 0.5 && pixel[0].y >= -0.5 && pixel[0].y < cam.height_px - 0.5;
    }
    truth.lights_in_view += light.in_view && light.lit;
    truth.lights.push_back(light);
  }
  truth.marker_in_view = truth.lights_in_view > 0;
  truth.marker_complete = truth.lights_in_view == static_cast<int>(truth.lights.size());
  return truth;
}

}  // namespace dualeye::sim
