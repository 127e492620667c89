#include "host/files/marker_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "dualeye/errors.hpp"
#include "host/files/yaml_field.hpp"
#include "host/files/yaml_number.hpp"

#include "engine/model/shown.hpp"

namespace dualeye {
namespace {

double number_in(const YamlField& field, double lo, double hi) {
  const double value = field.number();
  if (value < lo || value > hi) field.fail("must be in [" + shown(lo) + ", " + shown(hi) + "], got " + shown(value));
  return value;
}

HueClass read_hue_class(const YamlField& field, const std::string& name) {
  field.allow_only({"hue_deg", "sat_min", "val_min"});
  const YamlField hue = field["hue_deg"];
  if (hue.sequence_size() != 2) hue.fail("expected [lo, hi] in degrees");
  HueClass hue_class;
  hue_class.name = name;
  hue_class.hue_lo_deg = number_in(hue[0], 0, 360);
  hue_class.hue_hi_deg = number_in(hue[1], 0, 360);
  hue_class.sat_min = number_in(field["sat_min"], 0, 1);
  hue_class.val_min = number_in(field["val_min"], 0, 1);
  return hue_class;
}

int class_index(const std::vector<HueClass>& classes, const std::string& name) {
  const auto found = std::find_if(classes.begin(), classes.end(), [&](const HueClass& c) { return c.name == name; });
  return found == classes.end() ? -1 : static_cast<int>(found - classes.begin());
}

// The built-ins, each replaced by the file's class of the same name; the file's new classes follow.
std::vector<HueClass> read_classes(const YamlField& colors) {
  std::vector<HueClass> classes = builtin_hue_classes();
  for (const std::string& name : colors.keys()) {
    const HueClass hue_class = read_hue_class(colors[name], name);
    const int index = class_index(classes, name);
    if (index < 0)
      classes.push_back(hue_class);
    else
      classes[index] = hue_class;
  }
  return classes;
}

std::string class_names(const std::vector<HueClass>& classes) {
  std::string names;
  for (const HueClass& c : classes) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

Sphere read_sphere(const YamlField& field, const std::vector<HueClass>& classes) {
  field.allow_only({"color", "diameter_mm", "center_mm"});
  Sphere sphere;
  sphere.color = field["color"].text();
  sphere.class_index = class_index(classes, sphere.color);
  if (sphere.class_index < 0)
    field["color"].fail("unknown colour '" + sphere.color + "' (known: " + class_names(classes) + ")");
  sphere.diameter_mm = field["diameter_mm"].number();
  if (!(sphere.diameter_mm > 0)) field["diameter_mm"].fail("must be > 0, got " + shown(sphere.diameter_mm));
  const auto center = field["center_mm"].numbers<3>();
  sphere.center_marker_mm = {center[0], center[1], center[2]};
  return sphere;
}

}  // namespace

Marker load_marker(const std::string& path) {
  const YamlField root = YamlField::load_file(path);
  root.allow_only({"name", "spheres", "colors"});
  Marker marker;
  if (root["name"].present()) marker.name = root["name"].text();
  marker.classes = read_classes(root["colors"]);
  const YamlField spheres = root["spheres"];
  const std::size_t count = spheres.sequence_size();
  if (count < 2) spheres.fail("expected two or more spheres, got " + std::to_string(count));
  if (count > static_cast<std::size_t>(kMaxSpheres))
    spheres.fail("expected at most " + std::to_string(kMaxSpheres) + " spheres, got " + std::to_string(count));
  for (std::size_t i = 0; i < count; ++i) marker.spheres.push_back(read_sphere(spheres[i], marker.classes));
  try {
    validate(marker);  // the geometry: sizes, extent, spheres apart
  } catch (const std::invalid_argument& e) {
    throw UsageError(path + ": " + e.what());
  }
  return marker;
}

void save_marker(const Marker& marker, const std::string& path) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << marker.name;
  out << YAML::Key << "spheres" << YAML::Value << YAML::BeginSeq;
  for (const Sphere& s : marker.spheres) {
    out << YAML::BeginMap << YAML::Key << "color" << YAML::Value << s.color;
    out << YAML::Key << "diameter_mm" << YAML::Value << exact_number(s.diameter_mm);
    out << YAML::Key << "center_mm" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int k = 0; k < 3; ++k) out << exact_number(s.center_marker_mm[k]);
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "colors" << YAML::Value << YAML::BeginMap;
  for (const HueClass& c : marker.classes) {
    out << YAML::Key << c.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "hue_deg" << YAML::Value << YAML::BeginSeq << exact_number(c.hue_lo_deg)
        << exact_number(c.hue_hi_deg) << YAML::EndSeq;
    out << YAML::Key << "sat_min" << YAML::Value << exact_number(c.sat_min);
    out << YAML::Key << "val_min" << YAML::Value << exact_number(c.val_min) << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  std::ofstream file(path);
  if (!(file << out.c_str() << '\n')) throw InputError(path + ": cannot write");
}

}  // namespace dualeye
