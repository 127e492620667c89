#include "host/files/ros_camera_info.hpp"

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "dualeye/pose.hpp"
#include "host/files/rig_checks.hpp"

namespace dualeye {
namespace {

// camera_info's matrices are 3x3 and 3x4 and its distortion has at most 8 coefficients; a bound on rows and cols
// keeps rows x cols from overflowing before it is compared with the data's length.
constexpr long long kMaxSide = 64;

// A camera_info matrix, {rows, cols, data} with data row-major.
struct RosMatrix {
  long long rows = 0, cols = 0;
  std::vector<double> data;

  double at(int r, int c) const { return data[static_cast<std::size_t>(r * cols + c)]; }
  std::string shape() const { return std::to_string(rows) + "x" + std::to_string(cols); }
};

RosMatrix read_matrix(const YamlField& field) {
  if (!field.present()) field.fail("missing");
  RosMatrix m{field["rows"].integer(), field["cols"].integer(), {}};
  for (const auto& [side, name] : {std::pair{m.rows, "rows"}, std::pair{m.cols, "cols"}})
    if (side < 1 || side > kMaxSide) field[name].fail("expected an integer in [1, " + std::to_string(kMaxSide) + "]");
  const YamlField data = field["data"];
  const std::size_t given = data.sequence_size();
  if (given != static_cast<std::size_t>(m.rows * m.cols))
    data.fail("has " + std::to_string(given) + " values, rows x cols = " + m.shape() + " needs " +
              std::to_string(m.rows * m.cols));
  for (std::size_t i = 0; i < given; ++i) m.data.push_back(data[i].number());
  return m;
}

RosMatrix read_matrix_of_shape(const YamlField& field, int rows, int cols) {
  RosMatrix m = read_matrix(field);
  if (m.rows != rows || m.cols != cols)
    field.fail("expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " + m.shape());
  return m;
}

int read_size(const YamlField& field) {
  const long long size = field.integer();
  if (size < 1 || size > kMaxImageSide)
    field.fail("expected a positive integer up to " + std::to_string(kMaxImageSide));
  return static_cast<int>(size);
}

// The coefficient count of each model ROS's image_geometry hands OpenCV unchanged: plumb_bob is k1 k2 p1 p2 k3,
// rational_polynomial adds k4 k5 k6, both in OpenCV's order.
std::size_t coefficients_of(const YamlField& model) {
  if (model.is_text("plumb_bob")) return 5;
  if (model.is_text("rational_polynomial")) return 8;
  model.fail("unsupported distortion model '" + model.text() + "' (plumb_bob or rational_polynomial)");
}

}  // namespace

// The raw camera: what the tracker projects into. P describes the rectified camera, which the tracker never sees.
CameraIntrinsics read_ros_camera(const YamlField& file) {
  const YamlField K_field = file["camera_matrix"];
  const RosMatrix K = read_matrix_of_shape(K_field, 3, 3);
  CameraIntrinsics camera;
  if (const auto defect = set_pinhole(K.data, camera)) K_field.fail(*defect);
  const std::size_t expected = coefficients_of(file["distortion_model"]);
  const YamlField D_field = file["distortion_coefficients"];
  const RosMatrix D = read_matrix(D_field);
  if ((D.rows != 1 && D.cols != 1) || D.data.size() != expected)
    D_field.fail("distortion_model " + file["distortion_model"].text() + " has " + std::to_string(expected) +
                 " coefficients, got " + D.shape());
  camera.distortion = D.data;
  camera.width_px = read_size(file["image_width"]);
  camera.height_px = read_size(file["image_height"]);
  return camera;
}

namespace {

// rectification_matrix: the rotation from the raw camera frame into the rectified frame (X_rect = R X_cam).
Eigen::Matrix3d read_rectification(const YamlField& file) {
  const YamlField field = file["rectification_matrix"];
  const RosMatrix R_file = read_matrix_of_shape(field, 3, 3);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = R_file.at(r, c);
  if (const auto defect = rotation_defect(R)) field.fail(*defect);
  return R;
}

// projection_matrix P = K' [I | t]: K' the rectified camera, t the camera's position term in metres, in the first
// (left) camera's rectified frame. Returns t = K'^-1 P(:, 3), so that for the right camera of a horizontal pair
// t = (Tx / fx', 0, 0) = (-B, 0, 0).
Eigen::Vector3d read_projection_offset_m(const YamlField& file) {
  const YamlField field = file["projection_matrix"];
  const RosMatrix P = read_matrix_of_shape(field, 3, 4);
  Eigen::Matrix3d K;
  Eigen::Vector3d p4;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) K(r, c) = P.at(r, c);
    p4(r) = P.at(r, 3);
  }
  // A rectified camera's third row is 0 0 1 0: it projects along its own z and sits in the rectified frame's plane.
  if (!(P.at(2, 0) == 0 && P.at(2, 1) == 0 && P.at(2, 2) == 1 && P.at(2, 3) == 0 && K(0, 0) > 0 && K(1, 1) > 0))
    field.fail("not a rectified camera's projection (expected [fx' s cx' Tx; 0 fy' cy' Ty; 0 0 1 0], fx' fy' > 0)");
  return K.inverse() * p4;
}

