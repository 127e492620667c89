#include "host/sim/glare.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/calib3d.hpp>

namespace dualeye::sim {
namespace {

// A highlight of this radius (in disk radii) covers 30 % of the disk with its fringe; its blown-out core (grey
// within 10 %, v > 0.85) 13 %.
constexpr double kHighlightRadius = 0.55;
// Inside this share of its radius a glare patch is fully lit; outside it fades smoothly to nothing at the edge.
constexpr double kCoreShare = 0.5;

cv::Mat camera_matrix(const CameraIntrinsics& cam) {
  return (cv::Mat_<double>(3, 3) << cam.fx_px, 0, cam.cx_px, 0, cam.fy_px, cam.cy_px, 0, 0, 1);
}

cv::Point2d project(const CameraIntrinsics& cam, const Eigen::Vector3d& p) {
  std::vector<cv::Point2d> pixel;
  cv::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                    camera_matrix(cam), cv::Mat(cam.distortion), pixel);
  return pixel[0];
}

struct Patch {
  cv::Point2d centre;
  double radius_px, elongation = 1, angle_rad = 0;
  double gain = 1;  // added light at the core, in full-scale grey levels
};

// A disk a patch may not leave: a reflection on a sphere stays on it.
struct Clip {
  cv::Point2d centre;
  double radius_px = 0;
};

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Glare is light added on top of the scene, so it saturates towards white whatever the colour below it.
void add_patch(cv::Mat& image, const Patch& p, const Clip* clip = nullptr) {
  const double reach = p.radius_px * p.elongation, c = std::cos(p.angle_rad), s = std::sin(p.angle_rad);
  const int x0 = std::max(0, static_cast<int>(std::floor(p.centre.x - reach)));
  const int x1 = std::min(image.cols - 1, static_cast<int>(std::ceil(p.centre.x + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(p.centre.y - reach)));
  const int y1 = std::min(image.rows - 1, static_cast<int>(std::ceil(p.centre.y + reach)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = x - p.centre.x, dy = y - p.centre.y;
      const double along = (c * dx + s * dy) / p.elongation, across = -s * dx + c * dy;
      double alpha = 1 - smoothstep(kCoreShare, 1, std::hypot(along, across) / p.radius_px);
      // Coverage of the clip disk's edge pixel, so the reflection ends at the sphere's outline without a jag.
      if (clip) {
        const double inside_px = clip->radius_px + 0.5 - std::hypot(x - clip->centre.x, y - clip->centre.y);
        alpha *= std::clamp(inside_px, 0.0, 1.0);
      }
      if (alpha <= 0) continue;
      cv::Vec3b& px = image.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(px[k] + 255 * p.gain * alpha);
    }
}

// The lamp's mirror image on a sphere sits where the surface normal halves the angle between lamp and camera.
void add_highlight(cv::Mat& image, const CameraIntrinsics& cam, const Eigen::Vector3d& centre_mm, double radius_mm,
                   const Eigen::Vector3d& lamp_mm) {
  if (centre_mm.z() <= radius_mm) return;  // behind the camera or around it
  const Eigen::Vector3d normal = ((lamp_mm - centre_mm).normalized() - centre_mm.normalized()).normalized();
  const Clip disk{project(cam, centre_mm), cam.fx_px * radius_mm / centre_mm.z()};
  add_patch(image, {project(cam, centre_mm + radius_mm * normal), kHighlightRadius * disk.radius_px}, &disk);
}

}  // namespace

GlareField::GlareField(int spots, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  for (std::vector<Spot>& camera : spots_)
    for (int i = 0; i < spots; ++i) {
      Spot spot;
      spot.u0 = unit(rng), spot.v0 = unit(rng);
      // Glints on drifting particles move a few pixels a second; the ports' reflections swing with the vehicle.
      spot.du_px_s = 20 * (2 * unit(rng) - 1), spot.dv_px_s = 20 * (2 * unit(rng) - 1);
      spot.radius_px = 5 + 25 * unit(rng);
      // Two in five are streaks (light smeared along a scratch or a ripple of the port), 2.5-5 times as long.
      spot.elongation = unit(rng) < 0.4 ? 2.5 + 2.5 * unit(rng) : 1.0;
      spot.angle_rad = std::numbers::pi * unit(rng);
      spot.twinkle_hz = 0.5 + 1.5 * unit(rng), spot.phase = 2 * std::numbers::pi * unit(rng);
      camera.push_back(spot);
    }
}

void GlareField::draw(const Scene& scene, const Transform& T_cam_marker, double time_s, StereoFrame& frame,
                      const std::vector<int>& hidden) const {
  const Transform& T_right_left = scene.rig.T_right_left;
  const Transform T_views[2] = {T_cam_marker, T_right_left * T_cam_marker};
  const Eigen::Vector3d lamps_mm[2] = {scene.lighting.lamp_cam_mm, T_right_left.apply(scene.lighting.lamp_cam_mm)};
  const CameraIntrinsics* cams[2] = {&scene.rig.left, &scene.rig.right};
  cv::Mat* images[2] = {&frame.left, &frame.right};
  for (int camera = 0; camera < 2; ++camera) {
    cv::Mat& image = *images[camera];
    const auto& spheres = scene.marker.spheres;
    for (int i = 0; i < static_cast<int>(spheres.size()); ++i) {
      if (std::find(hidden.begin(), hidden.end(), i) != hidden.end()) continue;
      add_highlight(image, *cams[camera], T_views[camera].apply(spheres[i].center_marker_mm),
                    spheres[i].diameter_mm / 2, lamps_mm[camera]);
    }
    for (const Spot& spot : spots_[camera]) {
      // Drifting out of one side brings a glint back in at the other.
      const double x = spot.u0 * image.cols + spot.du_px_s * time_s, y = spot.v0 * image.rows + spot.dv_px_s * time_s;
      const cv::Point2d centre(x - image.cols * std::floor(x / image.cols),
                               y - image.rows * std::floor(y / image.rows));
      const double gain = 0.85 + 0.15 * std::sin(2 * std::numbers::pi * spot.twinkle_hz * time_s + spot.phase);
      add_patch(image, {centre, spot.radius_px, spot.elongation, spot.angle_rad, gain});
    }
  }
}

}  // namespace dualeye::sim
