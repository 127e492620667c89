// The config file's keys that live in no engine struct (the preset, the camera mount, the dock command's
// vehicle and driver, the servo command's section), and every key of the file in docs/config.md's order.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "engine/model/config_key.hpp"
#include "host/files/config_file.hpp"

namespace dualeye {

struct FileKeys {
  std::string preset = "defaults";  // the tracker config the file's keys go over
  std::array<double, 3> translation_mm{}, rpy_deg{};  // rig.T_H_cam
};
FileKeys default_file_keys();  // the mount: default_T_H_cam()'s

std::span<const config::Key<FileKeys>> file_keys();
std::span<const config::Key<DockConfig>> dock_keys();  // vehicle, control.driver.*
std::span<const config::Key<ServoConfig>> servo_keys();  // servo.*

// Every key of the file with its default, type, range and meaning.
std::vector<config::KeyRow> all_key_rows();

}  // namespace dualeye
