#include "host/io/image_file.hpp"

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string_view>

#include <opencv2/imgcodecs.hpp>

#include "dualeye/errors.hpp"
#include "host/io/captured_stderr.hpp"

namespace dualeye {
namespace {

// Frames larger than this (8192 x 8192) are no camera's; OpenCV's own default limit (2^30 pixels) would let a
// 20 kB PNG header ask for gigabytes before its data is found to be missing.
constexpr const char* kMaxImagePixels = "67108864";

// The image formats a camera or a renderer writes. Anything else is refused by its first bytes, so a file of
// another kind never reaches one of the many decoders imread would try (a fuzzed file with "DICM" at byte 128
// kept OpenCV's DICOM decoder busy for over 10 s). The signatures are whole, as OpenCV's decoders for these
// formats check them, and those come before the others in its search, so imread picks one of these.
bool is_known_image(const std::string& path) {
  std::array<char, 8> head{};
  std::ifstream(path, std::ios::binary).read(head.data(), head.size());
  const std::string_view h(head.data(), head.size());
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  return h.starts_with(std::string_view("\x89PNG\r\n\x1a\n", 8)) || h.starts_with("\xff\xd8\xff") ||
         h.starts_with("BM") || h.starts_with(std::string_view("II*\0", 4)) ||
         h.starts_with(std::string_view("MM\0*", 4)) ||
         (h[0] == 'P' && h[1] >= '1' && h[1] <= '6' && space(h[2]));  // PBM, PGM, PPM
}

}  // namespace

ImageFile read_image_file(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return {{}, "cannot open: no such file"};
  if (!is_known_image(path)) return {{}, "is not a PNG, JPEG, BMP, TIFF or PNM image"};
  ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", kMaxImagePixels, 0);  // read by OpenCV at its first decode
  CapturedStderr library_lines;  // libpng and imread print their own complaints
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);  // always 8-bit BGR
  if (!image.empty()) return {image, ""};
  const std::string line = library_lines.first_line();
  return {{}, "cannot be decoded" + (line.empty() ? "" : ": " + line)};
}

void write_image_file(const std::string& path, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
  }
  if (!written) throw InputError(path + ": cannot write");
}

}  // namespace dualeye
