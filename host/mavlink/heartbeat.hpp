// The HEARTBEAT a dualeye component sends once a second of its own clock (the frame or command time, so a replay
// sends what the live run sent), which tells ArduSub and ground stations the sender is there.
#pragma once

#include <cstdint>
#include <optional>

#include "host/mavlink/messages.hpp"

namespace dualeye::mavlink {

class HeartbeatSchedule {
 public:
  // True on the first call and whenever 1 s or more of time_s has passed since the last true; a clock that went
  // back (a replay restarted) restarts the schedule.
  bool due(double time_s);

 private:
  std::optional<double> last_s_;
};

// A component that is not a flight controller (MAV_AUTOPILOT_INVALID), active, of the given MAV_TYPE.
Heartbeat component_heartbeat(std::uint8_t mav_type);

}  // namespace dualeye::mavlink
