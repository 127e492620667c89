// Datagram sockets on IPv4, owned (RAII, movable, not copyable): a sender that never blocks or throws once made,
// for streams whose receiver may come and go (a MAVLink vehicle, a plot tool), and a receiver for tests and tools.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/net/udp_endpoint.hpp"

namespace dualeye::net {

// An owned file descriptor, closed on destruction; -1 when empty (moved from).
class SocketHandle {
 public:
  explicit SocketHandle(int fd = -1) : fd_(fd) {}
  SocketHandle(SocketHandle&& other) noexcept : fd_(other.release()) {}
  SocketHandle& operator=(SocketHandle&& other) noexcept;
  SocketHandle(const SocketHandle&) = delete;
  SocketHandle& operator=(const SocketHandle&) = delete;
  ~SocketHandle();
  int fd() const { return fd_; }

 private:
  int release() noexcept;
  int fd_;
};

class UdpSender {
 public:
  // Throws std::runtime_error naming the endpoint and the system's reason when no socket can be made for it.
  explicit UdpSender(const UdpEndpoint& endpoint);
  // One datagram. False when the OS refused it (no listener yet, buffer full, network down): never throws,
  // never blocks, so a missing receiver cannot stall the caller's loop.
  bool send(std::span<const std::uint8_t> datagram);
  std::uint64_t sent() const { return sent_; }
  std::uint64_t failed() const { return failed_; }

 private:
  SocketHandle socket_;
  std::uint64_t sent_ = 0;
  std::uint64_t failed_ = 0;
};

class UdpReceiver {
 public:
  // port 0 takes a free port (see port()). Throws std::runtime_error naming the address and the reason.
  explicit UdpReceiver(std::uint16_t port = 0, const std::string& bind_host = "127.0.0.1");
  std::uint16_t port() const { return port_; }
  // The next datagram, or nothing when none arrives within `timeout`.
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout);

 private:
  SocketHandle socket_;
  std::uint16_t port_ = 0;
};

}  // namespace dualeye::net
