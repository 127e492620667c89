#include "host/servo/pose_outputs.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>

#include "dualeye/errors.hpp"
#include "host/io/json_text.hpp"
#include "host/io/number_format.hpp"
#include "host/io/pose_writer.hpp"
#include "host/mavlink/pose_stream.hpp"
#include "host/net/udp_endpoint.hpp"
#include "host/net/udp_socket.hpp"

namespace dualeye::servo {
namespace {

net::UdpEndpoint endpoint(const std::string& text, const std::string& source) {
  try {
    return net::parse_udp_endpoint(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(source + ": " + e.what());
  }
}

std::string list(std::span<const double> values, int digits) {
  std::string out = "[";
  const char* separator = "";
  for (double v : values) out.append(std::exchange(separator, ",")).append(fixed(v, digits));
  return out + "]";
}

// The tracker's pose line (as `track --out x.jsonl` writes it) with what the loop adds: the docking state,
// the command and the latency.
std::string json_line(const dock::DockFrame& row, const TrackResult& result) {
  std::string line = pose_json_open({row.frame, row.time_s, result});
  line.append(",\"state\":").append(json_string(to_string(row.state)));
  line.append(",\"volts\":").append(list(row.volts, 3));
  line.append(",\"effort\":").append(list(row.effort, 4));
  line.append(",\"latency_ms\":").append(fixed(row.latency_ms, 2));
  return line.append("}\n");
}

}  // namespace

PoseTargets pose_targets(const ServoConfig& config, const std::string& config_file, const std::string& cli_mavlink,
                         const std::string& cli_json) {
  const std::string file = config_file.empty() ? "" : config_file + ": ";
  PoseTargets t;
  t.mavlink = cli_mavlink.empty() ? config.mavlink_endpoint : cli_mavlink;
  t.mavlink_source = cli_mavlink.empty() ? file + "servo.mavlink.endpoint" : "--mavlink";
  t.json = cli_json.empty() ? config.json_endpoint : cli_json;
  t.json_source = cli_json.empty() ? file + "servo.json.endpoint" : "--json";
  return t;
}

struct PoseOutputs::Impl {
  std::optional<mavlink::MavlinkPoseStream> mavlink;
  std::optional<net::UdpSender> json_udp;
  bool json_stdout = false;
};

PoseOutputs::PoseOutputs(const PoseTargets& targets, const ServoConfig& ids, const Eigen::Quaterniond& R_H_marker_facing,
                         const Eigen::Quaterniond& R_H_cam)
    : impl_(std::make_unique<Impl>()) {
  if (!targets.mavlink.empty()) {
    const mavlink::MavlinkIds mav_ids{static_cast<std::uint8_t>(ids.mavlink_system_id),
                                      static_cast<std::uint8_t>(ids.mavlink_component_id)};
    impl_->mavlink.emplace(endpoint(targets.mavlink, targets.mavlink_source), mav_ids, R_H_marker_facing, R_H_cam);
  }
  if (targets.json == "-")
    impl_->json_stdout = true;
  else if (!targets.json.empty())
    impl_->json_udp.emplace(endpoint(targets.json, targets.json_source));
}

PoseOutputs::~PoseOutputs() = default;

bool PoseOutputs::uses_stdout() const { return impl_->json_stdout; }

void PoseOutputs::send(const dock::DockFrame& row, const TrackResult* result, double capture_s) {
  Impl& m = *impl_;
  if (m.mavlink) {
    if (result)
      m.mavlink->send(capture_s, result->detected, result->T_H_marker, result->uncertainty);
    else
      m.mavlink->send(capture_s, false, Transform{}, PoseUncertainty{});
  }
  if (!result || (!m.json_udp && !m.json_stdout)) return;
  const std::string line = json_line(row, *result);
  if (m.json_stdout) std::cout << line << std::flush;
  if (m.json_udp)
    m.json_udp->send({reinterpret_cast<const std::uint8_t*>(line.data()), line.size()});
}

}  // namespace dualeye::servo
