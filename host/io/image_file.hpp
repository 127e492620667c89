// One image file read as 8-bit BGR (an image sequence's frame, mono_source, and the Python module's read_image), or
// a rendered frame written.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace dualeye {

struct ImageFile {
  cv::Mat image;        // 8-bit BGR, its own pixels; empty when `problem` is set
  std::string problem;  // why it could not be read, to follow the file's name: "is not a PNG, ... image"
};

// Only the formats a camera or a renderer writes (PNG, JPEG, BMP, TIFF, PNM), recognised by their first bytes,
// and at most 8192 x 8192 pixels.
ImageFile read_image_file(const std::string& path);

// Writes `image` in the format its extension names; InputError "<path>: cannot write" when it cannot.
void write_image_file(const std::string& path, const cv::Mat& image);

}  // namespace dualeye
