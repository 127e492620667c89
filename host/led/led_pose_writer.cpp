#include "host/led/led_pose_writer.hpp"

#include <cmath>
#include <vector>

#include "dualeye/camera.hpp"
#include "host/io/number_format.hpp"

namespace dualeye::led {
namespace {

std::string number(double value, int decimals) { return std::isnan(value) ? "nan" : fixed(value, decimals); }

std::vector<Field> fields(const LedPoseRow& row) {
  const LedEstimate& e = row.estimate;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d t = e.identified ? e.T_cam_marker.translation_mm : Eigen::Vector3d::Constant(nan);
  const Eigen::Vector3d& v = e.velocity_mm_s;
  // The project's Euler angles (include/dualeye/camera.hpp), the marker's attitude relative to facing the
  // camera squarely, with the camera on the contract's default mount.
  EulerDeg rpy{nan, nan, nan};
  if (e.identified && e.has_attitude)
    rpy = marker_attitude_rpy_deg(default_T_H_cam().rotation * e.T_cam_marker.rotation);
  return {{"frame", std::to_string(row.frame)},
          {"time_s", fixed(row.time_s, 6)},
          {"identified", e.identified ? "1" : "0"},
          {"lights", std::to_string(e.identified ? e.lights : 0)},
          {"method", row.method, true},
          {"x_mm", number(t.x(), 3)},
          {"y_mm", number(t.y(), 3)},
          {"z_mm", number(t.z(), 3)},
          {"range_mm", number(e.identified ? e.range_mm : nan, 3)},
          {"vx_mm_s", number(v.x(), 3)},
          {"vy_mm_s", number(v.y(), 3)},
          {"vz_mm_s", number(v.z(), 3)},
          {"roll_deg", number(rpy.roll_deg, 4)},
          {"pitch_deg", number(rpy.pitch_deg, 4)},
          {"yaw_deg", number(rpy.yaw_deg, 4)},
          {"reproj_px", number(e.identified ? e.reprojection_px : nan, 4)}};
}

}  // namespace

LedPoseWriter::LedPoseWriter(const std::string& path) : rows_(path, fields(LedPoseRow{})) {}

void LedPoseWriter::write(const LedPoseRow& row) {
  rows_.write_line(rows_.jsonl() ? json_open(fields(row)) + "}" : csv_line(fields(row)));
}

}  // namespace dualeye::led
