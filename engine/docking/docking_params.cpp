// The docking section's key table, validate(DockingParams) and the state names as run.csv writes them.
#include <string>
#include <vector>

#include "dualeye/docking.hpp"
#include "engine/model/config_keys.hpp"

namespace dualeye {
namespace config {
namespace {

constexpr auto servo = &DockingParams::servo;
using D = DockingParams;
using S = Setpoint;
// Thresholds are compared with '<', so 0 would make the state unreachable.
const Rule threshold{.bounds = above(0)};
const Rule duration{.bounds = at_least(0)};

std::vector<Key<DockingParams>> make_docking_keys() {
  return {
      key<servo, &S::x_mm>("docking.servo.x_mm", {}, "servo pose, the marker in H: x (the papers' x_d), mm"),
      key<servo, &S::y_mm>("docking.servo.y_mm", {}, "servo pose: y, mm"),
      key<servo, &S::z_mm>("docking.servo.z_mm", {}, "servo pose: z (the papers' z_d), mm"),
      key<servo, &S::yaw_deg>("docking.servo.yaw_deg", {}, "servo pose: yaw, degrees"),
      key<&D::dock_x_mm>("docking.dock_x_mm", {}, "x_d while docking; below servo.x_mm, mm"),
      key<&D::approach_mm_per_s>("docking.approach_mm_per_s", duration,
                                 "x_d moves toward dock_x at this rate (0: one step), mm/s"),
      key<&D::enter_error_mm>("docking.enter_error_mm", threshold,
                              "servo -> docking when the y and z errors stay under this ..., mm"),
      key<&D::enter_hold_s>("docking.enter_hold_s", duration, "... this long (papers: 20 mm, 165 ms), s"),
      key<&D::not_before_s>("docking.not_before_s", duration, "no docking before this time, s"),
      key<&D::abort_error_mm>("docking.abort_error_mm", threshold,
                              "docking -> servo when the y or z error grows past this; >= enter_error_mm, mm"),
      key<&D::docked_x_error_mm>("docking.docked_x_error_mm", threshold,
                                 "docking -> docked when |x - dock_x| ..., mm"),
      key<&D::docked_yz_error_mm>("docking.docked_yz_error_mm", threshold,
                                  "... and the y, z errors stay under these ..., mm"),
      key<&D::docked_hold_s>("docking.docked_hold_s", duration, "... this long, s"),
      key<&D::docking_timeout_s>("docking.docking_timeout_s", duration,
                                 "docking -> servo (retry) when not docked by then, s"),
      key<&D::stay_s>("docking.stay_s", duration, "the stay step, s"),
      key<&D::launched_error_mm>("docking.launched_error_mm", threshold,
                                 "launch -> done within this of the servo pose, mm"),
      key<&D::lost_s>("docking.lost_s", duration, "servo -> search after this long without a detection, s"),
      key<&D::search_yaw_effort>("docking.search_yaw_effort", {.bounds = closed(0, 1)},
                                 "search: yaw sweep effort (share of the yaw capacity) ..."),
      key<&D::search_sweep_s>("docking.search_sweep_s", threshold, "... reversed every this many seconds, s"),
      key<&D::search_timeout_s>("docking.search_timeout_s", duration,
                                "search -> failsafe (thrusters neutral) after this long in search "
                                "(0: at once); not latched, a detection resumes servo, s"),
      key<&D::stale_pose_s>("docking.stale_pose_s", duration, "failsafe when no frame arrived for this long, s"),
  };
}

}  // namespace

std::span<const Key<DockingParams>> docking_keys() {
  static const std::vector<Key<DockingParams>> keys = make_docking_keys();
  return keys;
}

}  // namespace config

const char* to_string(DockState state) {
  switch (state) {
    case DockState::search: return "search";
    case DockState::servo: return "servo";
    case DockState::docking: return "docking";
    case DockState::docked: return "docked";
    case DockState::stay: return "stay";
    case DockState::launch: return "launch";
    case DockState::done: return "done";
    case DockState::failsafe: return "failsafe";
  }
  return "unknown";
}

void validate(const DockingParams& p) {
  config::check_all(config::docking_keys(), p);
  if (!(p.dock_x_mm < p.servo.x_mm))
    config::refuse("docking.dock_x_mm", "< servo.x_mm (" + shown(p.servo.x_mm) + "): docking moves ahead",
                   shown(p.dock_x_mm));
  if (!(p.abort_error_mm >= p.enter_error_mm))
    config::refuse("docking.abort_error_mm",
                   ">= enter_error_mm (" + shown(p.enter_error_mm) + "), or docking aborts as soon as it starts",
                   shown(p.abort_error_mm));
}

}  // namespace dualeye
