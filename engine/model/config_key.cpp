#include "engine/model/config_key.hpp"

#include <algorithm>

namespace dualeye::config {
namespace {

std::string integer_text(double value) { return std::to_string(static_cast<long long>(value)); }

}  // namespace

void refuse(const std::string& name, const std::string& rule, const std::string& got) {
  throw std::invalid_argument(name + ": must be " + rule + ", got " + got);
}

bool within(const Bounds& b, double value) {
  const bool above_lo = b.lo_open ? value > b.lo : value >= b.lo;
  const bool below_hi = b.hi_open ? value < b.hi : value <= b.hi;
  return above_lo && below_hi;
}

std::string rule_text(const Bounds& b, bool integer) {
  const bool has_lo = std::isfinite(b.lo), has_hi = std::isfinite(b.hi);
  const auto number = [&](double v) { return integer ? integer_text(v) : shown(v); };
  if (has_lo && has_hi) {
    if (integer) return "in " + number(b.lo) + ".." + number(b.hi);
    return std::string("in ") + (b.lo_open ? "(" : "[") + number(b.lo) + ", " + number(b.hi) + (b.hi_open ? ")" : "]");
  }
  if (has_lo) return (b.lo_open ? "> " : ">= ") + number(b.lo);
  if (has_hi) return (b.hi_open ? "< " : "<= ") + number(b.hi);
  return integer ? "any" : "finite";
}

std::string words_text(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

void check_number(const std::string& name, const Bounds& bounds, double value) {
  if (!std::isfinite(value) && !std::isnan(value)) refuse(name, "finite", shown(value));
  if (!within(bounds, value)) refuse(name, rule_text(bounds, false), shown(value));
}

void check_integer(const std::string& name, const Bounds& bounds, long long value) {
  if (!within(bounds, static_cast<double>(value))) refuse(name, rule_text(bounds, true), std::to_string(value));
}

void check_word(const std::string& name, const std::vector<std::string>& words, const std::string& value) {
  if (std::find(words.begin(), words.end(), value) == words.end()) refuse(name, words_text(words), "'" + value + "'");
}

void check_interval(const std::string& name, const std::array<double, 2>& range) {
  if (!(range[0] < range[1])) refuse(name, "[lo, hi] with lo < hi", written(range));
}

std::string written(double value) { return shown(value); }

std::string written(const std::string& value) { return value.empty() ? "\"\"" : value; }

}  // namespace dualeye::config
