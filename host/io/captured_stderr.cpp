#include "host/io/captured_stderr.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace dualeye {
namespace {

std::mutex& capture_mutex() {
  static std::mutex mutex;
  return mutex;
}

void flush_all() {
  std::cerr.flush();
  std::fflush(stderr);
}

// One temporary file for the process, emptied at each capture: a capture runs around every frame a source
// decodes, and making and unlinking a file each time would cost two filesystem calls per frame.
int capture_file() {
  static const int file = [] {
    std::error_code error;
    std::filesystem::path folder = std::filesystem::temp_directory_path(error);
    if (error) folder = "/tmp";
    std::string name = (folder / "dualeye-stderr-XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd >= 0) ::unlink(name.c_str());
    return fd;
  }();
  return file;
}

}  // namespace

CapturedStderr::CapturedStderr() : lock_(capture_mutex()) {
  flush_all();
  file_ = capture_file();
  // Without a file nothing is captured: the library's lines then show, which is no worse than before.
  if (file_ < 0 || ::ftruncate(file_, 0) != 0 || ::lseek(file_, 0, SEEK_SET) != 0) {
    file_ = -1;
    return;
  }
  saved_ = ::dup(STDERR_FILENO);
  if (saved_ < 0 || ::dup2(file_, STDERR_FILENO) < 0) {
    if (saved_ >= 0) ::close(saved_);
    saved_ = -1;
  }
}

CapturedStderr::~CapturedStderr() {
  flush_all();
  if (saved_ >= 0) {
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
}

std::string CapturedStderr::first_line() {
  flush_all();
  if (file_ < 0) return {};
  std::string text;
  char buffer[512];
  for (off_t at = 0; text.size() < 4096;) {
    const ssize_t n = ::pread(file_, buffer, sizeof buffer, at);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    at += n;
  }
  std::size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos) return {};
  const std::size_t end = text.find_first_of("\r\n", start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

}  // namespace dualeye
