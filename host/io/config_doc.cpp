#include "host/io/config_doc.hpp"

#include <algorithm>
#include <vector>

#include "dualeye/config.hpp"
#include "engine/model/config_keys.hpp"
#include "dualeye/errors.hpp"
#include "host/files/file_keys.hpp"

namespace dualeye {
namespace {

std::string section_of(const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

// A pipe would end the markdown cell.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string table(const std::vector<config::KeyRow>& rows, const std::string& section) {
  std::string out = section.empty() ? "#### Top-level keys\n" : "#### `" + section + "`\n";
  out += "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const config::KeyRow& r : rows)
    if (section_of(r.name) == section)
      out += "| `" + r.name + "`" + (r.contract ? "" : " *ext*") + " | " + cell(r.type) + " | " +
             cell(r.default_value) + " | " + cell(r.range) + " | " + cell(r.doc) + " |\n";
  return out;
}

// The keys `preset: papers` sets to other values than the defaults.
std::string papers_preset_table() {
  const TrackerConfig defaults;
  const std::vector<config::KeyRow> papers = config::rows(config::tracker_keys(), papers_tracker_config());
  const std::vector<config::KeyRow> ours = config::rows(config::tracker_keys(), defaults);
  std::string out = "#### `preset: papers`\n| key | papers | defaults |\n|---|---|---|\n";
  for (std::size_t i = 0; i < papers.size(); ++i)
    if (papers[i].default_value != ours[i].default_value)
      out += "| `" + papers[i].name + "` | " + cell(papers[i].default_value) + " | " + cell(ours[i].default_value) +
             " |\n";
  return out;
}

struct Span {
  std::size_t begin, end;  // of the text between the markers
};

Span generated_span(const std::string& page, const std::string& name) {
  const std::size_t begin = page.find(kGeneratedBegin);
  const std::size_t end = begin == std::string::npos ? begin : page.find(kGeneratedEnd, begin);
  if (end == std::string::npos) throw UsageError(name + ": no generated key tables (markers missing)");
  return {begin + kGeneratedBegin.size(), end};
}

}  // namespace

std::string config_key_tables() {
  const std::vector<config::KeyRow> rows = all_key_rows();
  std::vector<std::string> sections{""};  // the top-level keys first, then the sections as they come
  for (const config::KeyRow& r : rows) {
    const std::string s = section_of(r.name);
    if (std::find(sections.begin(), sections.end(), s) == sections.end()) sections.push_back(s);
  }
  std::string out;
  for (const std::string& s : sections) {
    if (!out.empty()) out += '\n';
    out += table(rows, s);
  }
  return out + '\n' + papers_preset_table();
}

std::string generated_part(const std::string& page, const std::string& name) {
  const Span span = generated_span(page, name);
  return page.substr(span.begin, span.end - span.begin);
}

std::string with_generated_part(const std::string& page, const std::string& name, const std::string& tables) {
  const Span span = generated_span(page, name);
  return page.substr(0, span.begin) + tables + page.substr(span.end);
}

}  // namespace dualeye
