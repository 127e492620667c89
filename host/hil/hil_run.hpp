// `dualeye hil`'s vehicle: the docking simulator run in real time as if it were the ROV. Thruster commands come
// in over UDP (command_socket.hpp), both cameras' frames go out as RTP streams (rtp_stream.hpp), one frame per
// 1/fps on the steady clock, so that `dualeye servo` runs against it with nothing simulated inside servo.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "dualeye/control.hpp"
#include "dualeye/docking.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/dock/dock_world.hpp"
#include "host/dock/station.hpp"
#include "host/hil/command_socket.hpp"
#include "host/hil/rtp_stream.hpp"
#include "host/sim/vehicle.hpp"

namespace dualeye::hil {

struct HilOptions {
  std::string host = "127.0.0.1";  // where the streams go
  int left_port = 0, right_port = 0, command_port = 0;
  double duration_s = 0;  // > 0: instead of the scenario's, counted from the first command
  double quiet_s = 2;     // the run ends this long after the last command (the driver's side has stopped)
  double connect_s = 30;  // InputError when no command came within this long of the start
};

// One row of truth.csv: a frame sent after the first command.
struct HilFrame {
  int frame = 0;
  double time_s = 0;           // scenario time of the frame: frame / fps, 0 at the first command
  AxisPose truth;              // the marker in H at time_s (mm, deg)
  Transform T_W_H;             // the vehicle in the pool frame at time_s (mm)
  std::vector<double> volts;   // the command held at time_s, which moves the vehicle from time_s to the next frame
  dock::RodInHole rod;         // at time_s
  bool late = false;           // render, send and advance took longer than the frame period
  double work_ms = 0;          // that time, commands read included
  double render_ms = 0, send_ms = 0, advance_ms = 0;  // its parts
};

struct HilOutcome {
  std::string scenario;
  std::uint64_t seed = 0;
  bool docked = false;          // ground truth, as DockOutcome
  double time_to_dock_s = -1;   // scenario time; -1 when it never docked
  double final_error_mm = 0;    // as DockOutcome, against the docking strategy's servo setpoint when not docked
  int frames = 0, late_frames = 0;  // after the first command
  long commands_received = 0, commands_rejected = 0;
  double duration_s = 0;        // scenario time run after the first command
  std::string ended;            // "duration", "quiet", "signal"
  double work_ms_median = 0, work_ms_p95 = 0, work_ms_max = 0;  // per frame: render + send + advance
  std::vector<ThrusterSpec> thrusters;
  std::vector<HilFrame> rows;
};

class HilVehicle {
 public:
  // The world as `dualeye dock` builds it for this scenario and seed (vehicle profile, station, start pose, noise,
  // bubbles); binds the command port and opens both streams, so that a driver may send from now on. Throws
  // InputError when the port cannot be bound or a stream pipeline does not open.
  HilVehicle(const dock::DockScenario& scenario, std::uint64_t seed, const HilOptions& options);

  // Runs until the duration is over, the commands stop for quiet_s, or `stop` is set (a signal). Throws
  // InputError when nothing connected within connect_s.
  HilOutcome run(const std::atomic<bool>& stop);

 private:
  void send(const sim::StereoFrame& images);
  HilFrame step(int frame, double dt, const std::vector<double>& volts);

  dock::DockScenario scenario_;
  std::uint64_t seed_;
  HilOptions options_;
  sim::VehicleProfile profile_;
  DockingParams docking_;
  dock::StationGeometry station_;
  dock::DockWorld world_;
  CommandSocket commands_;
  RtpStream left_, right_;
};

}  // namespace dualeye::hil
