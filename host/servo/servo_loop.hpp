// `dualeye servo`'s loop on the vehicle: live stereo pairs in, the tracker (the deadline sets its generations),
// the docking strategy and the controller, commands out to the thruster driver, failing safe. Every fault puts
// every thruster at neutral in the tick it is found: before the first valid pose, no fresh pair for
// servo.watchdog_ms, a tracker, controller or driver error, a non-finite command, the source's end or failure, a
// stop request (SIGINT, SIGTERM).
#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dualeye/tracker.hpp"
#include "host/dock/dock_run.hpp"
#include "host/files/config_file.hpp"
#include "host/live/live_stereo.hpp"
#include "host/servo/replay_plan.hpp"

namespace dualeye::servo {

struct ServoSettings {
  dock::DockSettings dock;  // tracker, control, docking, vehicle ("": papers-rov), driver, config file, seed
  std::string calib_file;   // named when the frames' size differs from the calibration's
  ServoConfig servo;
  bool dry_run = false;     // no driver even when one is configured: the commands are only logged
  // The longest wait for the first pair; a source that delivers nothing by then is an input error.
  std::chrono::milliseconds first_pair_timeout{10000};
};

struct ServoOutcome {
  long ticks = 0;  // rows: pairs tracked and watchdog ticks
  long pairs = 0;
  live::LiveCounters counters;
  std::vector<double> latency_ms;  // per pair: the later camera's grab to the command sent
  long overruns = 0;               // pairs whose processing ran past the frame period
  double frame_period_s = 0;
  std::map<std::string, double> state_s;  // time in each docking state, by run.csv's name, s
  std::string end;                         // why the loop stopped ("source ended", "SIGTERM", ...)
  std::vector<std::string> faults;         // each fault, in order, with its time
  double wall_s = 0;
  // The source's failure (a device that vanished, an undecodable frame), rethrown by the caller after the
  // logs are written; the thrusters are at neutral by then.
  std::exception_ptr error;
};

// One row as it happens. pair and result are null on a watchdog tick.
using ServoSink =
    std::function<void(const dock::DockFrame& row, const live::LivePair* pair, const TrackResult* result)>;

class ServoLoop {
 public:
  // Throws UsageError for an unusable setting, naming the key (a plug-in that does not load, a config the
  // tracker refuses). The tracker itself starts on the first pair, when the image size is known (a calibration
  // may not give it).
  ServoLoop(const StereoRig& rig, const Marker& marker, const ServoSettings& settings, dock::DockParts parts = {});
  ~ServoLoop();
  const std::vector<ThrusterSpec>& thrusters() const;
  const std::string& controller_name() const;
  const std::string& vehicle_name() const;  // the profile the controller allocates to (papers-rov by default)
  // Neutral to the driver now (the caller stops before run(), e.g. a source that does not open).
  void send_neutral();

  // Runs until the source ends or fails, or `stop` holds a signal number (it is named as the end). `plan`: the
  // recorded rows of a replay (where the watchdog fired, the generations of each pair), else null.
  ServoOutcome run(live::LiveStereo& source, const ServoSink& sink, const std::atomic<int>& stop,
                   const std::vector<PlannedRow>* plan = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dualeye::servo
