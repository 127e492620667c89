#include "engine/model/led_marker.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace dualeye::led {

const char* to_string(LedColour colour) {
  switch (colour) {
    case LedColour::red: return "red";
    case LedColour::green: return "green";
    case LedColour::blue: return "blue";
  }
  return "?";
}

double LedMarker::pair_length_mm(std::size_t pair) const {
  const auto [i, j] = pairs.at(pair);
  return (leds.at(i).position_mm - leds.at(j).position_mm).norm();
}

namespace {

std::string led_name(std::size_t i) { return "leds[" + std::to_string(i) + "]"; }

}  // namespace

void validate(const LedMarker& marker) {
  const std::size_t n = marker.leds.size();
  if (n < 3 || n > static_cast<std::size_t>(kMaxLeds))
    throw std::invalid_argument("leds: " + std::to_string(n) + " lights; a marker has 3 to " +
                                std::to_string(kMaxLeds));
  std::set<std::string> names;
  for (std::size_t i = 0; i < n; ++i) {
    const Led& led = marker.leds[i];
    if (led.name.empty()) throw std::invalid_argument(led_name(i) + ": name is empty");
    if (!names.insert(led.name).second)
      throw std::invalid_argument(led_name(i) + ": name \"" + led.name + "\" is used twice");
    if (!led.position_mm.allFinite() || led.position_mm.norm() > kMaxLedExtentMm)
      throw std::invalid_argument(led_name(i) + ": position_mm is not finite or further than " +
                                  std::to_string(static_cast<int>(kMaxLedExtentMm)) + " mm from the origin");
    if (!std::isfinite(led.diameter_mm) || led.diameter_mm <= 0)
      throw std::invalid_argument(led_name(i) + ": diameter_mm must be a positive number");
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Led &a = marker.leds[i], &b = marker.leds[j];
      if ((a.position_mm - b.position_mm).norm() < 0.5 * (a.diameter_mm + b.diameter_mm))
        throw std::invalid_argument(led_name(i) + " and " + led_name(j) + " overlap");
    }
  if (marker.pairs.empty()) throw std::invalid_argument("pairs: a marker needs at least one pair");
  std::set<std::pair<int, int>> seen;
  for (std::size_t p = 0; p < marker.pairs.size(); ++p) {
    const auto [i, j] = marker.pairs[p];
    const std::string where = "pairs[" + std::to_string(p) + "]";
    if (i < 0 || j < 0 || i >= static_cast<int>(n) || j >= static_cast<int>(n))
      throw std::invalid_argument(where + ": a light index is outside 0.." + std::to_string(n - 1));
    if (i == j) throw std::invalid_argument(where + ": a pair needs two different lights");
    if (!seen.insert({std::min(i, j), std::max(i, j)}).second)
      throw std::invalid_argument(where + ": the pair is listed twice");
  }
}

LedMarker default_led_marker() {
  LedMarker m;
  m.name = "paper-004-five-leds";
  m.leds = {
      {"A", {-200, -60, 0}, LedColour::green, 10},
      {"B", {-100, 0, 0}, LedColour::blue, 10},
      {"C", {0, -90, 0}, LedColour::green, 10},
      {"D", {100, 0, 0}, LedColour::red, 10},
      {"E", {200, -60, 0}, LedColour::green, 10},
  };
  m.pairs = {{0, 1}, {1, 2}, {1, 3}, {2, 3}, {3, 4}};  // AB, BC, BD, CD, DE
  return m;
}

}  // namespace dualeye::led
