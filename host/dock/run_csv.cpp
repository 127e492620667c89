#include "host/dock/run_csv.hpp"

#include <algorithm>
#include <string_view>

#include "dualeye/errors.hpp"
#include "host/io/number_format.hpp"

namespace dualeye::dock {
namespace {

constexpr const char* kAxisNames[kAxes] = {"x_mm", "y_mm", "z_mm", "yaw_deg"};

// A reason goes into one CSV cell: no commas or quotes to escape.
std::string cell(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  std::replace(text.begin(), text.end(), '"', '\'');
  return text;
}

}  // namespace

RunCsv::RunCsv(const std::string& path, const std::vector<ThrusterSpec>& thrusters, RunKind kind)
    : out_(path), thrusters_(thrusters.size()), kind_(kind) {
  if (!out_) throw InputError(path + ": cannot create");
  out_ << "frame,time_s,state,fitness,detected";
  const bool live = kind == RunKind::live;
  for (const char* prefix : {"est_", "true_", "sp_", "err_", "est_err_"}) {
    if (live && std::string_view(prefix) != "est_" && std::string_view(prefix) != "sp_") continue;
    for (const char* axis : kAxisNames) out_ << ',' << prefix << axis;
  }
  for (const ThrusterSpec& t : thrusters) out_ << ",v_" << t.name;
  if (live) {
    out_ << ",effort_x,effort_y,effort_z,effort_yaw,generations,track_ms,frame_ms,latency_ms,fresh,event\n";
    return;
  }
  for (const ThrusterSpec& t : thrusters) out_ << ",thrust_" << t.name << "_n";
  out_ << ",rod_depth_mm,rod_offset_mm,vehicle_x_mm,vehicle_y_mm,vehicle_z_mm,vehicle_yaw_deg,track_ms,frame_ms,event\n";
}

void RunCsv::write(const DockFrame& row) {
  out_ << row.frame << ',' << fixed(row.time_s, 4) << ',' << to_string(row.state) << ',' << fixed(row.fitness, 4)
       << ',' << (row.detected ? 1 : 0);
  if (kind_ == RunKind::live)
    write_live(row);
  else
    write_simulated(row);
  out_.flush();
}

void RunCsv::write_live(const DockFrame& row) {
  for (const AxisValues& v : {row.estimate.values(), row.setpoint.values()})
    for (double value : v) out_ << ',' << fixed(value, 2);
  for (std::size_t i = 0; i < thrusters_; ++i) out_ << ',' << fixed(row.volts.at(i), 3);
  for (double e : row.effort) out_ << ',' << fixed(e, 4);
  out_ << ',' << row.generations << ',' << fixed(row.track_ms, 2) << ',' << fixed(row.frame_ms, 2) << ','
       << fixed(row.latency_ms, 2) << ',' << (row.fresh ? 1 : 0) << ',' << cell(row.event) << '\n';
}

void RunCsv::write_simulated(const DockFrame& row) {
  const AxisValues est = row.estimate.values(), truth = row.truth.values(), sp = row.setpoint.values();
  for (const AxisValues* v : {&est, &truth, &sp})
    for (double value : *v) out_ << ',' << fixed(value, 2);
  for (int a = 0; a < kAxes; ++a) out_ << ',' << fixed(sp[a] - truth[a], 2);   // the control error, truly
  for (int a = 0; a < kAxes; ++a) out_ << ',' << fixed(est[a] - truth[a], 2);  // the tracker's error
  for (std::size_t i = 0; i < thrusters_; ++i) out_ << ',' << fixed(row.volts.at(i), 3);
  for (std::size_t i = 0; i < thrusters_; ++i) out_ << ',' << fixed(row.thrust_n.at(i), 3);
  const Eigen::Vector3d& p = row.T_W_H.translation_mm;
  const double yaw = to_rpy_deg(row.T_W_H.rotation).yaw_deg;
  out_ << ',' << fixed(row.rod.depth_mm, 2) << ',' << fixed(row.rod.offset_mm, 2) << ',' << fixed(p.x(), 2) << ','
       << fixed(p.y(), 2) << ',' << fixed(p.z(), 2) << ',' << fixed(yaw, 3) << ',' << fixed(row.track_ms, 2) << ','
       << fixed(row.frame_ms, 2) << ',' << cell(row.event) << '\n';
}

}  // namespace dualeye::dock
