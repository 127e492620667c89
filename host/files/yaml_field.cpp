#include "host/files/yaml_field.hpp"

#include <algorithm>
#include <cmath>

#include "dualeye/errors.hpp"
#include "host/files/text_file.hpp"

namespace dualeye {

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw UsageError(file + ": cannot open/parse: line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

YamlField YamlField::load_file(const std::string& file) { return YamlField(parse_yaml(read_text_file(file), file), file, ""); }

YamlField YamlField::operator[](const std::string& key) const {
  const YAML::Node& node = node_;  // const lookup: a missing key must not be inserted
  // yaml-cpp throws when asked anything but IsDefined about a missing key's node, so absence is checked first.
  return YamlField(present() && node.IsMap() ? node[key] : YAML::Node(YAML::NodeType::Undefined), file_,
                   path_.empty() ? key : path_ + "." + key);
}

YamlField YamlField::operator[](std::size_t index) const {
  const YAML::Node& node = node_;
  return YamlField(present() && node.IsSequence() ? node[index] : YAML::Node(YAML::NodeType::Undefined), file_,
                   path_ + "[" + std::to_string(index) + "]");
}

std::size_t YamlField::sequence_size() const {
  if (!required().IsSequence()) fail("expected a list, got '" + as_written() + "'");
  return node_.size();
}

std::vector<std::string> YamlField::keys() const {
  if (!present()) return {};
  if (!node_.IsMap()) fail("expected a map of keys, got '" + as_written() + "'");
  std::vector<std::string> found;
  for (const auto& entry : node_) found.push_back(entry.first.Scalar());
  return found;
}

void YamlField::allow_only(std::initializer_list<std::string_view> allowed) const {
  for (const std::string& key : keys())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) (*this)[key].fail("unknown key");
}

double YamlField::number() const {
  double value = 0;
  if (!required().IsScalar() || !YAML::convert<double>::decode(node_, value))
    fail("expected a number, got '" + as_written() + "'");
  if (!std::isfinite(value)) fail("non-finite value '" + as_written() + "'");
  return value;
}

long long YamlField::integer() const {
  long long value = 0;
  if (!required().IsScalar() || !YAML::convert<long long>::decode(node_, value))
    fail("expected an integer, got '" + as_written() + "'");
  return value;
}

bool YamlField::boolean() const {
  bool value = false;
  if (!required().IsScalar() || !YAML::convert<bool>::decode(node_, value))
    fail("expected true or false, got '" + as_written() + "'");
  return value;
}

std::string YamlField::text() const {
  if (!required().IsScalar()) fail("expected a text, got '" + as_written() + "'");
  return node_.Scalar();
}

bool YamlField::is_text(std::string_view word) const { return present() && node_.IsScalar() && node_.Scalar() == word; }

void YamlField::fail(const std::string& what) const {
  throw UsageError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
}

const YAML::Node& YamlField::required() const {
  if (!present()) fail("missing");
  return node_;
}

std::string YamlField::as_written() const {
  if (node_.IsScalar()) return node_.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node_;
  return out.c_str();
}

}  // namespace dualeye
