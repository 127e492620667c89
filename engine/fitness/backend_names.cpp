#include "engine/fitness/backend.hpp"

namespace dualeye {

const std::vector<std::string>& backend_names() {
  static const std::vector<std::string> names = {"auto", "cpu", "reference", "simd", "vulkan"};
  return names;
}

}  // namespace dualeye
