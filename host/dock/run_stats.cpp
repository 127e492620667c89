#include "host/dock/run_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/control/laws.hpp"
#include "engine/stats/quantile.hpp"

namespace dualeye::dock {

ErrorStats error_stats(const std::vector<double>& errors_mm) {
  ErrorStats s;
  s.samples = static_cast<int>(errors_mm.size());
  if (errors_mm.empty()) {
    s.mean_mm = s.median_mm = s.rms_mm = s.max_mm = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0, squares = 0;
  for (double e : errors_mm) {
    sum += e;
    squares += e * e;
    s.max_mm = std::max(s.max_mm, e);
  }
  s.mean_mm = sum / errors_mm.size();
  s.rms_mm = std::sqrt(squares / errors_mm.size());
  s.median_mm = stats::median(errors_mm);
  return s;
}

double estimate_error_mm(const DockFrame& row) {
  return std::hypot(row.estimate.x_mm - row.truth.x_mm, row.estimate.y_mm - row.truth.y_mm,
                    row.estimate.z_mm - row.truth.z_mm);
}

double regulation_error_mm(const DockFrame& row) {
  return std::hypot(row.truth.x_mm - row.setpoint.x_mm, row.truth.y_mm - row.setpoint.y_mm,
                    row.truth.z_mm - row.setpoint.z_mm);
}

RunStats run_stats(const std::vector<DockFrame>& rows, double settled_from_s, double reach_mm) {
  RunStats s;
  s.frames = static_cast<int>(rows.size());
  if (rows.empty()) return s;
  s.start_regulation_mm = regulation_error_mm(rows.front());
  s.end_regulation_mm = regulation_error_mm(rows.back());
  std::vector<double> estimate, yaw, regulation;
  int detected = 0;
  for (const DockFrame& row : rows) {
    detected += row.detected ? 1 : 0;
    const double r = regulation_error_mm(row);
    if (s.reach_s < 0 && r <= reach_mm) s.reach_s = row.time_s;
    if (row.time_s < settled_from_s) continue;
    regulation.push_back(r);
    if (!row.detected) continue;
    estimate.push_back(estimate_error_mm(row));
    yaw.push_back(std::abs(wrap_deg(row.estimate.yaw_deg - row.truth.yaw_deg)));
  }
  s.detected_share = static_cast<double>(detected) / rows.size();
  s.estimate = error_stats(estimate);
  s.estimate_yaw_deg = error_stats(yaw);
  s.regulation = error_stats(regulation);
  return s;
}

}  // namespace dualeye::dock
