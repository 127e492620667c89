#include "host/servo/servo_summary.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "engine/stats/quantile.hpp"
#include "dualeye/errors.hpp"
#include "host/io/json_text.hpp"
#include "host/io/number_format.hpp"

namespace dualeye::servo {

LatencyStats latency_stats(const ServoOutcome& outcome) {
  const std::vector<double>& l = outcome.latency_ms;
  if (l.empty()) return {};
  return {stats::median(l), stats::quantile(l, 0.95), *std::max_element(l.begin(), l.end())};
}

std::string summary_line(const ServoOutcome& o) {
  const LatencyStats lat = latency_stats(o);
  const live::LiveCounters& c = o.counters;
  std::ostringstream out;
  out << "servo: " << o.pairs << " frames, " << c.unpaired + c.overwritten << " pairs dropped (" << c.unpaired
      << " unpaired, " << c.overwritten << " overwritten), latency median " << fixed(lat.median_ms, 1) << " / p95 "
      << fixed(lat.p95_ms, 1) << " / max " << fixed(lat.max_ms, 1) << " ms, " << o.overruns << " over-runs;";
  const char* separator = " ";
  for (const auto& [state, seconds] : o.state_s) {
    out << separator << state << ' ' << fixed(seconds, 1) << " s";
    separator = ", ";
  }
  out << "; ended: " << o.end;
  return out.str();
}

void write_servo_summary_json(const std::string& path, const ServoOutcome& o, const ServoRunInfo& info) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot create");
  const LatencyStats lat = latency_stats(o);
  const live::LiveCounters& c = o.counters;
  out << "{\n  \"vehicle\": " << json_string(info.vehicle) << ",\n  \"controller\": " << json_string(info.controller)
      << ",\n  \"driver\": " << json_string(info.driver) << ",\n  \"left\": " << json_string(info.left)
      << ",\n  \"right\": " << json_string(info.right) << ",\n  \"frames\": " << o.pairs
      << ",\n  \"ticks\": " << o.ticks << ",\n  \"frames_left\": " << c.frames_left
      << ",\n  \"frames_right\": " << c.frames_right << ",\n  \"pairs_dropped\": " << c.unpaired + c.overwritten
      << ",\n  \"unpaired\": " << c.unpaired << ",\n  \"overwritten\": " << c.overwritten
      << ",\n  \"frame_period_s\": " << fixed(o.frame_period_s, 6) << ",\n  \"overruns\": " << o.overruns
      << ",\n  \"latency_ms\": {\"median\": " << fixed(lat.median_ms, 2) << ", \"p95\": " << fixed(lat.p95_ms, 2)
      << ", \"max\": " << fixed(lat.max_ms, 2) << "},\n  \"state_s\": {";
  const char* separator = "";
  for (const auto& [state, seconds] : o.state_s) {
    out << separator << json_string(state) << ": " << fixed(seconds, 3);
    separator = ", ";
  }
  out << "},\n  \"faults\": [";
  separator = "";
  for (const std::string& fault : o.faults) {
    out << separator << json_string(fault);
    separator = ", ";
  }
  out << "],\n  \"end\": " << json_string(o.end) << ",\n  \"wall_s\": " << fixed(o.wall_s, 2) << "\n}\n";
  if (!out) throw InputError(path + ": cannot write");
}

}  // namespace dualeye::servo
