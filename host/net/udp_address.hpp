// An endpoint resolved to the IPv4 socket address the system calls take.
#pragma once

#include <netinet/in.h>

#include <string>

#include "host/net/udp_endpoint.hpp"

namespace dualeye::net {

// Throws std::invalid_argument "cannot resolve '<host>': <reason>" (callers say which endpoint).
sockaddr_in resolve_ipv4(const std::string& host, std::uint16_t port);

}  // namespace dualeye::net
