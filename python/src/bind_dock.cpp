// The closed-loop docking simulation (`dualeye dock`'s single run, host/dock): the same settings from the same
// choices, the same loop; the outcome and the per-frame rows come back instead of run.csv and report.png.
#include <array>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "host/dock/dock_run.hpp"
#include "host/dock/dock_setup.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace dualeye::python {
namespace {

// run.csv's columns that a plot or a check wants, one entry per frame.
struct DockResult {
  dock::DockOutcome outcome;
  std::vector<double> time_s, fitness, rod_depth_mm, rod_offset_mm;
  std::vector<bool> detected;
  std::vector<std::string> state;
  std::vector<std::array<double, 4>> estimate, truth;  // marker in H: x, y, z mm, yaw deg
};

std::array<double, 4> columns_of(const AxisPose& p) { return {p.x_mm, p.y_mm, p.z_mm, p.yaw_deg}; }

py::array_t<double> array_of(const std::vector<std::array<double, 4>>& rows) {
  py::array_t<double> array({static_cast<py::ssize_t>(rows.size()), py::ssize_t{4}});
  std::copy(rows.begin(), rows.end(), reinterpret_cast<std::array<double, 4>*>(array.mutable_data()));
  return array;
}

DockResult run_dock(const std::string& scenario_name, const dock::DockChoices& choices) {
  const dock::DockScenario& scenario = dock::find_dock_scenario(scenario_name);
  dock::DockRun run(scenario, dock::dock_settings(choices));
  DockResult result;
  result.outcome = run.run([&](const dock::DockFrame& row, const dock::WorldFrame&, const dock::PoseSource&) {
    result.time_s.push_back(row.time_s);
    result.fitness.push_back(row.fitness);
    result.rod_depth_mm.push_back(row.rod.depth_mm);
    result.rod_offset_mm.push_back(row.rod.offset_mm);
    result.detected.push_back(row.detected);
    result.state.emplace_back(to_string(row.state));
    result.estimate.push_back(columns_of(row.estimate));
    result.truth.push_back(columns_of(row.truth));
  });
  return result;
}

}  // namespace

void bind_dock(py::module_& m) {
  py::class_<DockResult>(m, "DockResult", "one docking run: its outcome, and run.csv's main columns per frame")
      .def_property_readonly("scenario", [](const DockResult& r) { return r.outcome.scenario; })
      .def_property_readonly("seed", [](const DockResult& r) { return r.outcome.seed; })
      .def_property_readonly("docked", [](const DockResult& r) { return r.outcome.docked; },
                             "ground truth: the rod went into the hole")
      .def_property_readonly(
          "time_to_dock_s",
          [](const DockResult& r) { return r.outcome.docked ? py::cast(r.outcome.time_to_dock_s) : py::none(); },
          "simulated seconds until it did; None when it did not")
      .def_property_readonly("final_error_mm", [](const DockResult& r) { return r.outcome.final_error_mm; },
                             "docked: the rod's offset from the hole's axis as it went in; else the true marker's "
                             "distance from the setpoint at the end, mm")
      .def_property_readonly("final_state",
                             [](const DockResult& r) { return std::string(to_string(r.outcome.final_state)); })
      .def_property_readonly("final_reason", [](const DockResult& r) { return r.outcome.final_reason; })
      .def_property_readonly("frames", [](const DockResult& r) { return r.outcome.frames; })
      .def_property_readonly("sim_time_s", [](const DockResult& r) { return r.outcome.sim_time_s; })
      .def_property_readonly("wall_s", [](const DockResult& r) { return r.outcome.wall_s; })
      .def_property_readonly("summary", [](const DockResult& r) { return dock::describe(r.outcome); },
                             "the outcome line `dualeye dock` prints after the scenario's name")
      .def_property_readonly("time_s", [](const DockResult& r) { return py::array(py::cast(r.time_s)); },
                             "per frame: simulated time, s")
      .def_property_readonly("state", [](const DockResult& r) { return r.state; }, "per frame: search, servo, ...")
      .def_property_readonly("fitness", [](const DockResult& r) { return py::array(py::cast(r.fitness)); })
      .def_property_readonly("detected", [](const DockResult& r) { return py::array(py::cast(r.detected)); })
      .def_property_readonly("estimate", [](const DockResult& r) { return array_of(r.estimate); },
                             "per frame: the tracked marker in H, numpy (frames, 4): x, y, z mm, yaw deg")
      .def_property_readonly("truth", [](const DockResult& r) { return array_of(r.truth); },
                             "per frame: the true marker in H, numpy (frames, 4): x, y, z mm, yaw deg")
      .def_property_readonly("rod_depth_mm", [](const DockResult& r) { return py::array(py::cast(r.rod_depth_mm)); },
                             "per frame: the rod tip past the hole's opening, mm (negative: outside)")
      .def_property_readonly("rod_offset_mm", [](const DockResult& r) { return py::array(py::cast(r.rod_offset_mm)); },
                             "per frame: the rod tip from the hole's axis, mm");

  m.def(
      "run_dock",
      [](const std::string& scenario, std::uint64_t seed, std::optional<double> duration_s, const std::string& config,
         const std::string& backend, const std::string& vehicle, const std::string& law,
         const std::string& estimator) {
        const dock::DockChoices choices{config, backend, vehicle, law, seed, duration_s.value_or(0), estimator};
        const py::gil_scoped_release unlocked;
        return run_dock(scenario, choices);
      },
      py::arg("scenario") = "pool-docking", py::arg("seed") = 1, py::arg("duration_s") = py::none(),
      py::arg("config") = "", py::arg("backend") = "", py::arg("vehicle") = "", py::arg("law") = "",
      py::arg("estimator") = "", R"doc(
One closed-loop docking run, as `dualeye dock --scenario S --seed N` makes it -> DockResult. seed: start pose,
station, noise and the GA; duration_s: the longest run in simulated seconds (None: the scenario's); config: a
config YAML (tracker keys plus control, docking, vehicle, led); backend, vehicle, law, estimator (stereo,
led-paper, led-pnp): "" keeps the config's or the scenario's. UsageError (the CLI's message) for an unknown scenario or an unusable setting.)doc");
}

}  // namespace dualeye::python
