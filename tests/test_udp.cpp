// UDP endpoints and sockets on 127.0.0.1: parsing and resolving what a user writes, datagrams through real
// sockets, a sender that neither blocks nor throws when nobody listens, and the named errors.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "host/net/udp_endpoint.hpp"
#include "host/net/udp_socket.hpp"

namespace dualeye::net {
namespace {

using namespace std::chrono_literals;

std::string invalid_message(const std::string& text) {
  try {
    parse_udp_endpoint(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(UdpEndpoint, ParsesHostPortAndTheUdpPrefix) {
  UdpEndpoint e = parse_udp_endpoint("127.0.0.1:14550");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 14550);
  EXPECT_EQ(e.text(), "127.0.0.1:14550");
  e = parse_udp_endpoint("udp:192.168.2.1:14550");
  EXPECT_EQ(e.host, "192.168.2.1");
  EXPECT_EQ(e.port, 14550);
  e = parse_udp_endpoint("localhost:1");
  EXPECT_EQ(e.host, "localhost");
  EXPECT_EQ(e.port, 1);
  EXPECT_EQ(parse_udp_endpoint("0.0.0.0:65535").port, 65535);
}

TEST(UdpEndpoint, BadTextIsRefusedStartingWithTheText) {
  EXPECT_EQ(invalid_message("127.0.0.1:99999"), "127.0.0.1:99999: port must be in 1..65535");
  EXPECT_EQ(invalid_message("127.0.0.1:0"), "127.0.0.1:0: port must be in 1..65535");
  EXPECT_EQ(invalid_message("127.0.0.1:14x"), "127.0.0.1:14x: port must be in 1..65535");
  EXPECT_EQ(invalid_message("127.0.0.1:-5"), "127.0.0.1:-5: port must be in 1..65535");
  for (const std::string text : {"127.0.0.1", "", ":14550", "127.0.0.1:", "udp:"})
    EXPECT_EQ(invalid_message(text), text + ": expected host:port or udp:host:port");
  // Resolved at parse time: a host that does not resolve is an error now, not at the first datagram.
  const std::string bad = invalid_message("no-such-host.invalid:14550");
  EXPECT_EQ(bad.rfind("no-such-host.invalid:14550: cannot resolve 'no-such-host.invalid'", 0), 0u) << bad;
  EXPECT_EQ(invalid_message("300.1.1.1:14550").rfind("300.1.1.1:14550: cannot resolve", 0), 0u);
}

TEST(UdpSocket, DatagramsArriveWholeAndInOrder) {
  UdpReceiver receiver;
  ASSERT_NE(receiver.port(), 0);
  UdpSender sender(parse_udp_endpoint("127.0.0.1:" + std::to_string(receiver.port())));
  std::vector<std::vector<std::uint8_t>> sent;
  for (int i = 0; i < 20; ++i) {
    std::vector<std::uint8_t> d(static_cast<std::size_t>(1 + 13 * i));
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = static_cast<std::uint8_t>(i * 7 + k);
    ASSERT_TRUE(sender.send(d));
    sent.push_back(d);
  }
  EXPECT_EQ(sender.sent(), 20u);
  EXPECT_EQ(sender.failed(), 0u);
  for (const auto& d : sent) {
    const auto got = receiver.receive(2000ms);
    ASSERT_TRUE(got);
    EXPECT_EQ(*got, d);
  }
  // Nothing more: the wait ends with nothing after the timeout.
  const auto before = std::chrono::steady_clock::now();
  EXPECT_FALSE(receiver.receive(50ms));
  EXPECT_GE(std::chrono::steady_clock::now() - before, 40ms);
}

TEST(UdpSocket, SocketsMoveAndTheMovedOneStillWorks) {
  UdpReceiver first;
  const std::uint16_t port = first.port();
  UdpReceiver receiver = std::move(first);
  EXPECT_EQ(receiver.port(), port);
  UdpSender a(parse_udp_endpoint("localhost:" + std::to_string(port)));
  UdpSender sender = std::move(a);
  const std::vector<std::uint8_t> d{1, 2, 3};
  EXPECT_TRUE(sender.send(d));
  const auto got = receiver.receive(2000ms);
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, d);
}

TEST(UdpSocket, NoListenerIsCountedNeverThrownOrWaitedFor) {
  std::uint16_t port = 0;
  {
    UdpReceiver gone;  // a port that was free a moment ago and has no listener now
    port = gone.port();
  }
  UdpSender sender(parse_udp_endpoint("127.0.0.1:" + std::to_string(port)));
  const std::vector<std::uint8_t> d(64, 0xAB);
  const auto before = std::chrono::steady_clock::now();
  for (int i = 0; i < 10; ++i) {
    sender.send(d);
    std::this_thread::sleep_for(1ms);  // lets the loopback's "port unreachable" come back
  }
  EXPECT_LT(std::chrono::steady_clock::now() - before, 5s);  // a generous bound: it never blocks
  EXPECT_EQ(sender.sent() + sender.failed(), 10u);
  EXPECT_GE(sender.failed(), 1u);  // the refusals came back as failed sends
}

TEST(UdpSocket, APortInUseNamesTheAddress) {
  UdpReceiver taken;
  const std::string address = "127.0.0.1:" + std::to_string(taken.port());
  try {
    UdpReceiver again(taken.port());
    FAIL() << "bound a port in use";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(address + ": cannot bind: ", 0), 0u) << message;
    EXPECT_NE(message.find("in use"), std::string::npos) << message;  // strerror(EADDRINUSE)
  }
  EXPECT_THROW(UdpReceiver(0, "no-such-host.invalid"), std::runtime_error);
  EXPECT_THROW(UdpSender(UdpEndpoint{"no-such-host.invalid", 14550}), std::runtime_error);
}

}  // namespace
}  // namespace dualeye::net
