#include "host/io/csv_table.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "host/io/errors.hpp"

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

CsvTable::CsvTable(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty, expected a header row");
  header_ = split(line);
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> texts = split(line);
    if (texts.size() != header_.size())
      throw InputError(path + ": line " + std::to_string(number) + ": " + std::to_string(texts.size()) +
                       " cells, header has " + std::to_string(header_.size()));
    std::vector<double>& row = cells_.emplace_back(texts.size());
    for (std::size_t c = 0; c < texts.size(); ++c) {
      const std::string& t = texts[c];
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
