#include "tests/fuzz/fuzz_support.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace dualeye::fuzz {
namespace {

std::filesystem::path parent_dir() {
  if (const char* dir = std::getenv("DUALEYE_FUZZ_TMPDIR"); dir && *dir) return dir;
  if (::access("/dev/shm", W_OK) == 0) return "/dev/shm";  // no disk writes for millions of inputs
  if (const char* dir = std::getenv("TMPDIR"); dir && *dir) return dir;
  return "/tmp";
}

struct Scratch {
  std::filesystem::path dir;
  Scratch() : dir(parent_dir() / ("dualeye-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

}  // namespace

const std::filesystem::path& scratch_dir() {
  static const Scratch scratch;  // removed by its destructor at a normal exit (not after a crash)
  return scratch.dir;
}

std::string write_input(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = scratch_dir() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  // The harness's own failure, not the loader's: a plain runtime_error makes the run fail loudly.
  if (!out) throw std::runtime_error(path.string() + ": fuzz harness cannot write its input file");
  return path.string();
}

std::string storage_extension(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return ".yml";
  if (text[first] == '<') return ".xml";
  if (text[first] == '{') return ".json";
  return ".yml";
}

}  // namespace dualeye::fuzz
