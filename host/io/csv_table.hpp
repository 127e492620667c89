// A numeric CSV with a header row (pose output, truth.csv), read by column name.
#pragma once

#include <string>
#include <vector>

namespace dualeye {

class CsvTable {
 public:
  // Throws InputError naming the file (and line) when it cannot be read or a cell is not a number.
  explicit CsvTable(const std::string& path);
  // Only `columns` are read (and must be numbers); the others may hold text (run.csv's state and event), and a
  // row may end early (an empty last cell). column() then knows only these, in this order.
  CsvTable(const std::string& path, const std::vector<std::string>& columns);

  std::size_t rows() const { return cells_.size(); }
  // Throws InputError naming the file and the column when there is no such column.
  std::size_t column(const std::string& name) const;
  double at(std::size_t row, std::size_t column) const { return cells_[row][column]; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<double>> cells_;
};

}  // namespace dualeye
