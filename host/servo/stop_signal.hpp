// SIGINT and SIGTERM as a stop request the live loop polls, so the vehicle gets its neutral command before the
// program exits (0) instead of dying between two commands.
#pragma once

#include <atomic>

namespace dualeye::servo {

// Installs the handlers (once) and returns the flag: 0 until a signal came, then its number.
const std::atomic<int>& stop_on_signals();

}  // namespace dualeye::servo
