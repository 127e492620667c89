// A thruster driver for vehicles that mix for themselves (ArduSub, the BlueROV2's autopilot): each command's
// four axis efforts become one MAVLink MANUAL_CONTROL, sent over UDP as a joystick ground station would send
// it, with the GCS HEARTBEAT ArduSub's failsafe watches for. Written against dualeye/controller_plugin.h's C
// ABI alone (version 2); the MAVLink encoder and the socket are linked in statically.
//
// params, whitespace-separated key=value:
//   endpoint=HOST:PORT  required: where ArduSub (or mavlink-router, BlueOS) listens, e.g. 127.0.0.1:14550
//   system_id=255       this sender's MAVLink system id (255, 190: what QGroundControl's joystick uses)
//   component_id=190
//   target=1            the vehicle's system id
// create returns NULL for a missing or bad parameter (dualeye then stops naming control.driver.path); it prints
// nothing, as the ABI has no channel for a reason.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dualeye/controller_plugin.h"
#include "host/mavlink/frame.hpp"
#include "host/mavlink/heartbeat.hpp"
#include "host/mavlink/messages.hpp"
#include "host/net/udp_endpoint.hpp"
#include "host/net/udp_socket.hpp"

namespace {

using dualeye::mavlink::Encoder;
using dualeye::mavlink::ManualControl;

struct Settings {
  dualeye::net::UdpEndpoint endpoint;
  std::uint8_t system_id = 255, component_id = 190, target = 1;
};

std::optional<std::uint8_t> id_value(const std::string& text) {
  std::size_t used = 0;
  try {
    const int value = std::stoi(text, &used);
    if (used == text.size() && value >= 1 && value <= 255) return static_cast<std::uint8_t>(value);
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Throws std::invalid_argument for an unknown key, a repeated key, a bad value or a missing endpoint.
Settings parse_params(const char* params) {
  std::map<std::string, std::string> values;
  std::istringstream words(params ? params : "");
  for (std::string word; words >> word;) {
    const std::size_t equals = word.find('=');
    if (equals == std::string::npos || !values.emplace(word.substr(0, equals), word.substr(equals + 1)).second)
      throw std::invalid_argument(word);
  }
  Settings settings;
  if (!values.contains("endpoint")) throw std::invalid_argument("endpoint");
  for (const auto& [key, value] : values) {
    if (key == "endpoint") {
      settings.endpoint = dualeye::net::parse_udp_endpoint(value);
      continue;
    }
    std::uint8_t* id = key == "system_id"      ? &settings.system_id
                       : key == "component_id" ? &settings.component_id
                       : key == "target"       ? &settings.target
                                               : nullptr;
    const std::optional<std::uint8_t> parsed = id_value(value);
    if (!id || !parsed) throw std::invalid_argument(key);
    *id = *parsed;
  }
  return settings;
}

// One axis effort (-1..1) as a MANUAL_CONTROL axis (-1000..1000).
std::int16_t axis(double effort) {
  return static_cast<std::int16_t>(std::lround(1000.0 * std::clamp(effort, -1.0, 1.0)));
}

// ArduSub reads MANUAL_CONTROL's z as throttle on 0..1000 with 500 neutral and above 500 up (ArduSub/joystick.cpp,
// Sub::transform_manual_control_to_rc_override: "500 is neutral for throttle", channel 3 = zTot * throttleScale +
// 1500 - 500 * throttleScale, a higher throttle PWM ascending), while dualeye's z effort is positive down.
std::int16_t throttle(double effort_z) {
  return static_cast<std::int16_t>(std::lround(500.0 - 500.0 * std::clamp(effort_z, -1.0, 1.0)));
}

class MavlinkDriver {
 public:
  explicit MavlinkDriver(const Settings& settings)
      : sender_(settings.endpoint), encoder_(settings.system_id, settings.component_id), target_(settings.target) {}

  int send(const dualeye_driver_command& command) {
    if (command.thruster_count == 0 || !std::isfinite(command.time_s)) return 1;
    for (const double e : command.effort)
      if (!std::isfinite(e)) return 2;
    if (heartbeats_.due(command.time_s))
      sender_.send(encoder_.encode(dualeye::mavlink::component_heartbeat(dualeye::mavlink::kMavTypeGcs)));
    ManualControl control;
    control.target = target_;
    control.z = 500;  // neutral: x = y = r = 0, throttle centred
    if (!command.neutral) {
      control.x = axis(command.effort[0]);
      control.y = axis(command.effort[1]);
      control.z = throttle(command.effort[2]);
      control.r = axis(command.effort[3]);
    }
    // A refused datagram is not a failure: a missing link is what ArduSub's own failsafe covers.
    sender_.send(encoder_.encode(control));
    return 0;
  }

 private:
  dualeye::net::UdpSender sender_;
  Encoder encoder_;
  std::uint8_t target_;
  dualeye::mavlink::HeartbeatSchedule heartbeats_;
};

}  // namespace

#define DUALEYE_EXPORT extern "C" __attribute__((visibility("default")))

DUALEYE_EXPORT uint32_t dualeye_plugin_abi_version(void) { return 2; }

DUALEYE_EXPORT void* dualeye_driver_create(const dualeye_thruster*, uint32_t, const char* params) {
  try {
    return new MavlinkDriver(parse_params(params));
  } catch (const std::exception&) {
    return nullptr;
  }
}

DUALEYE_EXPORT int dualeye_driver_send_v2(void* self, const dualeye_driver_command* command) {
  if (!self || !command) return 1;
  try {
    return static_cast<MavlinkDriver*>(self)->send(*command);
  } catch (const std::exception&) {
    return 3;
  }
}

DUALEYE_EXPORT void dualeye_driver_destroy(void* self) { delete static_cast<MavlinkDriver*>(self); }
