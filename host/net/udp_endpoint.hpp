// Where a UDP stream goes: "host:port" as a user writes it in the config (MAVLink tools write "udp:host:port").
#pragma once

#include <cstdint>
#include <string>

namespace dualeye::net {

struct UdpEndpoint {
  std::string host;  // IPv4 dotted quad or a name that resolves (localhost)
  std::uint16_t port = 0;
  std::string text() const;  // "host:port"
};

// Accepts "host:port" and "udp:host:port", port 1..65535, and resolves the host now, so that a bad address stops
// the program at start-up rather than at the first datagram. Throws std::invalid_argument whose message starts
// with `text` ("127.0.0.1:99999: port must be in 1..65535"); callers prefix the config key.
UdpEndpoint parse_udp_endpoint(const std::string& text);

}  // namespace dualeye::net
