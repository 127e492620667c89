// Optional keys: each setter leaves the default in place when the key is absent, so every key of a config file
// is optional; a present key must read as its type (the error names file and key).
#pragma once

#include <array>
#include <concepts>
#include <string>
#include <utility>

#include "host/files/yaml_field.hpp"

namespace dualeye {

inline void set(const YamlField& field, double& value) {
  if (field.present()) value = field.number();
}

template <std::size_t N>
void set(const YamlField& field, std::array<double, N>& values) {
  if (field.present()) values = field.numbers<N>();
}

inline void set(const YamlField& field, std::string& value) {
  if (field.present()) value = field.text();
}

inline void set(const YamlField& field, bool& value) {
  if (field.present()) value = field.boolean();
}

template <std::integral T>
  requires(!std::same_as<T, bool>)
void set(const YamlField& field, T& value) {
  if (!field.present()) return;
  const long long read = field.integer();
  if (!std::in_range<T>(read)) field.fail("integer " + std::to_string(read) + " out of range");
  value = static_cast<T>(read);
}

}  // namespace dualeye
