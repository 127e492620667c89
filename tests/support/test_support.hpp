// Shared test plumbing: scratch folders and running the dualeye binary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dualeye::test {

// A fresh folder under the system temp dir, removed when the object dies.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs the built `dualeye` binary with the given argument string (shell-quoted by the caller); with a
// timeout, a run still going after `timeout_s` is killed and its exit code is 124 or 137.
CommandResult run_dualeye(const std::string& args);
CommandResult run_dualeye(const std::string& args, int timeout_s);

// The source folder tests/ (its data/ holds checked-in inputs).
std::filesystem::path tests_dir();

// A failed run through the binary: exit code `code` and exactly one "dualeye: " line on stderr (progress lines
// may precede it), which contains `named` (the option, key, file or frame it must name).
void expect_failure(const CommandResult& r, int code, const std::string& named);

void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);

}  // namespace dualeye::test
