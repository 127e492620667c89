// Fuzz target: the stereo calibration loader (host/files/calibration_file.hpp), as `track --calib` uses it. The
// input is one file, its extension picked from its first character as FileStorage would (< XML, { JSON, else
// YAML); an input holding a line "%%%%" is two files, passed comma-joined (intrinsics.yml,extrinsics.yml, or a
// ROS camera_info pair left.yaml,right.yaml).
#include <string>
#include <string_view>

#include "host/files/calibration_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dualeye;
  const std::string_view text = fuzz::bytes_of(data, size);
  constexpr std::string_view separator = "\n%%%%\n";
  std::string paths;
  if (const std::size_t cut = text.find(separator); cut != std::string_view::npos) {
    const std::string_view first = text.substr(0, cut), second = text.substr(cut + separator.size());
    paths = fuzz::write_input("calib-a" + fuzz::storage_extension(first), first) + "," +
            fuzz::write_input("calib-b" + fuzz::storage_extension(second), second);
  } else {
    paths = fuzz::write_input("calib" + fuzz::storage_extension(text), text);
  }
  fuzz::expect_bad_input([&] {
    StereoRig rig = load_calibration(paths);
    check_image_size(rig, paths, 640, 480);  // what track does next with the first frame's size
  });
  return 0;
}
