#include "host/files/config_reader.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace dualeye {
namespace {

// `map` is the section at `prefix` ("" for the root, "ga", "rig.T_H_cam").
void read_section(const YamlField& map, const std::string& prefix, std::span<const KeyBinding> bindings) {
  const std::vector<std::string> names = map.keys();
  for (auto name = names.begin(); name != names.end(); ++name) {
    const std::string dotted = prefix.empty() ? *name : prefix + "." + *name;
    const YamlField field = map[*name];
    // yaml-cpp keeps the first of two equal keys: the second would be ignored without a word.
    if (std::find(names.begin(), name, *name) != name) field.fail("written twice");
    const auto exact = std::find_if(bindings.begin(), bindings.end(),
                                    [&](const KeyBinding& b) { return b.name == dotted; });
    if (exact != bindings.end()) {
      if (field.present()) exact->read(field);
      continue;
    }
    const std::string section = dotted + ".";
    if (std::none_of(bindings.begin(), bindings.end(),
                     [&](const KeyBinding& b) { return b.name.starts_with(section); }))
      field.fail("unknown key");
    read_section(field, dotted, bindings);
  }
}

}  // namespace

void read_keys(const YamlField& root, std::span<const KeyBinding> bindings) { read_section(root, "", bindings); }

}  // namespace dualeye
