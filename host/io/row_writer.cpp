#include "host/io/row_writer.hpp"

#include <iostream>
#include <utility>

#include "dualeye/errors.hpp"
#include "host/io/json_text.hpp"

namespace dualeye {
namespace {

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

std::string json_value(const Field& field) {
  if (field.text) return json_string(field.value);
  return field.value == "nan" || field.value == "-nan" ? "null" : field.value;
}

}  // namespace

std::string csv_line(const std::vector<Field>& fields) {
  std::string line;
  const char* separator = "";
  for (const Field& field : fields) line.append(std::exchange(separator, ",")).append(field.value);
  return line;
}

std::string json_open(const std::vector<Field>& fields) {
  std::string line = "{";
  const char* separator = "";
  for (const Field& field : fields)
    line.append(std::exchange(separator, ",")).append("\"").append(field.name).append("\":").append(json_value(field));
  return line;
}

RowWriter::RowWriter(const std::string& path, const std::vector<Field>& header)
    : jsonl_(path == "-" || ends_with(path, ".jsonl")), path_(path == "-" ? "stdout" : path) {
  if (!jsonl_ && !ends_with(path, ".csv"))
    throw UsageError(path + ": pose output must end in .csv or .jsonl, or be - for stdout");
  if (path == "-") {
    out_ = &std::cout;
  } else {
    file_.open(path);
    if (!file_) throw InputError(path + ": cannot create");
  }
  if (jsonl_) return;
  std::string names;
  const char* separator = "";
  for (const Field& field : header) names.append(std::exchange(separator, ",")).append(field.name);
  write_line(names);
}

void RowWriter::write_line(const std::string& line) {
  *out_ << line << std::endl;  // flushed, so a run cut short leaves whole rows
  if (!*out_) throw InputError(path_ + ": cannot write");
}

}  // namespace dualeye
