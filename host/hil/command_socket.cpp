#include "host/hil/command_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

#include "dualeye/control.hpp"
#include "host/io/errors.hpp"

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

CommandSocket::CommandSocket(int port) {
  const auto failed = [port](const char* what) {
    return InputError("hil: --command-port " + std::to_string(port) + ": cannot " + what + ": " +
                      std::strerror(errno));
  };
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw failed("open a UDP socket");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const InputError error = failed("bind");
    close(fd_);
    throw error;
  }
}

CommandSocket::~CommandSocket() { close(fd_); }

CommandBatch CommandSocket::drain(std::size_t thrusters) {
  CommandBatch batch;
  std::array<char, 65536> buffer;
  for (;;) {
    const ssize_t got = recv(fd_, buffer.data(), buffer.size(), 0);
    if (got < 0) break;  // EAGAIN: nothing more waiting (any other error: nothing readable either)
    std::optional<ThrusterCommand> command = parse_command({buffer.data(), static_cast<std::size_t>(got)});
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
