// A yaml-cpp node that remembers its file and key path, so that every read names both in its error
// ("marker.yml: spheres[1].diameter_mm: must be > 0, got -4"). Shared by the marker and config loaders.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace dualeye {

// `text` (read from `file`) as a YAML or JSON document; UsageError "<file>: cannot open/parse: line L, column C:
// <reason>" when it is not one.
YAML::Node parse_yaml(const std::string& text, const std::string& file);

class YamlField {
 public:
  // The document's root, read through read_text_file; UsageError "<file>: cannot open/parse: ..." when it cannot
  // be read.
  static YamlField load_file(const std::string& file);
  // The root of a document `file` holds, parsed already (the calibration loader parses first to tell formats apart).
  static YamlField root(YAML::Node document, const std::string& file) {
    return YamlField(std::move(document), file, "");
  }

  bool present() const { return node_.IsDefined() && !node_.IsNull(); }

  // Children: key "a" under "x" is "x.a", element 1 of "x" is "x[1]". A missing key gives an absent field.
  YamlField operator[](const std::string& key) const;
  YamlField operator[](std::size_t index) const;
  std::size_t sequence_size() const;  // UsageError unless a sequence
  // The map's keys in file order; none when absent or empty ("ga:"), UsageError when not a map.
  std::vector<std::string> keys() const;
  // UsageError "<path>.<key>: unknown key" for the first key not in `allowed`, so a typo is never ignored.
  void allow_only(std::initializer_list<std::string_view> allowed) const;

  // Typed reads: UsageError "<file>: <path>: expected a number, got 'abc'" (or "missing").
  double number() const;  // finite
  long long integer() const;
  bool boolean() const;  // true/false (YAML's yes/no/on/off too)
  std::string text() const;
  bool is_text(std::string_view word) const;  // a scalar equal to `word`, e.g. "auto"
  template <std::size_t N>
  std::array<double, N> numbers() const {
    if (sequence_size() != N) fail("expected a list of " + std::to_string(N) + " numbers");
    std::array<double, N> values{};
    for (std::size_t i = 0; i < N; ++i) values[i] = (*this)[i].number();
    return values;
  }

  // UsageError "<file>: <path>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  YamlField(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}
  const YAML::Node& required() const;  // the node, or "missing"
  std::string as_written() const;

  YAML::Node node_;
  std::string file_, path_;
};

}  // namespace dualeye
