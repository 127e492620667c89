// A program run beside the test (`dualeye hil`, `dualeye servo`): started with arguments, its stdout and stderr
// captured to files, waited for with a timeout, sent signals. Killed and reaped if the test lets go of it early,
// so a failed assertion never leaves a process behind holding a port.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace dualeye::test {

class BackgroundProcess {
 public:
  // Starts `program` (a path) with `args`, stdin from /dev/null; throws std::runtime_error when it cannot.
  BackgroundProcess(const std::string& program, const std::vector<std::string>& args);
  ~BackgroundProcess();  // SIGKILL and reap, when still running
  BackgroundProcess(const BackgroundProcess&) = delete;
  BackgroundProcess& operator=(const BackgroundProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void signal(int signal_number);  // nothing when it has already exited
  // Its exit code (128 + the signal when a signal ended it), or nullopt when it is still running after
  // timeout_s.
  std::optional<int> wait(double timeout_s);
  // What it wrote so far.
  std::string out() const;
  std::string err() const;

 private:
  void reaped(int status);

  ScratchDir capture_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace dualeye::test
