// ROS camera_info pairs (host/files/ros_camera_info, through load_calibration): the rig read back is the rig the
// pair was computed from (by cv::stereoRectify, as the ROS calibrator computes it), the sign of the baseline is
// the one a hand-worked pair gives, and every bad pair is one UsageError naming the file and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dualeye/errors.hpp"
#include "dualeye/files.hpp"
#include "host/sim/scene.hpp"
#include "support/expect_error.hpp"
#include "support/ros_pair.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::error_of;
using test::ScratchDir;
using test::write_text;

// A rig stereoRectify has to work for: the right camera 120 mm to the right, 3 mm up, 2 mm back, turned 5 degrees
// about y and 2 about x, each camera with its own intrinsics and distortion.
StereoRig truth_rig(std::vector<double> right_distortion = {-0.11, 0.05, 0.0005, -0.0003, 0.001}) {
  StereoRig rig;
  rig.left = {640, 480, 700, 703, 319.5, 239.5, {-0.12, 0.05, 0.0005, -0.0003, 0}};
  rig.right = {640, 480, 702, 701, 321, 238.5, std::move(right_distortion)};
  rig.T_right_left.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(5 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                                 Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d::UnitX()));
  rig.T_right_left.translation_mm = {-120, 3, -2};
  return rig;
}

void expect_same_rig(const StereoRig& loaded, const StereoRig& truth) {
  for (const auto& [got, want] : {std::pair{&loaded.left, &truth.left}, std::pair{&loaded.right, &truth.right}}) {
    EXPECT_EQ(got->fx_px, want->fx_px);
    EXPECT_EQ(got->fy_px, want->fy_px);
    EXPECT_EQ(got->cx_px, want->cx_px);
    EXPECT_EQ(got->cy_px, want->cy_px);
    EXPECT_EQ(got->width_px, want->width_px);
    EXPECT_EQ(got->height_px, want->height_px);
    EXPECT_EQ(got->distortion, want->distortion) << "the raw camera's K and D, not the rectified P";
  }
  const double dt_mm = (loaded.T_right_left.translation_mm - truth.T_right_left.translation_mm).norm();
  const double dr_rad = rotation_angle_deg(loaded.T_right_left.rotation, truth.T_right_left.rotation) * M_PI / 180;
  EXPECT_LT(dt_mm, 1e-6) << loaded.T_right_left.translation_mm.transpose();
  EXPECT_LT(dr_rad, 1e-9);
}

class RosCameraInfo : public ::testing::Test {
 protected:
  std::string write_pair(const test::RosPairText& pair) { return test::write_ros_pair(pair, dir_.path().string()); }
  std::string write(const std::string& name, const std::string& text) {
    write_text(dir_ / name, text);
    return dir_ / name;
  }
  ScratchDir dir_{"ros-camera-info"};
};

TEST_F(RosCameraInfo, RigFromThePairIsTheRigItWasRectifiedFrom) {
  const StereoRig truth = truth_rig();
  expect_same_rig(load_calibration(write_pair(test::ros_pair_of(truth))), truth);
}

// tests/data/ros: the pool scenario's rig as camera_calibration writes it, 5 decimals, so the extrinsics come back
// to within what 5 decimals of R and P hold (1e-5 of a 150 mm baseline, 1e-5 rad).
TEST_F(RosCameraInfo, ExamplePairInTestDataIsThePoolRig) {
  const std::string data = (test::tests_dir() / "data" / "ros").string();
  const StereoRig rig = load_calibration(data + "/left.yaml," + data + "/right.yaml");
  const StereoRig pool = sim::default_scene().rig;
  EXPECT_EQ(rig.left.fx_px, pool.left.fx_px);
  EXPECT_EQ(rig.right.cy_px, pool.right.cy_px);
  EXPECT_EQ(rig.right.distortion, pool.right.distortion);
  EXPECT_EQ(rig.left.width_px, 640);
  EXPECT_LT((rig.T_right_left.translation_mm - pool.T_right_left.translation_mm).norm(), 5e-3)
      << rig.T_right_left.translation_mm.transpose();
  EXPECT_LT(rotation_angle_deg(rig.T_right_left.rotation, pool.T_right_left.rotation) * M_PI / 180, 2e-5);
}

TEST_F(RosCameraInfo, RationalPolynomialKeepsItsEightCoefficients) {
  const StereoRig truth = truth_rig({-0.11, 0.05, 0.0005, -0.0003, 0.001, 0.01, -0.002, 0.0004});
  const test::RosPairText pair = test::ros_pair_of(truth);
  ASSERT_NE(pair.right.find("distortion_model: rational_polynomial"), std::string::npos);
  expect_same_rig(load_calibration(write_pair(pair)), truth);
}

// The sign, worked by hand rather than by stereoRectify: parallel cameras, the right one 0.12 m to the right,
// fx' = 800, so ROS's Tx = -fx' B = -96 and a point 120 mm right of the left camera's axis is on the right one's.
std::string hand_pair_file(const std::string& name, double Tx, int width = 640) {
  return "image_width: " + std::to_string(width) + "\nimage_height: 480\ncamera_name: " + name +
         "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [800, 0, 320, 0, 800, 240, 0, 0, 1]\n"
         "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n"
         "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
         "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [800, 0, 320, " + std::to_string(Tx) +
         ", 0, 800, 240, 0, 0, 0, 1, 0]\n";
}

