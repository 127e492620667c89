// The one way a calibration, marker or config file is read: bounded before any parser sees it, so that no file
// can make yaml-cpp or our own parsers recurse, allocate or scan without limit.
#pragma once

#include <cstddef>
#include <string>

namespace dualeye {

// Real files of these kinds are a few kilobytes and nest four levels deep.
inline constexpr std::size_t kMaxTextFileBytes = 1 << 20;
inline constexpr int kMaxTextNesting = 64;

// The file's text. UsageError "<file>: cannot open/parse: <why>" when it is not a readable regular file, is
// larger than kMaxTextFileBytes, holds a control character other than tab, CR or LF (a binary file, a NUL), or
// opens more than kMaxTextNesting flow brackets ([ {) or XML elements at once.
std::string read_text_file(const std::string& file);

}  // namespace dualeye
