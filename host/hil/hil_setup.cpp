#include "host/hil/hil_setup.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <span>
#include <system_error>

#include <yaml-cpp/yaml.h>

#include "dualeye/camera.hpp"
#include "engine/model/config_keys.hpp"
#include "host/dock/dock_run.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/hil/rtp_stream.hpp"
#include "host/files/calibration_file.hpp"
#include "dualeye/errors.hpp"
#include "host/files/file_keys.hpp"
#include "host/files/marker_file.hpp"
#include "host/io/output_dir.hpp"

namespace dualeye::hil {
namespace {

// Sets `root`'s dotted key ("docking.servo.x_mm") to the value as the key tables write it ("[600, 0, -67, 0]").
void set_key(YAML::Node root, const std::string& dotted, const std::string& written) {
  YAML::Node node = root;
  std::size_t start = 0;
  for (std::size_t dot = dotted.find('.'); dot != std::string::npos; dot = dotted.find('.', start)) {
    node.reset(node[dotted.substr(start, dot - start)]);
    start = dot + 1;
  }
  node[dotted.substr(start)] = YAML::Load(written);
}

// The keys whose value in `values` differs from the struct's defaults: a config that says only what matters.
template <class Root>
void set_changed_keys(YAML::Node root, std::span<const config::Key<Root>> keys, const Root& values,
                      const Root& defaults) {
  const std::vector<config::KeyRow> now = config::rows(keys, values), before = config::rows(keys, defaults);
  for (std::size_t i = 0; i < now.size(); ++i)
    if (now[i].default_value != before[i].default_value) set_key(root, now[i].name, now[i].default_value);
}

// The rig's camera mount as rig.T_H_cam writes it: the attitude relative to the default forward-looking one.
FileKeys mount_keys(const Transform& T_H_cam) {
  FileKeys keys = default_file_keys();
  const Eigen::Vector3d& t = T_H_cam.translation_mm;
  keys.translation_mm = {t.x(), t.y(), t.z()};
  const EulerDeg rpy = to_rpy_deg(T_H_cam.rotation * default_T_H_cam().rotation.inverse());
  // Rounded to a nanodegree: the quaternion's round-off would otherwise write a mount that only looks changed.
  const auto clean = [](double deg) { return std::round(deg * 1e9) / 1e9 + 0.0; };
  keys.rpy_deg = {clean(rpy.roll_deg), clean(rpy.pitch_deg), clean(rpy.yaw_deg)};
  return keys;
}

// Writes through `write(path)` beside the target, then renames it into place.
void publish(const std::filesystem::path& dir, const std::string& name,
             const std::function<void(const std::string&)>& write) {
  const std::filesystem::path target = dir / name, partial = dir / (".partial-" + name);
  write(partial.string());
  std::error_code error;
  std::filesystem::rename(partial, target, error);
  if (error) throw InputError(target.string() + ": cannot write: " + error.message());
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw InputError(path + ": cannot write");
}

}  // namespace

std::string hil_config_text(const dock::DockScenario& scenario, std::uint64_t seed, const HilPorts& ports,
                            const std::string& driver_path) {
  YAML::Node root;
  const dock::DockSettings defaults;
  root["vehicle"] = dock::dock_vehicle(scenario, defaults).name;
  root["control"]["law"] = scenario.law.empty() ? ControlParams{}.law : scenario.law;
  if (ports.command > 0) {
    root["control"]["driver"]["path"] = driver_path;
    root["control"]["driver"]["params"] = "endpoint=127.0.0.1:" + std::to_string(ports.command);
  }
  set_changed_keys(root, config::docking_keys(), dock::dock_docking_params(scenario, defaults), defaults.docking);
  // As dock_tracker makes the dock run's tracker: the defaults, seeded by the run's seed.
  const TrackerConfig default_tracker;
  TrackerConfig tracker = default_tracker;
  tracker.ga.seed = static_cast<unsigned>(seed);
  set_changed_keys(root, config::tracker_keys(), tracker, default_tracker);
  set_changed_keys(root, file_keys(), mount_keys(scenario.scene.rig.T_H_cam), default_file_keys());
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out << root;
  return std::string("# dualeye hil --setup: scenario ") + scenario.name + ", seed " + std::to_string(seed) + "\n" +
         out.c_str() + "\n";
}

void write_hil_setup(const std::filesystem::path& dir, const dock::DockScenario& scenario, std::uint64_t seed,
                     const HilPorts& ports, const std::string& driver_path) {
  make_output_dir(dir);
  const StereoRig& rig = scenario.scene.rig;
  publish(dir, "calib.yml", [&](const std::string& path) { save_calibration(rig, path); });
  publish(dir, "marker.yml", [&](const std::string& path) { save_marker(scenario.scene.marker, path); });
  publish(dir, "config.yml",
          [&](const std::string& path) { write_text(path, hil_config_text(scenario, seed, ports, driver_path)); });
  const auto pipeline = [&](int port, const CameraIntrinsics& camera, const char* name) {
    if (port > 0)
      publish(dir, name, [&](const std::string& path) {
        write_text(path, rtp_receiver_pipeline(port, camera.width_px, camera.height_px) + "\n");
      });
  };
  pipeline(ports.left, rig.left, "left.pipeline");
  pipeline(ports.right, rig.right, "right.pipeline");
}

}  // namespace dualeye::hil
