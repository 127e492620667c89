// A live run's run.csv (`dualeye servo`) as the tests read it: rows of named text cells, since state and event
// are text; a last empty cell (no event) reads as "".
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace dualeye::test {

using RunRow = std::map<std::string, std::string>;

inline std::vector<RunRow> read_run_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  std::vector<RunRow> rows;
  while (std::getline(in, line)) {
    RunRow row;
    std::stringstream ls(line);
    std::string cell;
    for (const std::string& name : header) {
      if (!std::getline(ls, cell, ',')) cell.clear();
      row[name] = cell;
    }
    rows.push_back(row);
  }
  return rows;
}

// Every thruster's command (the v_* columns) at 2.5 V.
inline bool all_neutral(const RunRow& row) {
  for (const auto& [name, value] : row)
    if (name.rfind("v_", 0) == 0 && std::stod(value) != 2.5) return false;
  return true;
}

}  // namespace dualeye::test
