#include "host/net/udp_socket.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "host/net/udp_address.hpp"

namespace dualeye::net {
namespace {

std::runtime_error socket_error(const std::string& what, const std::string& address) {
  return std::runtime_error(address + ": " + what + ": " + std::strerror(errno));
}

SocketHandle make_socket(const std::string& address) {
  SocketHandle socket(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (socket.fd() < 0) throw socket_error("cannot make a UDP socket", address);
  return socket;
}

sockaddr_in resolved(const std::string& host, std::uint16_t port, const std::string& address) {
  try {
    return resolve_ipv4(host, port);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(address + ": " + e.what());
  }
}

}  // namespace

SocketHandle& SocketHandle::operator=(SocketHandle&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

SocketHandle::~SocketHandle() {
  if (fd_ >= 0) ::close(fd_);
}

int SocketHandle::release() noexcept { return std::exchange(fd_, -1); }

UdpSender::UdpSender(const UdpEndpoint& endpoint) : socket_(make_socket(endpoint.text())) {
  const std::string name = endpoint.text();
  const sockaddr_in address = resolved(endpoint.host, endpoint.port, name);
  // Non-blocking, so a full buffer is a refused datagram rather than a stalled loop; broadcast allowed, as a
  // topside computer is often reached through the subnet's broadcast address.
  const int flags = ::fcntl(socket_.fd(), F_GETFL);
  if (flags < 0 || ::fcntl(socket_.fd(), F_SETFL, flags | O_NONBLOCK) < 0)
    throw socket_error("cannot make the socket non-blocking", name);
  const int on = 1;
  if (::setsockopt(socket_.fd(), SOL_SOCKET, SO_BROADCAST, &on, sizeof on) < 0)
    throw socket_error("cannot allow broadcast", name);
  // Connected, so the ICMP "port unreachable" of a missing listener comes back as a failed send.
  if (::connect(socket_.fd(), reinterpret_cast<const sockaddr*>(&address), sizeof address) < 0)
    throw socket_error("cannot connect", name);
}

bool UdpSender::send(std::span<const std::uint8_t> datagram) {
  const ssize_t n = ::send(socket_.fd(), datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  const bool ok = n == static_cast<ssize_t>(datagram.size());
  ++(ok ? sent_ : failed_);
  return ok;
}

UdpReceiver::UdpReceiver(std::uint16_t port, const std::string& bind_host)
    : socket_(make_socket(bind_host + ":" + std::to_string(port))) {
  const std::string name = bind_host + ":" + std::to_string(port);
  const sockaddr_in address = resolved(bind_host, port, name);
  if (::bind(socket_.fd(), reinterpret_cast<const sockaddr*>(&address), sizeof address) < 0)
    throw socket_error("cannot bind", name);
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  if (::getsockname(socket_.fd(), reinterpret_cast<sockaddr*>(&bound), &length) < 0)
    throw socket_error("cannot read the bound port", name);
  port_ = ntohs(bound.sin_port);
}

std::optional<std::vector<std::uint8_t>> UdpReceiver::receive(std::chrono::milliseconds timeout) {
  pollfd waiting{socket_.fd(), POLLIN, 0};
  if (::poll(&waiting, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
  std::vector<std::uint8_t> datagram(65536);  // the largest a UDP datagram can be
  const ssize_t n = ::recv(socket_.fd(), datagram.data(), datagram.size(), MSG_DONTWAIT);
  if (n < 0) return std::nullopt;
  datagram.resize(static_cast<std::size_t>(n));
  return datagram;
}

}  // namespace dualeye::net
