// The one piece of JSON writing the outputs share: a string literal with quotes and backslashes escaped and
// control characters dropped (names and reasons never carry them on purpose).
#pragma once

#include <string>

namespace dualeye {

inline std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

}  // namespace dualeye
