#include "host/hil/command_socket.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dualeye/control.hpp"
#include "dualeye/errors.hpp"

namespace dualeye::hil {
namespace {

// A cursor over the datagram: the few tokens of the one JSON shape accepted.
struct Reader {
  std::string_view text;
  void skip_space() {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t' || text.front() == '\n' || text.front() == '\r'))
      text.remove_prefix(1);
  }
  bool take(std::string_view token) {
    skip_space();
    if (!text.starts_with(token)) return false;
    text.remove_prefix(token.size());
    return true;
  }
  std::optional<double> number() {
    skip_space();
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || !std::isfinite(value)) return std::nullopt;
    text.remove_prefix(static_cast<std::size_t>(end - text.data()));
    return value;
  }
};

bool read_volts(Reader& in, std::vector<double>& volts) {
  if (!in.take("[")) return false;
  if (in.take("]")) return true;
  do {
    const std::optional<double> v = in.number();
    if (!v) return false;
    volts.push_back(*v);
  } while (in.take(","));
  return in.take("]");
}

}  // namespace

std::optional<ThrusterCommand> parse_command(std::string_view datagram) {
  Reader in{datagram};
  ThrusterCommand command;
  bool have_time = false, have_volts = false;
  if (!in.take("{")) return std::nullopt;
  do {
    if (in.take("\"time_s\"") && in.take(":") && !have_time) {
      const std::optional<double> t = in.number();
      if (!t) return std::nullopt;
      command.time_s = *t;
      have_time = true;
    } else if (in.take("\"volts\"") && in.take(":") && !have_volts) {
      if (!read_volts(in, command.volts)) return std::nullopt;
      have_volts = true;
    } else {
      return std::nullopt;
    }
  } while (in.take(","));
  if (!in.take("}") || !have_time || !have_volts) return std::nullopt;
  in.skip_space();
  if (!in.text.empty()) return std::nullopt;
  return command;
}

// Every IPv4 interface, so that servo may run on another machine than the simulated vehicle.
CommandSocket::CommandSocket(int port) : socket_(open(port)) {}

net::UdpReceiver CommandSocket::open(int port) {
  try {
    return net::UdpReceiver(static_cast<std::uint16_t>(port), "0.0.0.0");
  } catch (const std::runtime_error& e) {
    throw InputError("hil: --command-port " + std::to_string(port) + ": " + e.what());
  }
}

CommandBatch CommandSocket::drain(std::size_t thrusters) {
  CommandBatch batch;
  while (const std::optional<std::vector<std::uint8_t>> datagram = socket_.receive(std::chrono::milliseconds(0))) {
    std::optional<ThrusterCommand> command =
        parse_command({reinterpret_cast<const char*>(datagram->data()), datagram->size()});
    const bool usable = command && command->volts.size() == thrusters &&
                        std::all_of(command->volts.begin(), command->volts.end(),
                                    [](double v) { return v >= 0 && v <= kMaxVolts; });
    if (!usable) {
      ++batch.rejected;
      continue;
    }
    ++batch.received;
    batch.latest = std::move(command);
  }
  return batch;
}

}  // namespace dualeye::hil
