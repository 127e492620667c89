#include "host/dock/report.hpp"

#include <cmath>

namespace dualeye::dock {
namespace {

constexpr const char* kAxisTitles[kAxes] = {"x of marker in H (mm)", "y of marker in H (mm)",
                                            "z of marker in H (mm)", "yaw of marker in H (deg)"};

}  // namespace

Report::Report(const DockScenario* scenario, const std::vector<ThrusterSpec>& thrusters, double detect_threshold)
    : scenario_(scenario), detect_threshold_(detect_threshold) {
  for (const ThrusterSpec& t : thrusters) thruster_names_.push_back(t.name);
}

void Report::add(const DockFrame& row) { rows_.push_back(row); }

TimeFigure Report::figure(const std::string& title) const {
  TimeFigure fig;
  fig.title = title;
  for (DockState state : {DockState::search, DockState::servo, DockState::docking, DockState::docked, DockState::stay,
                          DockState::launch, DockState::done, DockState::failsafe})
    fig.band_order.push_back(to_string(state));
  PlotPanel fitness{"fitness", {{"fitness", {}}}, {detect_threshold_}, 0, 0};
  PlotPanel axes[kAxes];
  const bool truth = scenario_ != nullptr;
  for (int a = 0; a < kAxes; ++a) {
    axes[a] = {kAxisTitles[a], {{"estimate", {}}, {"desired", {}}}, {}, 0, 0};
    if (truth) axes[a].series.push_back({"truth", {}});
  }
  PlotPanel thrust = truth ? PlotPanel{"thrust (N)", {}, {0}, 0, 0} : PlotPanel{"command (V)", {}, {kNeutralVolts}, 0, 0};
  for (const std::string& name : thruster_names_) thrust.series.push_back({name, {}});

  const double nan = std::nan("");
  for (const DockFrame& row : rows_) {
    fig.time_s.push_back(row.time_s);
    fitness.series[0].y.push_back(row.fitness);
    const AxisValues est = row.estimate.values(), true_pose = row.truth.values(), sp = row.setpoint.values();
    for (int a = 0; a < kAxes; ++a) {
      // An estimate without a detection is the GA's guess at nothing: leave a gap.
      axes[a].series[0].y.push_back(row.detected ? est[a] : nan);
      axes[a].series[1].y.push_back(row.state == DockState::search ? nan : sp[a]);
      if (truth) axes[a].series[2].y.push_back(true_pose[a]);
    }
    for (std::size_t i = 0; i < thruster_names_.size(); ++i)
      thrust.series[i].y.push_back(truth ? row.thrust_n.at(i) : row.volts.at(i));
  }
  fig.panels.push_back(std::move(fitness));
  for (PlotPanel& panel : axes) fig.panels.push_back(std::move(panel));
  fig.panels.push_back(std::move(thrust));

  // The docking steps as bands, their changes as labelled lines.
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (i > 0 && rows_[i].state == rows_[i - 1].state) continue;
    std::size_t end = i;
    while (end + 1 < rows_.size() && rows_[end + 1].state == rows_[i].state) ++end;
    const double to = end + 1 < rows_.size() ? rows_[end + 1].time_s : rows_[end].time_s;
    fig.bands.push_back({rows_[i].time_s, to, to_string(rows_[i].state)});
    if (i > 0) fig.markers.push_back({rows_[i].time_s, to_string(rows_[i].state)});
  }
  if (!truth) return fig;
  for (const Push& push : scenario_->pushes) fig.markers.push_back({push.start_s, push.label});
  for (const Occlusion& o : scenario_->occlusions) {
    const std::string& colour = scenario_->scene.marker.spheres.at(o.sphere).color;
    fig.markers.push_back({o.from_s, colour + " hidden"});
    fig.markers.push_back({o.to_s, colour + " back"});
  }
  return fig;
}

}  // namespace dualeye::dock
