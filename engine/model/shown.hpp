// A number as error messages show it: shortest form ("0.6", "1e+07"), not std::to_string's six decimals.
#pragma once

#include <sstream>
#include <string>

namespace dualeye {

inline std::string shown(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace dualeye
