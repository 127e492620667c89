#include "host/files/text_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "dualeye/errors.hpp"

namespace dualeye {
namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& why) {
  throw UsageError(file + ": cannot open/parse: " + why);
}

std::string at_line(int line) { return " at line " + std::to_string(line); }

void check_characters(const std::string& file, const std::string& text) {
  int line = 1;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == '\n') ++line;
    if (byte < 0x20 && byte != '\n' && byte != '\r' && byte != '\t') {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", byte);
      refuse(file, std::string("control character ") + code + at_line(line) + " (not a text file)");
    }
  }
}

// Depth of flow brackets and XML elements, counted outside quotes and comments. It over-counts only in texts
// no calibration, marker or config contains, and those are refused with the line named.
class NestingScan {
 public:
  NestingScan(const std::string& file, const std::string& text) : file_(file), text_(text) {}

  void run() {
    for (; i_ < text_.size(); ++i_) {
      const char c = text_[i_];
      if (c == '\n') ++line_;
      if (quote_) {
        if (c == '\\' && quote_ == '"')
          ++i_;  // an escaped character, perhaps a quote, inside "..."
        else if (c == quote_)
          quote_ = 0;
      } else if (c == '"' || (c == '\'' && !word_before())) {
        quote_ = c;
      } else if (c == '#' && (i_ == 0 || is_space(text_[i_ - 1]))) {
        skip_to_line_end();
      } else if (c == '[' || c == '{') {
        open();
      } else if (c == ']' || c == '}') {
        close();
      } else if (c == '<') {
        tag();
      }
      if (c == '\n') quote_ = quote_ == '\'' ? 0 : quote_;  // an apostrophe in plain text ends with its line
    }
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  bool word_before() const { return i_ > 0 && !is_space(text_[i_ - 1]) && text_[i_ - 1] != '[' &&
                                    text_[i_ - 1] != '{' && text_[i_ - 1] != ',' && text_[i_ - 1] != ':'; }
  bool next_is(char c) const { return i_ + 1 < text_.size() && text_[i_ + 1] == c; }

  void skip_to_line_end() {
    while (i_ + 1 < text_.size() && text_[i_ + 1] != '\n') ++i_;
  }
  void open() {
    if (++depth_ > kMaxTextNesting)
      refuse(file_, "nested deeper than " + std::to_string(kMaxTextNesting) + " levels" + at_line(line_));
  }
  void close() { depth_ = depth_ > 0 ? depth_ - 1 : 0; }

  // <name ...> opens, </name> and <name/> close; <?...?> and <!...> do neither.
  void tag() {
    if (next_is('?') || next_is('!')) return;
    const bool closing = next_is('/');
    const std::size_t end = text_.find('>', i_);
    if (end == std::string::npos) return;
    const bool empty = text_[end - 1] == '/';
    if (closing)
      close();
    else if (!empty)
      open();
  }

  const std::string& file_;
  const std::string& text_;
  std::size_t i_ = 0;
  int line_ = 1, depth_ = 0;
  char quote_ = 0;
};

}  // namespace

std::string read_text_file(const std::string& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) refuse(file, "no such file or not readable");
  const auto bytes = std::filesystem::file_size(file, error);
  if (error) refuse(file, "no such file or not readable");
  if (bytes > kMaxTextFileBytes)
    refuse(file, std::to_string(bytes) + " bytes, more than the " + std::to_string(kMaxTextFileBytes >> 20) +
                     " MiB such a file may hold");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (!in || (!(text << in.rdbuf()) && bytes > 0)) refuse(file, "no such file or not readable");
  const std::string content = text.str();
  check_characters(file, content);
  NestingScan(file, content).run();
  return content;
}

}  // namespace dualeye
