// The simulated pool of a docking run: the station (still or moving), the vehicle with its rod, what pushes it,
// and what its cameras see. The loop's ground truth; it knows nothing of the tracker or the controller.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include <opencv2/core.hpp>

#include "dualeye/control.hpp"
#include "dualeye/pose.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/dock/station.hpp"
#include "host/sim/bubbles.hpp"
#include "host/sim/led_renderer.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/vehicle.hpp"

namespace dualeye::dock {

// When the rod went into the hole, by ground truth.
struct DockedAt {
  bool docked = false;
  double time_s = -1, offset_mm = 0;  // when, and the rod's distance from the hole's axis then
};

// DockOutcome::final_error_mm: docked, the rod's offset from the hole's axis as it went in; not docked, the
// distance of the true marker position (`truth`, at the end) from `setpoint`.
double final_error_mm(const DockedAt& docked, const AxisPose& truth, const Setpoint& setpoint);

// What the world renders for the pose estimator: the rig's stereo pair of the sphere marker, or the one LED
// camera's frame of the LED marker (DockScenario::led_scene); never both, as the other would go unused.
enum class Sensor { stereo_pair, led_camera };

// What the cameras see at one frame time, with the truth behind it.
struct WorldFrame {
  sim::StereoFrame images;  // Sensor::stereo_pair; else empty
  cv::Mat led_image;        // Sensor::led_camera: 8-bit BGR of led_scene.camera's size; else empty
  Transform T_W_H;  // the vehicle in the pool frame W (mm)
  AxisPose truth;   // the marker in H (mm, deg)
};

class DockWorld {
 public:
  // The start is drawn from `seed` within the scenario's ranges: the marker's pose in H, the station's heading.
  DockWorld(const DockScenario& scenario, const sim::VehicleProfile& profile, const StationGeometry& station,
            const Eigen::Vector3d& rod_tip_H_mm, std::uint64_t seed, Sensor sensor = Sensor::stereo_pair);

  // The sensor's images at time_s from the vehicle's present pose (noise seeded by seed and frame).
  WorldFrame render(int frame, double time_s);
  // Moves the vehicle through [t0, t0 + dt] under `volts`, sub-stepping so the rod's contact with the station,
  // the pushes and the current are felt every millisecond; notes when the rod goes in.
  void advance(std::span<const double> volts, double t0, double dt);

  Transform T_W_marker(double time_s) const;  // the station's marker in W (mm)
  RodInHole rod(double time_s) const;         // the rod tip against the hole, for the vehicle's present pose
  const sim::Vehicle& vehicle() const { return vehicle_; }
  const DockedAt& docked() const { return docked_; }

 private:
  struct Start {
    AxisPose marker_in_H;  // mm, deg
    double station_yaw_rad = 0;
  };
  DockWorld(const DockScenario& scenario, const sim::VehicleProfile& profile, const StationGeometry& station,
            const Eigen::Vector3d& rod_tip_H_mm, std::uint64_t seed, Sensor sensor, const Start& start);
  static Start draw_start(const DockScenario& scenario, std::uint64_t seed);
  sim::VehicleState initial_vehicle(const Start& start, std::size_t thrusters) const;

  DockScenario scenario_;
  std::uint64_t seed_;
  StationGeometry station_;
  Eigen::Vector3d rod_tip_H_mm_;
  Eigen::Quaterniond R_facing_;
  double station_yaw_rad_ = 0;
  sim::Vehicle vehicle_;
  // One of the two, as `sensor` says: each precomputes its cameras' rays.
  std::optional<sim::StereoRenderer> renderer_;
  std::optional<sim::LedRenderer> led_renderer_;
  sim::BubbleField bubbles_;
  StationContact contact_;
  DockedAt docked_;
};

}  // namespace dualeye::dock
