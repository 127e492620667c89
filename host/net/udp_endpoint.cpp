#include "host/net/udp_endpoint.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include <charconv>
#include <cstring>
#include <stdexcept>

#include "host/net/udp_address.hpp"

namespace dualeye::net {

std::string UdpEndpoint::text() const { return host + ":" + std::to_string(port); }

sockaddr_in resolve_ipv4(const std::string& host, std::uint16_t port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr)
    throw std::invalid_argument("cannot resolve '" + host + "': " + gai_strerror(rc));
  sockaddr_in address{};
  std::memcpy(&address, found->ai_addr, sizeof address);
  freeaddrinfo(found);
  address.sin_port = htons(port);
  return address;
}

UdpEndpoint parse_udp_endpoint(const std::string& text) {
  std::string rest = text;
  if (rest.starts_with("udp:")) rest.erase(0, 4);
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
    throw std::invalid_argument(text + ": expected host:port or udp:host:port");
  UdpEndpoint endpoint;
  endpoint.host = rest.substr(0, colon);
  const std::string port_text = rest.substr(colon + 1);
  unsigned long port = 0;
  const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || port < 1 || port > 65535)
    throw std::invalid_argument(text + ": port must be in 1..65535");
  endpoint.port = static_cast<std::uint16_t>(port);
  try {
    resolve_ipv4(endpoint.host, endpoint.port);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(text + ": " + e.what());
  }
  return endpoint;
}

}  // namespace dualeye::net
