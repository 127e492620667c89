// OpenCV FileStorage's XML form, read by our own bounded parser rather than cv::FileStorage, whose XML parser
// crashes on malformed headers. It reads what OpenCV writes: an <opencv_storage> root whose elements are maps
// (child elements; children all named "_" make a sequence), numbers or text, and whitespace-separated lists.
#pragma once

#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

namespace dualeye {

struct XmlSyntaxError : std::runtime_error {
  XmlSyntaxError(int line, const std::string& what) : std::runtime_error(what), line(line) {}
  int line;
};

// The storage as the YAML tree the YAML and JSON forms give, so one reader serves all three. Elements nest at
// most kMaxXmlDepth deep; anything else malformed is an XmlSyntaxError naming its line.
inline constexpr int kMaxXmlDepth = 16;
YAML::Node parse_storage_xml(const std::string& text);

}  // namespace dualeye
