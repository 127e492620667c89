#include "host/servo/stop_signal.hpp"

#include <csignal>

namespace dualeye::servo {
namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch a lock-free atomic");

extern "C" void on_stop_signal(int signal) { requested.store(signal); }

}  // namespace

const std::atomic<int>& stop_on_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return requested;
}

}  // namespace dualeye::servo
