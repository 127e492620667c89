// One config key, written once: its dotted name, where it lives in its struct, its allowed values and its
// one-line meaning. A table of these per struct drives validate() (here, no YAML), the config file reader
// (host/files/config_reader.hpp) and docs/config.md's key tables (host/io/config_doc.hpp).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "engine/model/shown.hpp"

namespace dualeye::config {

// Allowed interval of a number, an integer or each number of a list. Unbounded sides are infinite.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
};
constexpr Bounds at_least(double lo) { return {.lo = lo}; }
constexpr Bounds above(double lo) { return {.lo = lo, .lo_open = true}; }
constexpr Bounds closed(double lo, double hi) { return {.lo = lo, .hi = hi}; }
constexpr Bounds open(double lo, double hi) { return {.lo = lo, .hi = hi, .lo_open = true, .hi_open = true}; }
constexpr Bounds open_closed(double lo, double hi) { return {.lo = lo, .hi = hi, .lo_open = true}; }
constexpr Bounds closed_open(double lo, double hi) { return {.lo = lo, .hi = hi, .hi_open = true}; }

// NaN is never within.
bool within(const Bounds& bounds, double value);
// "in (0, 1)", "in 2..16" (integers), ">= 4", "> 0"; unbounded: "finite" (numbers) or "any" (integers).
std::string rule_text(const Bounds& bounds, bool integer);
// "islands or wide", "p, p-onoff, pid, sta or plugin".
std::string words_text(const std::vector<std::string>& words);

// What a key allows beyond its type, and whether the contract (docs/interface.md) defines it.
struct Rule {
  Bounds bounds{};                  // numbers, integers, every number of a list
  std::vector<std::string> words{};  // text: the values allowed; none: any text
  std::string_view zero_word{};      // integers: a word the file may write for 0 ("auto")
  bool contract = false;             // false: a dualeye extension of the contract
};

// Reads and writes the value of one key in a Root.
template <class T, class Root>
struct Access {
  T& (*get)(Root&);
  const T& (*read)(const Root&);
};

template <class Root>
using AnyAccess = std::variant<Access<double, Root>, Access<int, Root>, Access<unsigned, Root>, Access<bool, Root>,
                               Access<std::string, Root>, Access<std::array<double, 2>, Root>,
                               Access<std::array<double, 3>, Root>, Access<std::array<double, 4>, Root>>;

// A list of two numbers is an interval [lo, hi] with lo < hi (the search box's ranges).
template <class Root>
struct Key {
  std::string name;  // dotted, from the file's root: "ga.population", "docking.servo.x_mm"
  AnyAccess<Root> value;
  Rule rule;
  std::string_view doc;  // one line, with the unit
};

namespace detail {
template <class M>
struct class_of;
template <class C, class T>
struct class_of<T C::*> {
  using type = C;
};
template <auto First, auto...>
struct first_class {
  using type = typename class_of<decltype(First)>::type;
};
template <auto... Path>
using root_of = typename first_class<Path...>::type;
}  // namespace detail

// The key at root.*Path[0].*Path[1]...: key<&TrackerConfig::ga, &GaParams::population>("ga.population", ...).
template <auto... Path>
Key<detail::root_of<Path...>> key(std::string name, Rule rule, std::string_view doc) {
  using Root = detail::root_of<Path...>;
  using T = std::remove_cvref_t<decltype((std::declval<Root&>() .* ... .* Path))>;
  const Access<T, Root> access{+[](Root& root) -> T& { return (root .* ... .* Path); },
                               +[](const Root& root) -> const T& { return (root .* ... .* Path); }};
  return {std::move(name), access, std::move(rule), doc};
}

// invalid_argument "<name>: must be <rule>, got <got>": the one form of every refusal.
[[noreturn]] void refuse(const std::string& name, const std::string& rule, const std::string& got);

// refuse() unless the value keeps the rule.
void check_number(const std::string& name, const Bounds& bounds, double value);
void check_integer(const std::string& name, const Bounds& bounds, long long value);
void check_word(const std::string& name, const std::vector<std::string>& words, const std::string& value);
void check_interval(const std::string& name, const std::array<double, 2>& range);

template <class Root>
void check(const Key<Root>& key, const Root& root) {
  std::visit(
      [&](const auto& access) {
        const auto& value = access.read(root);
        using T = std::remove_cvref_t<decltype(value)>;
        if constexpr (std::is_same_v<T, double>) {
          check_number(key.name, key.rule.bounds, value);
        } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, unsigned>) {
          check_integer(key.name, key.rule.bounds, value);
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (!key.rule.words.empty()) check_word(key.name, key.rule.words, value);
        } else if constexpr (!std::is_same_v<T, bool>) {
          for (std::size_t i = 0; i < value.size(); ++i)
            check_number(key.name + "[" + std::to_string(i) + "]", key.rule.bounds, value[i]);
          if constexpr (std::tuple_size_v<T> == 2) check_interval(key.name, value);
        }
      },
      key.value);
}

// Every key's own rule, in table order (cross-key rules are the validate() functions').
template <class Root>
void check_all(std::span<const Key<Root>> keys, const Root& root) {
  for (const Key<Root>& k : keys) check(k, root);
}

// One key as docs/config.md lists it.
struct KeyRow {
  std::string name, type, default_value, range;
  std::string_view doc;
  bool contract = false;
};

// The value as the file would write it: 0.6, 9, true, "", [-400, 400].
std::string written(double value);
std::string written(const std::string& value);
template <std::size_t N>
std::string written(const std::array<double, N>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + shown(values[i]);
  return out + "]";
}

template <class Root>
KeyRow row(const Key<Root>& key, const Root& defaults) {
  KeyRow r{key.name, "", "", "", key.doc, key.rule.contract};
  std::visit(
      [&](const auto& access) {
        const auto& value = access.read(defaults);
        using T = std::remove_cvref_t<decltype(value)>;
        if constexpr (std::is_same_v<T, bool>) {
          r.type = "true/false";
          r.default_value = value ? "true" : "false";
          r.range = "-";
        } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, unsigned>) {
          const bool zero_word = !key.rule.zero_word.empty();
          r.type = zero_word ? "integer or " + std::string(key.rule.zero_word) : "integer";
          r.default_value = zero_word && value == 0 ? std::string(key.rule.zero_word) : std::to_string(value);
          r.range = rule_text(key.rule.bounds, true);
        } else if constexpr (std::is_same_v<T, std::string>) {
          r.type = "text";
          r.default_value = written(value);
          r.range = key.rule.words.empty() ? "any" : words_text(key.rule.words);
        } else if constexpr (std::is_same_v<T, double>) {
          r.type = "number";
          r.default_value = written(value);
          r.range = rule_text(key.rule.bounds, false);
        } else {
          constexpr std::size_t n = std::tuple_size_v<T>;
          r.type = n == 2 ? "[lo, hi]" : "list of " + std::to_string(n) + " numbers";
          r.default_value = written(value);
          r.range = n == 2 ? "lo < hi" : "each " + rule_text(key.rule.bounds, false);
        }
      },
      key.value);
  return r;
}

// Each key's row with the value it has in `values` (the struct's defaults, for the docs).
template <class Root>
std::vector<KeyRow> rows(std::span<const Key<Root>> keys, const Root& values) {
  std::vector<KeyRow> out;
  for (const Key<Root>& k : keys) out.push_back(row(k, values));
  return out;
}

}  // namespace dualeye::config