TEST_F(RosCameraInfo, BaselineSignAndMetresAsWorkedByHand) {
  const StereoRig rig = load_calibration(write("left.yaml", hand_pair_file("left", 0)) + "," +
                                         write("right.yaml", hand_pair_file("right", -96, 1280)));
  EXPECT_EQ(rig.T_right_left.translation_mm, Eigen::Vector3d(-120, 0, 0));
  EXPECT_EQ(rig.T_right_left.rotation.w(), 1);
  const Eigen::Vector3d on_right_axis = rig.T_right_left.apply(Eigen::Vector3d(120, 0, 1000));
  EXPECT_NEAR(on_right_axis.x(), 0, 1e-12);
  EXPECT_EQ(rig.left.width_px, 640);
  EXPECT_EQ(rig.right.width_px, 1280) << "each camera keeps its own image size";
}

TEST_F(RosCameraInfo, FormatIsTheContentNotTheName) {
  // ROS files named like OpenCV's, and an OpenCV file named like ROS's, each read as what it holds.
  const StereoRig ros = load_calibration(write("a.yml", hand_pair_file("left", 0)) + "," +
                                         write("b.xml.txt", hand_pair_file("right", -96)));
  EXPECT_EQ(ros.T_right_left.translation_mm.x(), -120);
  const std::string K = "!!opencv-matrix {rows: 3, cols: 3, dt: d, data: [700, 0, 320, 0, 700, 240, 0, 0, 1]}\n";
  const std::string opencv = "M1: " + K + "D1: [0, 0, 0, 0, 0]\nM2: " + K + "D2: [0, 0, 0, 0, 0]\n" +
                             "R: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n" +
                             "T: [-150, 0, 0]\n";
  EXPECT_EQ(load_calibration(write("left.yaml", opencv)).T_right_left.translation_mm.x(), -150);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// Each bad pair: its one message, naming the file and the key.
TEST_F(RosCameraInfo, EveryBadPairIsOneLineNamingFileAndKey) {
  const std::string left = hand_pair_file("left", 0), right = hand_pair_file("right", -96);
  const auto message = [&](const std::string& l, const std::string& r, const std::string& order = "lr") {
    const std::string lp = write("l.yaml", l), rp = write("r.yaml", r);
    return error_of<UsageError>([&] { load_calibration(order == "lr" ? lp + "," + rp : rp + "," + lp); });
  };
  struct Row {
    std::string name, left, right, order, expected;
  };
  const std::string K = "[800, 0, 320, 0, 800, 240, 0, 0, 1]", I = "[1, 0, 0, 0, 1, 0, 0, 0, 1]";
  const std::vector<Row> rows = {
      {"swapped", left, right, "rl",
       "r.yaml: projection_matrix: the first camera's P has an offset (Tx/fx' = -0.120000 m)"},
      {"right Tx > 0", left, replaced(right, "-96", "96"), "lr",
       "r.yaml: projection_matrix: Tx > 0 puts the second camera 0.120000 m left of the first: the pair looks "
       "swapped"},
      {"P in millimetres", left, replaced(right, "-96", "-96000"), "lr",
       "r.yaml: projection_matrix: baseline 120000 mm is over 5000 mm: ROS camera_info is in metres (REP 103) and "
       "this P looks like millimetres (divide Tx by 1000)"},
      {"baseline 0", left, replaced(right, "-96", "0"), "lr",
       "r.yaml: projection_matrix: baseline 0 mm is under 1 mm"},
      {"unknown model", replaced(left, "plumb_bob", "equidistant"), right, "lr",
       "l.yaml: distortion_model: unsupported distortion model 'equidistant' (plumb_bob or rational_polynomial)"},
      {"model without its coefficients", left, replaced(right, "plumb_bob", "rational_polynomial"), "lr",
       "r.yaml: distortion_coefficients: distortion_model rational_polynomial has 8 coefficients, got 1x5"},
      {"data shorter than rows x cols", replaced(left, K, "[800, 0, 320, 0, 800, 240, 0, 0]"), right, "lr",
       "l.yaml: camera_matrix.data: has 8 values, rows x cols = 3x3 needs 9"},
      {"missing key", left, replaced(right, "rectification_matrix:", "rectification:"), "lr",
       "r.yaml: rectification_matrix: missing"},
      {"missing model", replaced(left, "distortion_model: plumb_bob\n", ""), right, "lr",
       "l.yaml: distortion_model: missing"},
      {"non-finite", left, replaced(right, "[0, 0, 0, 0, 0]", "[0, .nan, 0, 0, 0]"), "lr",
       "r.yaml: distortion_coefficients.data[1]: non-finite value"},
      {"not a rotation", replaced(left, I, "[1, 0, 0, 0, 1, 0, 0, 0, -1]"), right, "lr",
       "l.yaml: rectification_matrix: not a rotation matrix"},
      {"4x3 P", left, replaced(right, "rows: 3\n  cols: 4", "rows: 4\n  cols: 3"), "lr",
       "r.yaml: projection_matrix: expected 3x4, got 4x3"},
      {"no image size", replaced(left, "image_width: 640\n", ""), right, "lr", "l.yaml: image_width: missing"},
  };
  for (const Row& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_CONTAINS(message(row.left, row.right, row.order), row.expected);
  }
}

TEST_F(RosCameraInfo, OneRosFileOrAMixIsNamedAsSuch) {
  const std::string ros = write("left.yaml", hand_pair_file("left", 0));
  const std::string opencv = write("calib.yml", "M1: [700, 0, 320, 0, 700, 240, 0, 0, 1]\n");
  for (const std::string& paths : {ros, ros + "," + opencv, ros + "," + ros + "," + ros})
    EXPECT_CONTAINS(error_of<UsageError>([&] { load_calibration(paths); }),
                    paths + ": a ROS camera_info file describes one camera: give the left and the right camera's "
                            "files as left.yaml,right.yaml");
}

}  // namespace
}  // namespace dualeye
