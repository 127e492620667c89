// The parts of a DockRun made from the scenario and the user's settings. Each throws UsageError, one line
// naming the key or option, when a setting is unusable (dock_run.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dualeye/control.hpp"
#include "dualeye/docking.hpp"
#include "dualeye/tracker.hpp"
#include "host/dock/dock_run.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/dock/station.hpp"
#include "host/files/config_file.hpp"
#include "host/sim/vehicle.hpp"

namespace dualeye::dock {

// What a dock run takes from its caller (`dualeye dock`'s options, the Python module's run_dock arguments);
// an empty text keeps the config's or else the scenario's choice.
struct DockChoices {
  std::string config;   // config YAML: tracker keys plus control, docking, vehicle ("": the defaults)
  std::string backend;  // the tracker's fitness backend
  std::string vehicle;  // vehicle profile
  std::string law;      // control law
  std::uint64_t seed = 1;
  double duration_s = 0;  // > 0: the longest run, s
  std::string estimator;  // pose estimator: stereo | led-paper | led-pnp
};
// The settings the choices make (apply_config_file's UsageError for an unusable config).
DockSettings dock_settings(const DockChoices& choices);

// The tracker, control, docking, vehicle and driver keys of the config file at `path` (load_config's
// UsageError when it is unusable), over the settings' defaults; returns the whole file (its servo keys).
ConfigFile apply_config_file(DockSettings& settings, const std::string& path);

// The rod tip in H of a dock run: design_insertion_mm inside the hole when the marker sits at the docking pose of
// `params` (servo with x = dock_x_mm), facing the vehicle.
Eigen::Vector3d dock_rod_tip_H_mm(const StationGeometry& station, const DockingParams& params);

sim::VehicleProfile dock_vehicle(const DockScenario& scenario, const DockSettings& settings);
sim::VehicleProfile vehicle_profile(const std::string& name);  // UsageError listing the profiles
Tracker dock_tracker(const DockScenario& scenario, const DockSettings& settings);
// The settings' docking params with the scenario's: its servo pose, not_before_s, and for a scenario that never
// docks not_before_s at the run's end.
DockingParams dock_docking_params(const DockScenario& scenario, const DockSettings& settings);
// The longest run: settings.duration_s when > 0, else the scenario's.
double dock_duration_s(const DockScenario& scenario, const DockSettings& settings);
// The law the settings or else the scenario name; a plug-in that will not load or start names
// control.plugin.path.
std::unique_ptr<ThrusterController> dock_controller(const DockScenario& scenario, const DockSettings& settings,
                                                    const std::vector<ThrusterSpec>& thrusters);
// settings.control's law as it stands (no scenario), for a real vehicle (`dualeye servo`): the dead-band
// linearisation uses the vehicle profile's thrust curves.
std::unique_ptr<ThrusterController> vehicle_controller(const DockSettings& settings,
                                                       const std::vector<ThrusterSpec>& thrusters);
// Null when no driver is set; one that will not load or start names control.driver.path.
std::unique_ptr<ThrusterDriver> dock_driver(const DockSettings& settings, const std::vector<ThrusterSpec>& thrusters);

}  // namespace dualeye::dock
