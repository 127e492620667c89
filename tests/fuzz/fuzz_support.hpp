// Shared by the fuzz targets (fuzz_*.cpp): each is one LLVMFuzzerTestOneInput that writes the input bytes to a
// file the loader reads, and treats the loader's two user-facing errors as the expected end of a bad input.
// Anything else (another exception, a signal, a sanitizer report) escapes, so libFuzzer, or replay_main.cpp
// under ctest, reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "dualeye/errors.hpp"

namespace dualeye::fuzz {

// A folder of this process's own (/dev/shm/dualeye-fuzz-<pid>, or under $TMPDIR when /dev/shm is not
// writable), made on first use and removed at exit; DUALEYE_FUZZ_TMPDIR replaces the parent folder.
const std::filesystem::path& scratch_dir();

// Writes the bytes to scratch_dir()/name (folders made as needed) and returns the path.
std::string write_input(const std::string& name, std::string_view bytes);

inline std::string_view bytes_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The extension OpenCV's FileStorage would pick for this text: XML when it starts with '<', JSON with '{',
// else YAML (leading whitespace and a UTF-8 byte order mark skipped).
std::string storage_extension(std::string_view text);

// Runs f; UsageError and InputError are the expected outcome of bad input and end the run quietly.
template <typename F>
void expect_bad_input(F&& f) {
  try {
    f();
  } catch (const UsageError&) {
  } catch (const InputError&) {
  }
}

}  // namespace dualeye::fuzz
