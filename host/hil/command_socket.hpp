// Thruster commands into `dualeye hil`: the JSON lines plugins/udp_driver sends, one per datagram,
// {"time_s":12.366667,"volts":[2.5,2.31,2.5,2.74]}, received on a UDP port without blocking the frame loop.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "host/net/udp_socket.hpp"

namespace dualeye::hil {

struct ThrusterCommand {
  double time_s = 0;
  std::vector<double> volts;
};

// One datagram's command; nullopt when it is not one: not that JSON shape, a number that does not parse, or a
// volt that is not finite. Keys in either order, spaces allowed between tokens.
std::optional<ThrusterCommand> parse_command(std::string_view datagram);

// What arrived since the last drain.
struct CommandBatch {
  std::optional<ThrusterCommand> latest;  // the newest usable command, if any came
  int received = 0;  // usable commands
  int rejected = 0;  // datagrams that were not a usable command
};

class CommandSocket {
 public:
  // Binds UDP port `port` on every IPv4 interface; InputError "hil: --command-port P: cannot bind: <why>".
  explicit CommandSocket(int port);

  // Every datagram waiting now; never blocks. A command whose volt count is not `thrusters`, or whose volts
  // leave 0..5 V, is rejected: the vehicle must not guess what a malformed command meant.
  CommandBatch drain(std::size_t thrusters);

 private:
  static net::UdpReceiver open(int port);
  net::UdpReceiver socket_;
};

}  // namespace dualeye::hil
