#include "host/io/output_dir.hpp"

#include "dualeye/errors.hpp"

namespace dualeye {

std::filesystem::path make_output_dir(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError(dir.string() + ": cannot create folder: " + error.message());
  return dir;
}

}  // namespace dualeye
