// Numbers as the YAML writers write them: the shortest text that reads back to the same double, so a saved file
// loads bit-identical and stays legible. Shared by the sphere and LED marker writers.
#pragma once

#include <charconv>
#include <string>

namespace dualeye {

inline std::string exact_number(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

}  // namespace dualeye
