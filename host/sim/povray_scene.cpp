// The corpus' rig and marker, and the POV-Ray scene text of one camera's view of them.
#include "host/sim/povray.hpp"

#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace dualeye::sim {
namespace {

// POV-Ray has no lens model; the principal point is where its image plane puts it (povray.hpp).
CameraIntrinsics pinhole(double f_px) {
  constexpr int kWidth = 720, kHeight = 540;
  return {kWidth, kHeight, f_px, f_px, (kWidth - 1) / 2.0, (kHeight - 1) / 2.0, {}};
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  // + 0.0 writes -0 as 0.
  out << std::setprecision(10) << '<' << v.x() + 0.0 << ", " << v.y() + 0.0 << ", " << v.z() + 0.0 << '>';
  return out.str();
}

// Paint as POV-Ray's linear RGB, each dominating its channel as the hue classes want.
Eigen::Vector3d paint_rgb(const std::string& color) {
  if (color == "red") return {0.80, 0.06, 0.05};
  if (color == "green") return {0.07, 0.55, 0.09};
  if (color == "blue") return {0.05, 0.14, 0.72};
  throw std::invalid_argument("no POV-Ray paint for marker colour '" + color + "'");
}

// Camera `camera` of the rig as a POV-Ray camera in the left camera's frame: its pose there is T_left_cam, and
// the image plane's vectors scale the camera's axes so that POV-Ray's pixel centres fall where the pinhole model
// puts them.
std::string camera_block(const PovCondition& c, const PovSetup& s, const Transform& T_cam_marker, int camera) {
  const Transform T_k_left = camera == 0 ? Transform{} : s.rig.T_right_left;
  const CameraIntrinsics& k = camera == 0 ? s.rig.left : s.rig.right;
  const Transform T_left_k = T_k_left.inverse();
  const Eigen::Matrix3d axes = T_left_k.rotation_matrix();  // columns: camera k's x, y, z in the left frame
  const Eigen::Vector3d location = T_left_k.translation_mm;
  std::ostringstream out;
  out << std::setprecision(10) << "camera {\n  perspective\n  location " << vec(location) << "\n  right "
      << vec(axes.col(0) * (k.width_px / k.fx_px)) << "\n  up " << vec(axes.col(1) * -(k.height_px / k.fy_px))
      << "\n  direction " << vec(axes.col(2)) << '\n';
  if (c.aperture_mm > 0) {
    const double depth_mm = (T_k_left * T_cam_marker).translation_mm.z() + c.focus_offset_mm;
    out << "  aperture " << c.aperture_mm << "\n  blur_samples " << c.blur_samples_min << ", " << c.blur_samples_max
        << "\n  focal_point " << vec(location + depth_mm * axes.col(2)) << "\n  confidence 0.9\n  variance 1/256\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace

PovSetup povray_setup() {
  PovSetup s;
  s.rig.left = pinhole(820);
  s.rig.right = pinhole(821.5);
  // Toe-in about y and a slight offset, as a calibration finds: R is not the identity, T not a pure x shift.
  s.rig.T_right_left.rotation = Eigen::AngleAxisd(0.3 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY());
  s.rig.T_right_left.translation_mm = {-120, 0.3, -0.6};
  s.rig.T_H_cam = default_T_H_cam();
  s.marker.name = "pov-three-sphere";
  s.marker.classes = builtin_hue_classes();
  // The built-ins are listed red, green, blue, so the class index is the sphere's position here. A scalene
  // triangle, green in front of the others, unlike default_marker()'s symmetric one.
  s.marker.spheres = {{"red", 0, 34, {-55, 15, 0}}, {"green", 1, 34, {10, -50, -18}}, {"blue", 2, 34, {50, 25, -6}}};
  return s;
}

std::string povray_scene_text(const PovCondition& c, const PovSetup& s, const Transform& T_cam_marker, int camera) {
  if (camera != 0 && camera != 1) throw std::invalid_argument("povray_scene_text: camera must be 0 or 1");
  std::ostringstream out;
  out << std::setprecision(10) << "// dualeye POV-Ray corpus, condition " << c.name << ", "
      << (camera == 0 ? "left" : "right") << " camera; world = the left camera's OpenCV frame, mm\n"
      << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light rgb 1 max_trace_level 5 }\n"
      << camera_block(c, s, T_cam_marker, camera) << c.lights << c.background;
  if (!c.medium.empty())
    out << "box { <-3000, -3000, 100>, <3000, 3000, 2500> hollow pigment { rgbt 1 } finish { ambient 0 diffuse 0 }\n"
        << "  interior { " << c.medium << " } }\n";
  // In a medium the spheres cast no shadow: at the one or two media samples per ray that keep it affordable, their
  // shadows in the water would show as dark disks beside them, a sampling artefact rather than a streak.
  const char* shadow = c.medium.empty() ? "" : "  no_shadow\n";
  for (const Sphere& sphere : s.marker.spheres)
    out << "sphere { " << vec(T_cam_marker.apply(sphere.center_marker_mm)) << ", " << sphere.diameter_mm / 2 << '\n'
        << shadow << "  pigment { rgb " << vec(paint_rgb(sphere.color)) << " }\n  finish { " << c.finish << " } }\n";
  return out.str();
}

}  // namespace dualeye::sim
