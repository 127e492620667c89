#include "host/io/csv_table.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "dualeye/errors.hpp"

namespace dualeye {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

CsvTable::CsvTable(const std::string& path) : CsvTable(path, {}) {}

CsvTable::CsvTable(const std::string& path, const std::vector<std::string>& columns) : path_(path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty, expected a header row");
  const std::vector<std::string> header = split(line);
  header_ = columns.empty() ? header : columns;
  std::vector<std::size_t> source;  // where each kept column is in the file
  for (const std::string& name : header_) {
    std::size_t c = 0;
    while (c < header.size() && header[c] != name) ++c;
    if (c == header.size()) throw InputError(path_ + ": no column '" + name + "'");
    source.push_back(c);
  }
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> texts = split(line);
    const bool short_allowed = !columns.empty() && texts.size() + 1 == header.size();
    if (texts.size() != header.size() && !short_allowed)
      throw InputError(path + ": line " + std::to_string(number) + ": " + std::to_string(texts.size()) +
                       " cells, header has " + std::to_string(header.size()));
    std::vector<double>& row = cells_.emplace_back(source.size());
    for (std::size_t c = 0; c < source.size(); ++c) {
      const std::string t = source[c] < texts.size() ? texts[source[c]] : "";
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), row[c]);
      if (ec != std::errc() || end != t.data() + t.size())
        throw InputError(path + ": line " + std::to_string(number) + ", column " + header_[c] + ": '" + t +
                         "' is not a number");
    }
  }
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return c;
  throw InputError(path_ + ": no column '" + name + "'");
}

}  // namespace dualeye
