#include "host/files/led_marker_file.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "dualeye/errors.hpp"
#include "host/files/yaml_field.hpp"
#include "host/files/yaml_number.hpp"

namespace dualeye {
namespace {

constexpr std::array<led::LedColour, 3> kColours{led::LedColour::red, led::LedColour::green, led::LedColour::blue};

led::LedColour read_colour(const YamlField& field) {
  const std::string word = field.text();
  for (const led::LedColour colour : kColours)
    if (word == led::to_string(colour)) return colour;
  field.fail("unknown colour '" + word + "' (red, green or blue)");
}

led::Led read_led(const YamlField& field) {
  field.allow_only({"name", "color", "diameter_mm", "position_mm"});
  led::Led light;
  light.name = field["name"].text();
  light.colour = read_colour(field["color"]);
  light.diameter_mm = field["diameter_mm"].number();
  const auto p = field["position_mm"].numbers<3>();
  light.position_mm = {p[0], p[1], p[2]};
  return light;
}

int index_of(const std::vector<led::Led>& leds, const YamlField& name) {
  const std::string text = name.text();
  const auto found = std::find_if(leds.begin(), leds.end(), [&](const led::Led& l) { return l.name == text; });
  if (found == leds.end()) name.fail("no light named '" + text + "' in leds");
  return static_cast<int>(found - leds.begin());
}

}  // namespace

led::LedMarker load_led_marker(const std::string& path) {
  const YamlField root = YamlField::load_file(path);
  root.allow_only({"name", "leds", "pairs"});
  led::LedMarker marker;
  if (root["name"].present()) marker.name = root["name"].text();
  const YamlField leds = root["leds"];
  const std::size_t count = leds.sequence_size();
  // Bounded before reading, so a file of a million lights is refused without building them.
  if (count > static_cast<std::size_t>(led::kMaxLeds))
    leds.fail("expected at most " + std::to_string(led::kMaxLeds) + " lights, got " + std::to_string(count));
  for (std::size_t i = 0; i < count; ++i) {
    marker.leds.push_back(read_led(leds[i]));
    // Here rather than in validate(): the pairs below name lights, and a name used twice would name either.
    const std::string& name = marker.leds.back().name;
    if (std::count_if(marker.leds.begin(), marker.leds.end(), [&](const led::Led& l) { return l.name == name; }) > 1)
      leds[i]["name"].fail("\"" + name + "\" is used twice");
  }
  const YamlField pairs = root["pairs"];
  const std::size_t pair_count = pairs.sequence_size();
  if (pair_count > static_cast<std::size_t>(led::kMaxLeds * led::kMaxLeds))
    pairs.fail("expected at most " + std::to_string(led::kMaxLeds * led::kMaxLeds) + " pairs");
  for (std::size_t p = 0; p < pair_count; ++p) {
    const YamlField pair = pairs[p];
    if (pair.sequence_size() != 2) pair.fail("expected two light names, [A, B]");
    marker.pairs.emplace_back(index_of(marker.leds, pair[0]), index_of(marker.leds, pair[1]));
  }
  try {
    led::validate(marker);
  } catch (const std::invalid_argument& e) {
    throw UsageError(path + ": " + e.what());
  }
  return marker;
}

void save_led_marker(const led::LedMarker& marker, const std::string& path) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << marker.name;
  out << YAML::Key << "leds" << YAML::Value << YAML::BeginSeq;
  for (const led::Led& l : marker.leds) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << l.name;
    out << YAML::Key << "color" << YAML::Value << led::to_string(l.colour);
    out << YAML::Key << "diameter_mm" << YAML::Value << exact_number(l.diameter_mm);
    out << YAML::Key << "position_mm" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int k = 0; k < 3; ++k) out << exact_number(l.position_mm[k]);
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "pairs" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& [i, j] : marker.pairs)
    out << YAML::Flow << YAML::BeginSeq << marker.leds.at(i).name << marker.leds.at(j).name << YAML::EndSeq;
  out << YAML::EndSeq << YAML::EndMap;
  std::ofstream file(path);
  if (!(file << out.c_str() << '\n')) throw InputError(path + ": cannot write");
}

}  // namespace dualeye
