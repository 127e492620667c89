// The two kinds of user-facing failure, mapped to the contract's exit codes by the CLI. The message is the one
// line printed on stderr: it names the file, key, value or frame.
#pragma once

#include <stdexcept>

namespace dualeye {

// Exit code 2: bad usage, config, marker or calibration.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Exit code 3: unreadable or inconsistent input (a frame missing, sizes differ, a source that will not open).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace dualeye
