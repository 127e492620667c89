// The files ledtrack reads: the LED marker YAML (a good file, its round trip, each bad key named) and the
// one-camera calibration (OpenCV's calibration sample's names in FileStorage, a ROS camera_info file, each bad
// key named, a size that differs from the frames').
#include <gtest/gtest.h>

#include <string>

#include "dualeye/errors.hpp"
#include "host/files/calibration_file.hpp"
#include "host/files/led_marker_file.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::error_of;

const std::string kGood =
    "name: paper-004-five-leds\n"
    "leds:\n"
    "  - {name: A, color: green, diameter_mm: 10, position_mm: [-200, -60, 0]}\n"
    "  - {name: B, color: blue, diameter_mm: 10, position_mm: [-100, 0, 0]}\n"
    "  - {name: C, color: green, diameter_mm: 10, position_mm: [0, -90, 0]}\n"
    "  - {name: D, color: red, diameter_mm: 10, position_mm: [100, 0, 0]}\n"
    "  - {name: E, color: green, diameter_mm: 10, position_mm: [200, -60, 0]}\n"
    "pairs: [[A, B], [B, C], [B, D], [C, D], [D, E]]\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

class LedFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    test::write_text(dir_ / name, text);
    return dir_ / name;
  }
  // The UsageError's message for a marker file of this text, which must name the file first.
  std::string marker_error(const std::string& text) {
    const std::string path = write("leds.yml", text);
    const std::string message = error_of<UsageError>([&] { load_led_marker(path); });
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    return message.substr(std::min(message.size(), path.size() + 2));
  }
  test::ScratchDir dir_{"led-files"};
};

TEST_F(LedFiles, TheDocumentedFileIsThePapersMarker) {
  const led::LedMarker read = load_led_marker(write("leds.yml", kGood));
  const led::LedMarker paper = led::default_led_marker();
  EXPECT_EQ(read.name, paper.name);
  ASSERT_EQ(read.leds.size(), paper.leds.size());
  for (std::size_t i = 0; i < read.leds.size(); ++i) {
    EXPECT_EQ(read.leds[i].name, paper.leds[i].name);
    EXPECT_EQ(read.leds[i].colour, paper.leds[i].colour);
    EXPECT_EQ(read.leds[i].position_mm, paper.leds[i].position_mm);
    EXPECT_EQ(read.leds[i].diameter_mm, paper.leds[i].diameter_mm);
  }
  EXPECT_EQ(read.pairs, paper.pairs);
}

TEST_F(LedFiles, SavedMarkersLoadIdentical) {
  led::LedMarker m = led::default_led_marker();
  m.leds[2].position_mm = {0.1, -90.333333333333, 4.5e-3};
  m.leds[0].diameter_mm = 7.25;
  save_led_marker(m, dir_ / "saved.yml");
  const led::LedMarker back = load_led_marker(dir_ / "saved.yml");
  EXPECT_EQ(back.leds[2].position_mm, m.leds[2].position_mm);
  EXPECT_EQ(back.leds[0].diameter_mm, 7.25);
  EXPECT_EQ(back.pairs, m.pairs);
  EXPECT_EQ(back.leds[3].colour, led::LedColour::red);
}

TEST_F(LedFiles, EachBadKeyIsNamed) {
  EXPECT_EQ(marker_error(kGood + "spheres: []\n"), "spheres: unknown key");
  EXPECT_EQ(marker_error(replaced(kGood, "{name: A,", "{name: A, size: 3,")), "leds[0].size: unknown key");
  EXPECT_EQ(marker_error(replaced(kGood, "color: red", "color: amber")),
            "leds[3].color: unknown colour 'amber' (red, green or blue)");
  EXPECT_EQ(marker_error(replaced(kGood, "diameter_mm: 10, position_mm: [-100", "diameter_mm: x, position_mm: [-100")),
            "leds[1].diameter_mm: expected a number, got 'x'");
  EXPECT_EQ(marker_error(replaced(kGood, "[-200, -60, 0]", "[-200, -60]")),
            "leds[0].position_mm: expected a list of 3 numbers");
  EXPECT_EQ(marker_error(replaced(kGood, "[D, E]", "[D, F]")), "pairs[4][1]: no light named 'F' in leds");
  EXPECT_EQ(marker_error(replaced(kGood, "[D, E]", "[D, E, A]")), "pairs[4]: expected two light names, [A, B]");
  EXPECT_EQ(marker_error(replaced(kGood, "[D, E]", "[B, A]")), "pairs[4]: the pair is listed twice");
  EXPECT_EQ(marker_error(replaced(kGood, "{name: E,", "{name: A,")), "leds[4].name: \"A\" is used twice");
  EXPECT_EQ(marker_error(replaced(kGood, "pairs: [[A, B], [B, C], [B, D], [C, D], [D, E]]", "pairs: []")),
            "pairs: a marker needs at least one pair");
  EXPECT_EQ(marker_error(replaced(kGood, "diameter_mm: 10, position_mm: [0", "diameter_mm: -1, position_mm: [0")),
            "leds[2]: diameter_mm must be a positive number");
  EXPECT_EQ(marker_error("leds: []\npairs: []\n"), "leds: 0 lights; a marker has 3 to 32");
  EXPECT_EQ(marker_error("name: x\n"), "leds: missing");
}

