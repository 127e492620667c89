#include "host/files/config_file.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "dualeye/camera.hpp"
#include "engine/model/config_keys.hpp"
#include "host/files/config_reader.hpp"
#include "dualeye/errors.hpp"
#include "host/files/file_keys.hpp"

namespace dualeye {
namespace {

const config::Key<FileKeys>& preset_key() {
  const auto keys = file_keys();
  return *std::find_if(keys.begin(), keys.end(), [](const auto& k) { return k.name == "preset"; });
}

// rpy_deg is the camera's attitude relative to the contract's default forward-looking mount (Z-Y-X in H), so
// that the contract's example `rpy_deg: [0, 0, 0]` is the default rather than a camera looking straight down.
Transform camera_mount(const FileKeys& keys) {
  Transform T_H_cam = default_T_H_cam();
  const auto& t = keys.translation_mm;
  const auto& rpy = keys.rpy_deg;
  T_H_cam.translation_mm = {t[0], t[1], t[2]};
  const Eigen::Quaterniond mount = from_rpy_deg({.roll_deg = rpy[0], .pitch_deg = rpy[1], .yaw_deg = rpy[2]});
  T_H_cam.rotation = canonical(mount * T_H_cam.rotation);
  return T_H_cam;
}

void validate_all(const ConfigFile& config, const FileKeys& keys) {
  validate(config.tracker);
  validate(config.dock.control);
  validate(config.dock.docking);
  config::check_all(dock_keys(), config.dock);
  config::check_all(servo_keys(), config.servo);
  led::validate(config.led);
  config::check_all(file_keys(), keys);
}

}  // namespace

ConfigFile load_config(const std::string& path) {
  static const TrackerConfig defaults;
  return load_config(path, defaults);
}

ConfigFile load_config(const std::string& path, const TrackerConfig& start) {
  const YamlField root = YamlField::load_file(path);
  ConfigFile config;
  FileKeys keys = default_file_keys();
  config.tracker = start;
  try {
    // The preset before the other keys, so that those override it wherever they stand in the file.
    if (root["preset"].present()) {
      read_value(preset_key(), keys, root["preset"]);
      config::check(preset_key(), keys);
      config.tracker = keys.preset == "papers" ? papers_tracker_config() : TrackerConfig{};
    }
    std::vector<KeyBinding> bindings;
    bind(bindings, file_keys(), keys);
    bind(bindings, config::tracker_keys(), config.tracker);
    bind(bindings, dock_keys(), config.dock);
    bind(bindings, config::control_keys(), config.dock.control);
    bind(bindings, config::docking_keys(), config.dock.docking);
    bind(bindings, servo_keys(), config.servo);
    bind(bindings, led::led_keys(), config.led);
    read_keys(root, bindings);
    validate_all(config, keys);
  } catch (const std::invalid_argument& e) {
    throw UsageError(path + ": " + e.what());
  }
  config.dock.law_given = root["control"]["law"].present();
  if (root["rig"]["T_H_cam"].present()) config.T_H_cam = camera_mount(keys);
  return config;
}

}  // namespace dualeye
