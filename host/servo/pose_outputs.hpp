// Where `dualeye servo` streams each frame's pose besides run.csv: MAVLink v2 to the autopilot (ArduSub's
// external navigation: docs/servo.md) and JSON lines to a UDP endpoint or stdout (PlotJuggler, scripts).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "dualeye/tracker.hpp"
#include "host/dock/dock_run.hpp"
#include "host/files/config_file.hpp"

namespace dualeye::servo {

struct PoseTargets {
  std::string mavlink;  // host:port, "" none
  std::string json;     // host:port, "-" for stdout, "" none
  // Named in an unusable endpoint's error: "cfg.yml: servo.mavlink.endpoint" or "--mavlink".
  std::string mavlink_source, json_source;
};

// The targets: the command line's where given (`cli_*` non-empty), else the config's.
PoseTargets pose_targets(const ServoConfig& config, const std::string& config_file, const std::string& cli_mavlink,
                         const std::string& cli_json);

class PoseOutputs {
 public:
  // Throws UsageError naming the key or option for an endpoint that does not parse or resolve.
  PoseOutputs(const PoseTargets& targets, const ServoConfig& ids, const Eigen::Quaterniond& R_H_marker_facing,
              const Eigen::Quaterniond& R_H_cam);
  ~PoseOutputs();
  // One row: MAVLink gets every row (heartbeats go on while nothing is detected), JSON a line per tracked pair.
  // capture_s: the pair's capture time on the steady clock (MAVLink's time since boot), s. Never throws for a
  // peer that is not listening.
  void send(const dock::DockFrame& row, const TrackResult* result, double capture_s);
  bool uses_stdout() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dualeye::servo
