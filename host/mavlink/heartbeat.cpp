#include "host/mavlink/heartbeat.hpp"

namespace dualeye::mavlink {

bool HeartbeatSchedule::due(double time_s) {
  if (last_s_ && time_s - *last_s_ < 1.0 && time_s >= *last_s_) return false;
  last_s_ = time_s;
  return true;
}

Heartbeat component_heartbeat(std::uint8_t mav_type) {
  Heartbeat heartbeat;
  heartbeat.type = mav_type;
  heartbeat.autopilot = kMavAutopilotInvalid;
  heartbeat.system_status = kMavStateActive;
  return heartbeat;
}

}  // namespace dualeye::mavlink