CameraIntrinsics sample_camera() {
  CameraIntrinsics c;
  c.width_px = 800;
  c.height_px = 600;
  c.fx_px = 478.5;
  c.fy_px = 480.25;
  c.cx_px = 401.5;
  c.cy_px = 298.75;
  c.distortion = {-0.21, 0.05, 0.001, -0.002, 0.003};
  return c;
}

TEST_F(LedFiles, OneCameraCalibrationRoundTripsInEachForm) {
  for (const char* name : {"camera.yml", "camera.xml", "camera.json"}) {
    SCOPED_TRACE(name);
    save_mono_calibration(sample_camera(), dir_ / name);
    const CameraIntrinsics c = load_mono_calibration(dir_ / name);
    EXPECT_EQ(c.fx_px, 478.5);
    EXPECT_EQ(c.fy_px, 480.25);
    EXPECT_EQ(c.cx_px, 401.5);
    EXPECT_EQ(c.cy_px, 298.75);
    EXPECT_EQ(c.distortion, sample_camera().distortion);
    EXPECT_EQ(c.width_px, 800);
    EXPECT_EQ(c.height_px, 600);
  }
}

TEST_F(LedFiles, TheCalibrationSamplesOwnFile) {
  // As OpenCV's calibration sample writes it: a 5x1 distortion column and the keys we do not read.
  const std::string path = write("out_camera_data.yml",
                                 "%YAML:1.0\n---\ncalibration_time: \"Thu 17 Dec 2026\"\nimage_width: 800\n"
                                 "image_height: 600\nboard_width: 9\nboard_height: 6\n"
                                 "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                                 "   data: [ 480., 0., 400., 0., 481., 300., 0., 0., 1. ]\n"
                                 "distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d\n"
                                 "   data: [ -0.2, 0.04, 0., 0., 0. ]\navg_reprojection_error: 0.3\n");
  const CameraIntrinsics c = load_mono_calibration(path);
  EXPECT_EQ(c.fy_px, 481);
  EXPECT_EQ(c.distortion, (std::vector<double>{-0.2, 0.04, 0, 0, 0}));
  EXPECT_EQ(c.width_px, 800);
}

TEST_F(LedFiles, ARosCameraInfoFile) {
  const std::string left = (test::tests_dir() / "data/ros/left.yaml").string();
  const CameraIntrinsics c = load_mono_calibration(left);
  EXPECT_EQ(c.fx_px, 700);
  EXPECT_EQ(c.cx_px, 319.5);
  EXPECT_EQ(c.width_px, 640);
  EXPECT_EQ(c.distortion.size(), 5u);
  const std::string bad = write("ros.yaml", replaced(test::read_text(left), "plumb_bob", "equidistant"));
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_mono_calibration(bad); }),
                  "ros.yaml: distortion_model: unsupported distortion model 'equidistant'");
}

TEST_F(LedFiles, EachBadCalibrationKeyIsNamed) {
  save_mono_calibration(sample_camera(), dir_ / "good.yml");
  const std::string good = test::read_text(dir_ / "good.yml");
  const auto error = [&](const std::string& text) {
    const std::string path = write("bad.yml", text);
    return error_of<UsageError>([&] { load_mono_calibration(path); });
  };
  EXPECT_CONTAINS(error("image_width: 800\n"), "bad.yml: key camera_matrix missing");
  EXPECT_CONTAINS(error(replaced(good, "distortion_coefficients", "distortion")),
                  "bad.yml: key distortion_coefficients missing");
  EXPECT_CONTAINS(error(replaced(good, "rows: 1\n   cols: 5", "rows: 1\n   cols: 3")),
                  "key distortion_coefficients: not a matrix (data has 5 values, 1x3 needs 3)");
  EXPECT_CONTAINS(error(replaced(good, "4.7850000000000000e+02", "-4.785e+02")), "key camera_matrix:");
  EXPECT_CONTAINS(error(replaced(good, "image_height: 600\n", "")), "key image_height missing");
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_mono_calibration(dir_ / "none.yml"); }),
                  "none.yml: cannot open/parse");
}

TEST_F(LedFiles, TheFramesSizeIsCheckedAgainstTheCalibrations) {
  CameraIntrinsics sized = sample_camera();
  EXPECT_NO_THROW(check_image_size(sized, "cam.yml", 800, 600));
  EXPECT_EQ(error_of<UsageError>([&] { check_image_size(sized, "cam.yml", 640, 480); }),
            "cam.yml: image_width/image_height 800x600 do not match the frames 640x480");
  CameraIntrinsics bare = sample_camera();
  bare.width_px = bare.height_px = 0;
  check_image_size(bare, "cam.yml", 640, 480);
  EXPECT_EQ(bare.width_px, 640);
  EXPECT_EQ(bare.height_px, 480);
}

}  // namespace
}  // namespace dualeye
