// A per-frame output file, CSV (a header row) or JSONL (the same names as keys), chosen by the path's ending;
// "-" is JSONL on stdout. Every row is flushed, so a run cut short leaves a valid file. `track`'s pose output
// and `ledtrack`'s write through it.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace dualeye {

// One column of a row: its name and its value as CSV writes it. A text value is quoted in JSON; a number
// written "nan" (undefined on this frame) is JSON's null, since JSON has no NaN.
struct Field {
  std::string name;
  std::string value;
  bool text = false;
};

std::string csv_line(const std::vector<Field>& fields);
// One JSONL object without its closing brace, so a caller can append keys of its own: `{"frame":0,...`.
std::string json_open(const std::vector<Field>& fields);

class RowWriter {
 public:
  // Throws UsageError for an ending other than .csv / .jsonl (or "-"), InputError when the file cannot be
  // created. `header`: the CSV's columns (a row's field names), written at once.
  RowWriter(const std::string& path, const std::vector<Field>& header);
  bool jsonl() const { return jsonl_; }
  // One line, as csv_line or json_open + "}" made it; InputError when it cannot be written.
  void write_line(const std::string& line);

 private:
  std::ofstream file_;
  std::ostream* out_ = &file_;
  bool jsonl_ = false;
  std::string path_;
};

}  // namespace dualeye
