// Fuzz target: a dock config (`dualeye dock --config`): the config loader, then what the docking loop builds from
// the file's dock sections before it runs (host/dock/dock_setup.hpp): the vehicle, the docking strategy and the
// controller, for the default scenario, as cmd_dock.cpp's settings_from and DockRun do. Plug-ins are not loaded
// (control.law plugin and control.driver skip the controller and the driver); neither is the tracker started.
// A std::invalid_argument from DockingStrategy escapes on purpose: DockRun does not map it to a UsageError, so
// a value the loader accepts and the strategy rejects is a defect.
#include <vector>

#include "dualeye/docking.hpp"
#include "host/dock/dock_run.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/dock/dock_setup.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dualeye;
  const std::string path = fuzz::write_input("dock.yml", fuzz::bytes_of(data, size));
  fuzz::expect_bad_input([&] {
    dock::DockSettings settings;
    dock::apply_config_file(settings, path);
    const dock::DockScenario& scenario = dock::dock_scenarios().front();
    const sim::VehicleProfile profile = dock::dock_vehicle(scenario, settings);
    const DockingStrategy strategy(dock::dock_docking_params(scenario, settings));
    ControlParams control = settings.control;
    if (!settings.law_from_user && !scenario.law.empty()) control.law = scenario.law;
    if (control.law != "plugin") dock::dock_controller(scenario, settings, profile.thrusters);
  });
  return 0;
}