std::string metres(double m) { return std::to_string(m) + " m"; }

}  // namespace

bool is_ros_camera_info(const YAML::Node& document) {
  return document.IsMap() && (document["camera_matrix"] || document["projection_matrix"]);
}

// The extrinsics, as ROS defines them. Each camera's R rotates its raw frame into the common rectified frame:
//   X_rect_l = R_l X_left,  X_rect_r = R_r X_right.
// The right P projects points given in the left rectified frame: u = (fx' X + cx' Z + Tx) / Z with Tx = -fx' B, so
// the right rectified frame is the left one shifted by t_rect = K'^-1 P(:, 3) = (Tx / fx', 0, 0) = (-B, 0, 0):
//   X_rect_r = X_rect_l + t_rect  =>  X_right = R_r^T (R_l X_left + t_rect),
// that is R_right_left = R_r^T R_l and T_right_left = R_r^T t_rect (metres; x 1000 for mm).
// Worked example: the right camera 0.12 m to the right of the left one, R_l = R_r = I, fx' = 800: ROS writes
// Tx = -96, t_rect = (-0.12, 0, 0), and a point 0.12 m right of the left camera's axis is on the right camera's
// axis (x_right = 0.12 - 0.12 = 0), as it must be; T_right_left = (-120, 0, 0) mm, OpenCV's T for that rig.
StereoRig read_ros_stereo_pair(const YamlField& left, const YamlField& right) {
  StereoRig rig;
  rig.left = read_ros_camera(left);
  rig.right = read_ros_camera(right);
  const Eigen::Matrix3d R_l = read_rectification(left), R_r = read_rectification(right);

  // The first camera's P has no offset (ROS: Tx = Ty = 0 for the left camera); one with an offset is the right
  // camera's file, given first.
  if (const Eigen::Vector3d t_left = read_projection_offset_m(left); t_left.norm() != 0)
    left["projection_matrix"].fail("the first camera's P has an offset (Tx/fx' = " + metres(t_left.x()) +
                                   "): this is a right camera's file; the pair looks swapped "
                                   "(give left.yaml,right.yaml)");
  const Eigen::Vector3d t_rect = read_projection_offset_m(right);
  const YamlField right_P = right["projection_matrix"];
  if (t_rect.x() > 0)
    right_P.fail("Tx > 0 puts the second camera " + metres(t_rect.x()) +
                 " left of the first: the pair looks swapped (give left.yaml,right.yaml)");

  const Eigen::Vector3d T_mm = 1000.0 * (R_r.transpose() * t_rect);
  if (const auto defect = baseline_defect(
          T_mm.norm(), "Tx = -fx' x baseline, with the baseline in metres (ROS camera_info is in metres, REP 103)",
          "ROS camera_info is in metres (REP 103) and this P looks like millimetres (divide Tx by 1000)"))
    right_P.fail(*defect);
  rig.T_right_left.rotation = canonical(Eigen::Quaterniond(R_r.transpose() * R_l));
  rig.T_right_left.translation_mm = T_mm;
  rig.T_H_cam = default_T_H_cam();
  return rig;
}

}  // namespace dualeye
