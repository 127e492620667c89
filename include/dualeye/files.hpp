// Reading what a user hands the tracker: the stereo calibration, the marker and the tracker config. The
// `dualeye` binary runs this same code, so a program gets the same checks and the same messages: a bad file
// throws UsageError (include/dualeye/errors.hpp) naming the file and the key, e.g.
// "marker.yml: spheres[1].diameter_mm: must be > 0". docs/interface.md gives the formats.
#pragma once

#include <optional>
#include <string>

#include "dualeye/camera.hpp"
#include "dualeye/config.hpp"
#include "dualeye/errors.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

// A stereo calibration: one OpenCV FileStorage file (YAML, XML or JSON: M1 D1 M2 D2 R T, T in mm), two joined by
// a comma (intrinsics.yml,extrinsics.yml), or a pair of ROS camera_info files (left.yaml,right.yaml, told apart by
// their camera_matrix/projection_matrix keys; in metres, converted to mm; the baseline from the right camera's
// P). A baseline outside [1, 5000] mm is a UsageError (a calibration in another unit). docs/calibration.md has
// both formats. Image sizes are 0 when the file has none: check_image_size fills them.
// T_H_cam is default_T_H_cam(); a config file's rig.T_H_cam replaces it (load_tracker_setup).
StereoRig load_calibration(const std::string& paths);

// Sets the rig's image size from the frames when the calibration gave none; UsageError naming `calib_paths`
// when the calibration's size differs from the frames'.
void check_image_size(StereoRig& rig, const std::string& calib_paths, int width_px, int height_px);

// The marker YAML: name, spheres (color, diameter_mm, center_mm), optional colors (hue classes). The built-in
// red, green and blue classes are present unless the file's `colors` redefines them.
Marker load_marker(const std::string& path);

// The tracker config YAML over the defaults (every key optional, an unknown key an error; docs/config.md lists
// them). The file's dock, control and servo sections are checked as the binary checks them, and not returned.
struct TrackerConfigFile {
  TrackerConfig config;
  std::optional<Transform> T_H_cam;  // the file's rig.T_H_cam (camera frame into the vehicle frame H, mm), if any
};
TrackerConfigFile load_tracker_config(const std::string& path);

// The three files at once, ready for Tracker(setup.rig, setup.marker, setup.config): the config's rig.T_H_cam
// applied to the rig. `config_path` empty: the default config.
struct TrackerSetup {
  StereoRig rig;
  Marker marker;
  TrackerConfig config;
};
TrackerSetup load_tracker_setup(const std::string& calib_paths, const std::string& marker_path,
                                const std::string& config_path = "");

}  // namespace dualeye
