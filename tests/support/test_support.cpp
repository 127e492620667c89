#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace dualeye::test {

ScratchDir::ScratchDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("dualeye-" + tag + "-" + std::to_string(rd()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void expect_failure(const CommandResult& r, int code, const std::string& named) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  std::istringstream lines(r.err);
  std::vector<std::string> errors;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("dualeye: ", 0) == 0) errors.push_back(line);
  ASSERT_EQ(errors.size(), 1u) << "one error line in: " << r.err;
  EXPECT_NE(errors[0].find(named), std::string::npos) << "message: " << errors[0];
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_dualeye(const std::string& args) { return run_dualeye(args, 0); }

CommandResult run_dualeye(const std::string& args, int timeout_s) {
  ScratchDir capture("capture");
  const std::string out = capture / "stdout", err = capture / "stderr";
  const std::string limit = timeout_s > 0 ? "timeout -k 5 " + std::to_string(timeout_s) + " " : "";
  const std::string command = limit + "'" + DUALEYE_BINARY + "' " + args + " >'" + out + "' 2>'" + err +
                              "' </dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

// __FILE__ is relative to the build folder under Ninja (where the binary is built), absolute under Make.
std::filesystem::path tests_dir() {
  const std::filesystem::path file(__FILE__);
  const auto absolute = file.is_relative() ? std::filesystem::path(DUALEYE_BINARY).parent_path() / file : file;
  return absolute.parent_path().parent_path();  // support/ -> tests/
}

}  // namespace dualeye::test
