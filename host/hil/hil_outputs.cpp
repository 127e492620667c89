#include "host/hil/hil_outputs.hpp"

#include <cstdio>
#include <fstream>

#include "dualeye/errors.hpp"
#include "host/dock/dock_run.hpp"
#include "host/io/json_text.hpp"
#include "host/io/number_format.hpp"

namespace dualeye::hil {

void write_truth_csv(const std::string& path, const HilOutcome& outcome) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot create");
  out << "frame,time_s,true_x_mm,true_y_mm,true_z_mm,true_yaw_deg,vehicle_x_mm,vehicle_y_mm,vehicle_z_mm,"
         "vehicle_yaw_deg";
  for (const ThrusterSpec& t : outcome.thrusters) out << ",v_" << t.name;
  out << ",rod_depth_mm,rod_offset_mm,late,work_ms,render_ms,send_ms,advance_ms\n";
  for (const HilFrame& row : outcome.rows) {
    out << row.frame << ',' << fixed(row.time_s, 4);
    for (double value : row.truth.values()) out << ',' << fixed(value, 2);
    const Eigen::Vector3d& p = row.T_W_H.translation_mm;
    out << ',' << fixed(p.x(), 2) << ',' << fixed(p.y(), 2) << ',' << fixed(p.z(), 2) << ','
        << fixed(to_rpy_deg(row.T_W_H.rotation).yaw_deg, 3);
    for (double v : row.volts) out << ',' << fixed(v, 4);
    out << ',' << fixed(row.rod.depth_mm, 2) << ',' << fixed(row.rod.offset_mm, 2) << ',' << (row.late ? 1 : 0)
        << ',' << fixed(row.work_ms, 2) << ',' << fixed(row.render_ms, 2) << ',' << fixed(row.send_ms, 2) << ','
        << fixed(row.advance_ms, 2) << '\n';
  }
  if (!out) throw InputError(path + ": cannot write");
}

void write_hil_summary_json(const std::string& path, const HilOutcome& o) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot create");
  out << "{\n  \"scenario\": " << json_string(o.scenario) << ",\n  \"seed\": " << o.seed
      << ",\n  \"docked\": " << (o.docked ? "true" : "false")
      << ",\n  \"time_to_dock_s\": " << (o.docked ? fixed(o.time_to_dock_s, 3) : "-1")
      << ",\n  \"final_error_mm\": " << fixed(o.final_error_mm, 2) << ",\n  \"frames\": " << o.frames
      << ",\n  \"late_frames\": " << o.late_frames << ",\n  \"commands_received\": " << o.commands_received
      << ",\n  \"commands_rejected\": " << o.commands_rejected << ",\n  \"duration_s\": " << fixed(o.duration_s, 3)
      << ",\n  \"ended\": " << json_string(o.ended) << ",\n  \"work_ms_median\": " << fixed(o.work_ms_median, 2)
      << ",\n  \"work_ms_p95\": " << fixed(o.work_ms_p95, 2) << ",\n  \"work_ms_max\": " << fixed(o.work_ms_max, 2)
      << "\n}\n";
  if (!out) throw InputError(path + ": cannot write");
}

std::string describe(const HilOutcome& o) {
  char text[96];
  std::snprintf(text, sizeof text, "not docked, %.0f mm from the servo setpoint", o.final_error_mm);
  const std::string outcome = o.docked ? dock::describe_docked(o.time_to_dock_s, o.final_error_mm) : text;
  char run[200];
  std::snprintf(run, sizeof run, "; %d frames (%d late, work median %.1f ms), %ld commands, ended by %s", o.frames,
                o.late_frames, o.work_ms_median, o.commands_received, o.ended.c_str());
  return outcome + run;
}

}  // namespace dualeye::hil
