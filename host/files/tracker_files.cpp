// The public loaders of include/dualeye/files.hpp that combine the file readers: a program's three files read as
// `dualeye track` reads them.
#include "dualeye/files.hpp"

#include "host/files/config_file.hpp"

namespace dualeye {

TrackerConfigFile load_tracker_config(const std::string& path) {
  ConfigFile file = load_config(path);
  return {file.tracker, file.T_H_cam};
}

TrackerSetup load_tracker_setup(const std::string& calib_paths, const std::string& marker_path,
                                const std::string& config_path) {
  TrackerSetup setup;
  setup.rig = load_calibration(calib_paths);
  setup.marker = load_marker(marker_path);
  if (!config_path.empty()) {
    TrackerConfigFile file = load_tracker_config(config_path);
    setup.config = file.config;
    if (file.T_H_cam) setup.rig.T_H_cam = *file.T_H_cam;
  }
  return setup;
}

}  // namespace dualeye
