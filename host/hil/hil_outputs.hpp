// The ground truth of a `dualeye hil` run, for a test or an operator to judge what servo did:
//   truth.csv      frame,time_s,true_x_mm,true_y_mm,true_z_mm,true_yaw_deg (the marker in H, as run.csv's true_*),
//                  vehicle_x_mm,vehicle_y_mm,vehicle_z_mm,vehicle_yaw_deg (the vehicle in the pool frame W),
//                  v_<thruster>... (the command held at the frame, acting until the next), rod_depth_mm,
//                  rod_offset_mm, late (0/1), work_ms (the frame's time: commands read, render, send, advance),
//                  render_ms, send_ms, advance_ms (its parts)
//   summary.json   scenario, seed, docked, time_to_dock_s (-1 when not), final_error_mm, frames, late_frames,
//                  commands_received, commands_rejected, duration_s, ended, work_ms_median/_p95/_max
#pragma once

#include <string>

#include "host/hil/hil_run.hpp"

namespace dualeye::hil {

// Each throws InputError naming the path when it cannot be written.
void write_truth_csv(const std::string& path, const HilOutcome& outcome);
void write_hil_summary_json(const std::string& path, const HilOutcome& outcome);

// One line, as `dualeye dock` prints a run: docked at .. s / not docked, and how the run went.
std::string describe(const HilOutcome& outcome);

}  // namespace dualeye::hil
