// Fuzz target: the image-sequence source (host/io/frame_source.hpp), as `track --left/--right` with printf
// patterns uses it. The input is written as frame 0000.png of both sides (imread decodes by content, so any
// format OpenCV reads is reached), then every frame is read.
#include <cstdlib>

#include <opencv2/core.hpp>

#include "host/io/frame_source.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // OpenCV accepts images of up to 2^30 pixels (3 GiB decoded): cap them at 2^24 so a header that claims a huge
  // size is not an out-of-memory report of libFuzzer's rss limit. Set before the first imread reads it.
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "16777216", 0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dualeye;
  static const int initialised = LLVMFuzzerInitialize(nullptr, nullptr);  // the replay main does not call it
  (void)initialised;
  const std::string left = fuzz::write_input("left/0000.png", fuzz::bytes_of(data, size));
  const std::string right = fuzz::write_input("right/0000.png", fuzz::bytes_of(data, size));
  const std::string dir = fuzz::scratch_dir().string();
  fuzz::expect_bad_input([&] {
    const auto source = open_stereo_pair(dir + "/left/%04d.png", dir + "/right/%04d.png");
    cv::Mat l, r;
    for (int frame = 0; frame < 4 && source->read(l, r); ++frame) {
    }
  });
  return 0;
}
