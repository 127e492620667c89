// The Done-means line of issue 14: a ROS camera_info pair and an OpenCV stereoCalibrate file of the same rig give
// the same poses. The truth is the rig `render` writes (calib.yml); the ROS pair is computed from it independently
// of dualeye's reader (cv::stereoRectify, as the ROS calibrator does, in metres), and `track` runs the sequence
// with each.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "dualeye/files.hpp"
#include "support/ros_pair.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::run_dualeye;
using test::ScratchDir;

struct PoseRow {
  bool detected = false;
  Eigen::Vector3d position_mm;
  Eigen::Quaterniond rotation;
};

// poses.csv's rows, by the columns its header names.
std::vector<PoseRow> read_poses(const std::string& path) {
  std::istringstream text(test::read_text(path));
  std::string line;
  std::getline(text, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<std::size_t>(at - header.begin());
  };
  const std::size_t detected = column("detected"), x = column("x_mm"), qw = column("qw");
  std::vector<PoseRow> rows;
  while (std::getline(text, line)) {
    std::vector<double> values;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) values.push_back(std::atof(cell.c_str()));
    if (values.size() != header.size()) continue;  // what is not a pose row fails the row count below
    rows.push_back({values[detected] != 0, {values[x], values[x + 1], values[x + 2]},
                    Eigen::Quaterniond(values[qw], values[qw + 1], values[qw + 2], values[qw + 3])});
  }
  return rows;
}

TEST(CliRosCalibration, RosPairAndOpenCvFileOfOneRigGiveTheSamePoses) {
  const ScratchDir dir("cli-ros-calibration");
  const std::string seq = dir / "seq";
  const auto render = run_dualeye("render --scenario pool --frames 20 --out '" + seq + "'");
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const StereoRig truth = load_calibration(seq + "/calib.yml");
  const std::string ros_paths = test::write_ros_pair(test::ros_pair_of(truth), dir.path().string());

  const StereoRig ros = load_calibration(ros_paths);
  const double dt_mm = (ros.T_right_left.translation_mm - truth.T_right_left.translation_mm).norm();
  const double dr_rad = rotation_angle_deg(ros.T_right_left.rotation, truth.T_right_left.rotation) * M_PI / 180;
  EXPECT_LT(dt_mm, 1e-6);
  EXPECT_LT(dr_rad, 1e-9);

  std::vector<std::vector<PoseRow>> runs;
  for (const std::string& calib : {seq + "/calib.yml", ros_paths}) {
    const std::string out = dir / ("poses-" + std::to_string(runs.size()) + ".csv");
    const auto track = run_dualeye("track --calib '" + calib + "' --marker '" + seq + "/marker.yml' --left '" + seq +
                                   "/left/%04d.png' --right '" + seq + "/right/%04d.png' --out '" + out + "'");
    ASSERT_EQ(track.exit_code, 0) << track.err;
    runs.push_back(read_poses(out));
  }
  const std::vector<PoseRow>&opencv = runs[0], &from_ros = runs[1];
  ASSERT_EQ(opencv.size(), 20u);
  ASSERT_EQ(from_ros.size(), opencv.size());
  double worst_mm = 0, worst_deg = 0;
  int detected = 0;
  for (std::size_t f = 0; f < opencv.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    EXPECT_EQ(from_ros[f].detected, opencv[f].detected);
    detected += opencv[f].detected;
    worst_mm = std::max(worst_mm, (from_ros[f].position_mm - opencv[f].position_mm).norm());
    worst_deg = std::max(worst_deg, rotation_angle_deg(from_ros[f].rotation, opencv[f].rotation));
  }
  EXPECT_GT(detected, 15) << "the comparison means little unless the marker is found";
  EXPECT_LT(worst_mm, 0.01);
  std::printf("rig: |dT| %.3g mm, dR %.3g rad; poses over %d detected frames: worst %.3g mm, %.3g deg\n", dt_mm,
              dr_rad, detected, worst_mm, worst_deg);
}

}  // namespace
}  // namespace dualeye
