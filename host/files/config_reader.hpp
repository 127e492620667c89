// Reads a config file through the engine's key tables (engine/model/config_key.hpp): every key the tables
// name is read with its type, absent keys keep the value already there, and any other key is "unknown key".
#pragma once

#include <concepts>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "engine/model/config_key.hpp"
#include "host/files/yaml_field.hpp"
#include "host/files/yaml_set.hpp"

namespace dualeye {

// One key of a table tied to the object it writes.
struct KeyBinding {
  std::string_view name;  // dotted
  std::function<void(const YamlField&)> read;  // called only when the key is present
};

template <class Root>
void read_value(const config::Key<Root>& key, Root& root, const YamlField& field) {
  std::visit(
      [&](const auto& access) {
        auto& value = access.get(root);
        using T = std::remove_cvref_t<decltype(value)>;
        if constexpr (std::integral<T> && !std::same_as<T, bool>) {
          if (!key.rule.zero_word.empty() && field.is_text(key.rule.zero_word)) {
            value = 0;
            return;
          }
        }
        set(field, value);
      },
      key.value);
}

// Appends one binding per key; keys and root must outlive the bindings.
template <class Root>
void bind(std::vector<KeyBinding>& bindings, std::span<const config::Key<Root>> keys, Root& root) {
  for (const config::Key<Root>& key : keys)
    bindings.push_back({key.name, [&key, &root](const YamlField& field) { read_value(key, root, field); }});
}

// Every key under `root`, in file order. UsageError "<file>: ga.populaton: unknown key" for a key no binding
// names (nor any binding below it), "<file>: ga: written twice" for a repeated key, or the typed read's error.
void read_keys(const YamlField& root, std::span<const KeyBinding> bindings);

}  // namespace dualeye
