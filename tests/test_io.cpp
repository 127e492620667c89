// Loaders and writers at the file level: every bad input gives the right error type with a message that names
// the file and the key or frame; good files read back to what was written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "host/io/calibration_file.hpp"
#include "host/io/config_file.hpp"
#include "host/io/csv_table.hpp"
#include "host/io/errors.hpp"
#include "host/io/frame_source.hpp"
#include "host/io/marker_file.hpp"
#include "host/io/overlay_writer.hpp"
#include "host/io/pose_writer.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;
using test::write_text;

// The message of the `Error` that `action` throws; a test failure when it throws nothing.
template <class Error, class Action>
std::string error_of(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return {};
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << "in: " << (text)

// ---------------------------------------------------------------------------------------------------------------
// Calibration

std::string matrix(int rows, int cols, const std::string& data) {
  return "!!opencv-matrix\n  rows: " + std::to_string(rows) + "\n  cols: " + std::to_string(cols) +
         "\n  dt: d\n  data: [" + data + "]\n";
}

using Keys = std::vector<std::pair<std::string, std::string>>;

// A valid calibration: R turns 10 degrees about y, the right camera 120 mm to the right (T = -R c).
Keys calibration_keys() {
  return {{"M1", matrix(3, 3, "800, 0, 320, 0, 810, 240, 0, 0, 1")},
          {"D1", matrix(1, 5, "0.1, -0.2, 0.001, 0.002, 0.03")},
          {"M2", matrix(3, 3, "805, 0, 318, 0, 806, 242, 0, 0, 1")},
          {"D2", matrix(5, 1, "0, 0, 0, 0, 0")},
          {"R", matrix(3, 3,
                       "0.984807753012208, 0, -0.17364817766693, 0, 1, 0, 0.17364817766693, 0, "
                       "0.984807753012208")},
          {"T", matrix(3, 1, "-120, 0, 0")}};
}

std::string storage_text(const Keys& keys) {
  std::string text = "%YAML:1.0\n";
  for (const auto& [key, value] : keys) text += key + ": " + value;
  return text;
}

Keys with(Keys keys, const std::string& key, const std::string& value) {
  for (auto& entry : keys)
    if (entry.first == key) entry.second = value;
  return keys;
}

Keys without(Keys keys, const std::string& key) {
  std::erase_if(keys, [&](const auto& entry) { return entry.first == key; });
  return keys;
}

class CalibrationFile : public ::testing::Test {
 protected:
  std::string write(const Keys& keys, const std::string& name = "calib.yml") {
    const std::string path = dir_ / name;
    write_text(path, storage_text(keys));
    return path;
  }
  ScratchDir dir_{"io-calib"};
};

TEST_F(CalibrationFile, ReadsTheOpenCvKeys) {
  const StereoRig rig = load_calibration(write(calibration_keys()));
  EXPECT_EQ(rig.left.fx_px, 800);
  EXPECT_EQ(rig.left.fy_px, 810);
  EXPECT_EQ(rig.left.cx_px, 320);
  EXPECT_EQ(rig.left.cy_px, 240);
  EXPECT_EQ(rig.left.distortion, (std::vector<double>{0.1, -0.2, 0.001, 0.002, 0.03}));
  EXPECT_EQ(rig.right.distortion.size(), 5u) << "a 5x1 column is accepted as well as a row";
  EXPECT_EQ(rig.right.cy_px, 242);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(-10 * M_PI / 180, Eigen::Vector3d::UnitY()));
  EXPECT_LT(rotation_angle_deg(rig.T_right_left.rotation, expected), 1e-9);
  EXPECT_GE(rig.T_right_left.rotation.w(), 0);
  EXPECT_EQ(rig.T_right_left.translation_mm, Eigen::Vector3d(-120, 0, 0));
  EXPECT_EQ(rig.left.width_px, 0) << "no size in the file";
  EXPECT_LT(rotation_angle_deg(rig.T_H_cam.rotation, default_T_H_cam().rotation), 1e-12);
}

TEST_F(CalibrationFile, AcceptsK1K2AndYamlWithoutTheFormatLine) {
  Keys keys = calibration_keys();
  keys[0].first = "K1";
  keys[2].first = "K2";
  const std::string path = dir_ / "plain.yml";
  std::string text = storage_text(keys);
  write_text(path, text.substr(text.find('\n') + 1));
  EXPECT_EQ(load_calibration(path).right.fx_px, 805);
}

TEST_F(CalibrationFile, MissingKeyNamesFileAndKey) {
  const std::string path = write(without(calibration_keys(), "M1"));
  const std::string message = error_of<UsageError>([&] { load_calibration(path); });
  EXPECT_EQ(message, path + ": key M1 (or K1) missing");
}

TEST_F(CalibrationFile, WrongShapeNamesKeyAndBothShapes) {
  const std::string path = write(with(calibration_keys(), "R", matrix(1, 3, "0, 0, 0")));
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(path); }), path + ": key R: expected 3x3, got 1x3");
}

TEST_F(CalibrationFile, NonFiniteValueNamesTheKey) {
  const std::string path = write(with(calibration_keys(), "T", matrix(3, 1, "-120, .nan, 0")));
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(path); }), path + ": key T: non-finite value");
}

TEST_F(CalibrationFile, DistortionOfAnUnknownLengthIsRejected) {
  const std::string path = write(with(calibration_keys(), "D2", matrix(1, 3, "0, 0, 0")));
  const std::string message = error_of<UsageError>([&] { load_calibration(path); });
  EXPECT_CONTAINS(message, path + ": key D2: ");
  EXPECT_CONTAINS(message, "got 1x3");
}

TEST_F(CalibrationFile, DistortionMatrixThatIsNotAVectorIsRejected) {
  const std::string path = write(with(calibration_keys(), "D1", matrix(2, 2, "0, 0, 0, 0")));
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_calibration(path); }), "key D1: expected 4, 5, 8, 12 or 14");
}

TEST_F(CalibrationFile, NonPositiveFocalLengthIsRejected) {
  const std::string path = write(with(calibration_keys(), "M2", matrix(3, 3, "-805, 0, 318, 0, 806, 242, 0, 0, 1")));
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_calibration(path); }), path + ": key M2: focal lengths");
}

TEST_F(CalibrationFile, RotationThatIsNotOrthonormalIsRejected) {
  const std::string path = write(with(calibration_keys(), "R", matrix(3, 3, "1, 0.1, 0, 0, 1, 0, 0, 0, 1")));
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_calibration(path); }), path + ": key R: not a rotation matrix");
}

TEST_F(CalibrationFile, ReflectionIsNotARotation) {
  const std::string path = write(with(calibration_keys(), "R", matrix(3, 3, "-1, 0, 0, 0, 1, 0, 0, 0, 1")));
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_calibration(path); }), "key R: not a rotation matrix");
}

TEST_F(CalibrationFile, TwoFilesAreSearchedForEveryKey) {
  const Keys all = calibration_keys();
  const std::string intrinsics = write(Keys(all.begin(), all.begin() + 4), "intrinsics.yml");
  const std::string extrinsics = write(Keys(all.begin() + 4, all.end()), "extrinsics.yml");
  const StereoRig rig = load_calibration(intrinsics + "," + extrinsics);
  EXPECT_EQ(rig.right.fx_px, 805);
  EXPECT_EQ(rig.T_right_left.translation_mm.x(), -120);

  const std::string partial = write(without(Keys(all.begin() + 4, all.end()), "T"), "extrinsics.yml");
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(intrinsics + "," + partial); }),
            intrinsics + "," + partial + ": key T missing");
}

TEST_F(CalibrationFile, ErrorInTheSecondFileNamesThatFile) {
  const Keys all = calibration_keys();
  const std::string intrinsics = write(Keys(all.begin(), all.begin() + 4), "intrinsics.yml");
  const std::string extrinsics =
      write(with(Keys(all.begin() + 4, all.end()), "T", matrix(2, 2, "1, 2, 3, 4")), "extrinsics.yml");
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(intrinsics + "," + extrinsics); }),
            extrinsics + ": key T: expected 3x1, got 2x2");
}

TEST_F(CalibrationFile, MissingOrMalformedFileIsNamed) {
  const std::string missing = dir_ / "nope.yml";
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_calibration(missing); }), missing + ": cannot open/parse");
  const std::string broken = dir_ / "broken.yml";
  write_text(broken, "%YAML:1.0\nM1: [this is: not { a matrix\n");
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(broken); }),
            broken + ": cannot open/parse: line 2: Missing , between the elements");
  const std::string empty = dir_ / "empty.yml";
  write_text(empty, "");
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(empty); }), empty + ": key M1 (or K1) missing");
}

TEST_F(CalibrationFile, XmlAndJsonAreReadAsWell) {
  const StereoRig rig = load_calibration(write(calibration_keys()));
  for (const char* name : {"calib.xml", "calib.json"}) {
    const std::string path = dir_ / name;
    save_calibration(rig, path);
    const StereoRig back = load_calibration(path);
    EXPECT_EQ(back.left.distortion, rig.left.distortion) << name;
    EXPECT_EQ(back.T_right_left.translation_mm, rig.T_right_left.translation_mm) << name;
  }
}

TEST_F(CalibrationFile, SaveThenLoadIsExact) {
  StereoRig rig;
  rig.left = {
      640, 480, 801.123456789012, 799.98765432101, 319.5, 241.25, {0.1, -0.25, 1e-3, -2e-3, 0.05, 0.01, 0.02, 0.03}};
  rig.right = {640, 480, 790.5, 791.5, 322.75, 238.5, {-0.05, 0.07, 0, 0}};
  rig.T_right_left.rotation = canonical(Eigen::Quaterniond(0.99, 0.05, -0.1, 0.02));
  rig.T_right_left.translation_mm = {-119.87654321, 0.5, -1.25};
  const std::string path = dir_ / "saved.yml";
  save_calibration(rig, path);
  const StereoRig back = load_calibration(path);
  for (const auto& [a, b] : {std::pair{&rig.left, &back.left}, {&rig.right, &back.right}}) {
    EXPECT_EQ(b->width_px, 640);
    EXPECT_EQ(b->height_px, 480);
    EXPECT_NEAR(b->fx_px, a->fx_px, 1e-12);
    EXPECT_NEAR(b->fy_px, a->fy_px, 1e-12);
    EXPECT_NEAR(b->cx_px, a->cx_px, 1e-12);
    EXPECT_NEAR(b->cy_px, a->cy_px, 1e-12);
    ASSERT_EQ(b->distortion.size(), a->distortion.size());
    for (std::size_t i = 0; i < a->distortion.size(); ++i) EXPECT_NEAR(b->distortion[i], a->distortion[i], 1e-12);
  }
  EXPECT_LT((back.T_right_left.rotation.coeffs() - rig.T_right_left.rotation.coeffs()).norm(), 1e-12);
  EXPECT_LT((back.T_right_left.translation_mm - rig.T_right_left.translation_mm).norm(), 1e-12);
}

TEST_F(CalibrationFile, ImageSizeIsFilledFromTheFramesOrChecked) {
  const std::string bare = write(calibration_keys(), "bare.yml");
  StereoRig rig = load_calibration(bare);
  check_image_size(rig, bare, 800, 600);
  EXPECT_EQ(rig.left.width_px, 800);
  EXPECT_EQ(rig.right.height_px, 600);

  Keys keys = calibration_keys();
  keys.emplace_back("image_width", "640\n");
  keys.emplace_back("image_height", "480\n");
  const std::string sized = write(keys, "sized.yml");
  rig = load_calibration(sized);
  EXPECT_EQ(rig.right.width_px, 640);
  EXPECT_NO_THROW(check_image_size(rig, sized, 640, 480));
  EXPECT_EQ(error_of<UsageError>([&] { check_image_size(rig, sized, 800, 600); }),
            sized + ": image_width/image_height 640x480 do not match the frames 800x600");
}

TEST_F(CalibrationFile, ImageWidthWithoutHeightIsAnError) {
  Keys keys = calibration_keys();
  keys.emplace_back("image_width", "640\n");
  const std::string path = write(keys);
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(path); }), path + ": key image_height missing");
}

// ---------------------------------------------------------------------------------------------------------------
// Marker

const char* const kContractMarker = R"(name: rgb-three-sphere
spheres:
  - color: red
    diameter_mm: 40
    center_mm: [-60, 0, 0]
  - color: green
    diameter_mm: 40
    center_mm: [0, -60, -20]
  - color: blue
    diameter_mm: 40
    center_mm: [60, 0, 0]
colors:
  red:   {hue_deg: [340, 20], sat_min: 0.35, val_min: 0.15}
)";

class MarkerFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = dir_ / "marker.yml";
    write_text(path, text);
    return path;
  }
  std::string error(const std::string& text) {
    const std::string path = write(text);
    const std::string message = error_of<UsageError>([&] { load_marker(path); });
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "names the file first: " << message;
    return message.substr(std::min(message.size(), path.size() + 2));
  }
  ScratchDir dir_{"io-marker"};
};

TEST_F(MarkerFile, ReadsTheContractExample) {
  const Marker marker = load_marker(write(kContractMarker));
  EXPECT_EQ(marker.name, "rgb-three-sphere");
  ASSERT_EQ(marker.spheres.size(), 3u);
  EXPECT_EQ(marker.spheres[1].color, "green");
  EXPECT_EQ(marker.spheres[1].diameter_mm, 40);
  EXPECT_EQ(marker.spheres[1].center_marker_mm, Eigen::Vector3d(0, -60, -20));
  for (const Sphere& s : marker.spheres) {
    ASSERT_GE(s.class_index, 0);
    EXPECT_EQ(marker.classes.at(s.class_index).name, s.color);
  }
  const HueClass& red = marker.classes.at(marker.spheres[0].class_index);
  EXPECT_EQ(red.hue_lo_deg, 340) << "a wrapping range keeps lo > hi";
  EXPECT_EQ(red.hue_hi_deg, 20);
  EXPECT_EQ(red.sat_min, 0.35);
}

TEST_F(MarkerFile, SpheresAloneUseTheBuiltInClasses) {
  const Marker marker =
      load_marker(write("spheres:\n"
                        "  - {color: blue, diameter_mm: 30, center_mm: [0, 0, 0]}\n"
                        "  - {color: red, diameter_mm: 30, center_mm: [50, 0, 0]}\n"));
  const std::vector<HueClass> builtins = builtin_hue_classes();
  ASSERT_EQ(marker.classes.size(), builtins.size());
  EXPECT_EQ(marker.classes[marker.spheres[0].class_index].hue_lo_deg,
            builtins[marker.spheres[0].class_index].hue_lo_deg);
  EXPECT_EQ(marker.classes[marker.spheres[0].class_index].name, "blue");
}

TEST_F(MarkerFile, ColorsOverrideABuiltInAndAddNewClasses) {
  const Marker marker =
      load_marker(write("spheres:\n"
                        "  - {color: orange, diameter_mm: 30, center_mm: [0, 0, 0]}\n"
                        "  - {color: green, diameter_mm: 30, center_mm: [50, 0, 0]}\n"
                        "colors:\n"
                        "  green: {hue_deg: [90, 150], sat_min: 0.5, val_min: 0.2}\n"
                        "  orange: {hue_deg: [20, 45], sat_min: 0.4, val_min: 0.3}\n"));
  ASSERT_EQ(marker.classes.size(), builtin_hue_classes().size() + 1);
  const HueClass& orange = marker.classes.at(marker.spheres[0].class_index);
  EXPECT_EQ(orange.name, "orange");
  EXPECT_EQ(orange.hue_hi_deg, 45);
  const HueClass& green = marker.classes.at(marker.spheres[1].class_index);
  EXPECT_EQ(green.hue_lo_deg, 90);
  EXPECT_EQ(green.sat_min, 0.5);
  EXPECT_EQ(std::count_if(marker.classes.begin(), marker.classes.end(), [](auto& c) { return c.name == "green"; }), 1);
}

TEST_F(MarkerFile, MissingKeyIsNamedWithItsPath) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
                  "  - {color: blue, center_mm: [60, 0, 0]}\n"),
            "spheres[1].diameter_mm: missing");
  EXPECT_EQ(error("name: empty\n"), "spheres: missing");
}

TEST_F(MarkerFile, NonPositiveDiameterIsRejected) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
                  "  - {color: blue, diameter_mm: -4, center_mm: [60, 0, 0]}\n"),
            "spheres[1].diameter_mm: must be > 0, got -4");
}

TEST_F(MarkerFile, UnknownColourIsNamed) {
  const std::string message = error(
      "spheres:\n  - {color: purple, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
      "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n");
  EXPECT_CONTAINS(message, "spheres[0].color: unknown colour 'purple'");
}

TEST_F(MarkerFile, UnknownKeysAreErrors) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0], radius_mm: 20}\n"
                  "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n"),
            "spheres[0].radius_mm: unknown key");
  EXPECT_EQ(error(std::string(kContractMarker) + "colour: red\n"), "colour: unknown key");
  EXPECT_EQ(error(std::string(kContractMarker) + "  blue: {hue_deg: [190, 260], sat_min: 0.3, value_min: 0.1}\n"),
            "colors.blue.value_min: unknown key");
}

TEST_F(MarkerFile, BadValuesAreNamed) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0]}\n"
                  "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n"),
            "spheres[0].center_mm: expected a list of 3 numbers");
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: big, center_mm: [0, 0, 0]}\n"
                  "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n"),
            "spheres[0].diameter_mm: expected a number, got 'big'");
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"),
            "spheres: expected two or more spheres, got 1");
  EXPECT_EQ(error(std::string(kContractMarker) + "  blue: {hue_deg: [190, 400], sat_min: 0.3, val_min: 0.1}\n"),
            "colors.blue.hue_deg[1]: must be in [0, 360], got 400");
  EXPECT_EQ(error(std::string(kContractMarker) + "  blue: {hue_deg: [190, 260], sat_min: 1.5, val_min: 0.1}\n"),
            "colors.blue.sat_min: must be in [0, 1], got 1.5");
}

TEST_F(MarkerFile, SyntaxErrorNamesTheFile) { EXPECT_CONTAINS(error("spheres: [unclosed\n"), "cannot open/parse"); }

TEST_F(MarkerFile, SaveThenLoadIsExact) {
  Marker marker;
  marker.name = "four spheres";
  marker.classes = builtin_hue_classes();
  marker.classes[0].hue_lo_deg = 345.5;
  marker.classes.push_back({"yellow", 45, 70, 0.3, 0.2});
  marker.spheres = {{"red", 0, 40.25, {-60.1, 0, 0.3}},
                    {"yellow", 3, 35, {0, -60, -20}},
                    {"blue", 2, 0.1 + 0.2, {60, 1e-3, 1.0 / 3.0}}};
  const std::string path = dir_ / "saved.yml";
  save_marker(marker, path);
  const Marker back = load_marker(path);
  EXPECT_EQ(back.name, marker.name);
  ASSERT_EQ(back.spheres.size(), marker.spheres.size());
  for (std::size_t i = 0; i < marker.spheres.size(); ++i) {
    EXPECT_EQ(back.spheres[i].color, marker.spheres[i].color);
    EXPECT_EQ(back.spheres[i].class_index, marker.spheres[i].class_index);
    EXPECT_EQ(back.spheres[i].diameter_mm, marker.spheres[i].diameter_mm);
    EXPECT_EQ(back.spheres[i].center_marker_mm, marker.spheres[i].center_marker_mm);
  }
  ASSERT_EQ(back.classes.size(), marker.classes.size());
  for (std::size_t i = 0; i < marker.classes.size(); ++i) {
    EXPECT_EQ(back.classes[i].name, marker.classes[i].name);
    EXPECT_EQ(back.classes[i].hue_lo_deg, marker.classes[i].hue_lo_deg);
    EXPECT_EQ(back.classes[i].hue_hi_deg, marker.classes[i].hue_hi_deg);
    EXPECT_EQ(back.classes[i].sat_min, marker.classes[i].sat_min);
    EXPECT_EQ(back.classes[i].val_min, marker.classes[i].val_min);
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Config

class ConfigFileTest : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = dir_ / "cfg.yml";
    write_text(path, text);
    return path;
  }
  std::string error(const std::string& text) {
    const std::string path = write(text);
    const std::string message = error_of<UsageError>([&] { load_config(path); });
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "names the file first: " << message;
    return message.substr(std::min(message.size(), path.size() + 2));
  }
  ScratchDir dir_{"io-config"};
};

TEST_F(ConfigFileTest, ReadsEveryKey) {
  const ConfigFile config = load_config(write(R"(
search:  {x_mm: [-300, 350], y_mm: [-150, 100], z_mm: [250, 1100], e_max: 0.4}
ga:      {population: 80, generations_per_frame: 7, selection_rate: 0.5, mutation_rate: 0.02,
          bits: 10, seed: 4000000000, frame_budget_ms: 20, reseed_fraction: 0.25}
fitness: {detect_threshold: 0.7, ring_scale: 1.8}
backend: cpu
device: llvmpipe
cpu_threads: 3
rig:     {T_H_cam: {translation_mm: [100, -20, 35], rpy_deg: [0, 0, 0]}}
)"));
  const TrackerConfig& t = config.tracker;
  EXPECT_EQ(t.search.x_mm, (std::array<double, 2>{-300, 350}));
  EXPECT_EQ(t.search.y_mm, (std::array<double, 2>{-150, 100}));
  EXPECT_EQ(t.search.z_mm, (std::array<double, 2>{250, 1100}));
  EXPECT_EQ(t.search.e_max, 0.4);
  EXPECT_EQ(t.ga.population, 80);
  EXPECT_EQ(t.ga.generations_per_frame, 7);
  EXPECT_EQ(t.ga.selection_rate, 0.5);
  EXPECT_EQ(t.ga.mutation_rate, 0.02);
  EXPECT_EQ(t.ga.bits, 10);
  EXPECT_EQ(t.ga.seed, 4000000000u);
  EXPECT_EQ(t.ga.frame_budget_ms, 20);
  EXPECT_EQ(t.ga.reseed_fraction, 0.25);
  EXPECT_EQ(t.fitness.detect_threshold, 0.7);
  EXPECT_EQ(t.fitness.ring_scale, 1.8);
  EXPECT_EQ(t.backend, "cpu");
  EXPECT_EQ(t.device, "llvmpipe");
  EXPECT_EQ(t.cpu_threads, 3);
  ASSERT_TRUE(config.T_H_cam.has_value());
  EXPECT_EQ(config.T_H_cam->translation_mm, Eigen::Vector3d(100, -20, 35));
  EXPECT_LT(rotation_angle_deg(config.T_H_cam->rotation, default_T_H_cam().rotation), 1e-9)
      << "rpy [0, 0, 0] is the contract's default forward-looking mount";
}

TEST_F(ConfigFileTest, BackendKeys) {
  EXPECT_EQ(load_config(write("device: 1\n")).tracker.device, "1") << "an index is kept as the selector text";
  EXPECT_EQ(error("cpu_threads: -1\n"), "cpu_threads: must be in 0..256, got -1");
}

TEST_F(ConfigFileTest, AdaptationRefineAndFilterKeys) {
  const TrackerConfig t = load_config(write(R"(
adaptation: {enabled: false, smoothing: 0.25, hue_margin_deg: 6, max_hue_shift_deg: 20, sat_floor: 0.2,
             val_floor: 0.05, min_fitness: 0.5, reset_frames: 9}
refine:     {enabled: false, max_iterations: 12, step_mm: 0.5, step_deg: 0.25, hold_hidden_rotation: false,
             hidden_score: 0.2}
filter:     {enabled: true, alpha: 0.4, beta: 0.05, rotation_alpha: 0.3, gate_mm: 30, gate_deg: 10}
)")).tracker;
  EXPECT_FALSE(t.adaptation.enabled);
  EXPECT_EQ(t.adaptation.smoothing, 0.25);
  EXPECT_EQ(t.adaptation.hue_margin_deg, 6);
  EXPECT_EQ(t.adaptation.max_hue_shift_deg, 20);
  EXPECT_EQ(t.adaptation.sat_floor, 0.2);
  EXPECT_EQ(t.adaptation.val_floor, 0.05);
  EXPECT_EQ(t.adaptation.min_fitness, 0.5);
  EXPECT_EQ(t.adaptation.reset_frames, 9);
  EXPECT_FALSE(t.refine.enabled);
  EXPECT_EQ(t.refine.max_iterations, 12);
  EXPECT_EQ(t.refine.step_mm, 0.5);
  EXPECT_EQ(t.refine.step_deg, 0.25);
  EXPECT_FALSE(t.refine.hold_hidden_rotation);
  EXPECT_EQ(t.refine.hidden_score, 0.2);
  EXPECT_TRUE(t.filter.enabled);
  EXPECT_EQ(t.filter.alpha, 0.4);
  EXPECT_EQ(t.filter.beta, 0.05);
  EXPECT_EQ(t.filter.rotation_alpha, 0.3);
  EXPECT_EQ(t.filter.gate_mm, 30);
  EXPECT_EQ(t.filter.gate_deg, 10);
  EXPECT_EQ(error("filter: {alpah: 0.4}\n"), "filter.alpah: unknown key");
  EXPECT_EQ(error("adaptation: {reset_frames: 0}\n"), "adaptation.reset_frames: must be >= 1, got 0");
  EXPECT_EQ(error("refine: {step_mm: -1}\n"), "refine.step_mm: must be > 0, got -1");
}

TEST_F(ConfigFileTest, EmptyFileKeepsTheDefaults) {
  const ConfigFile config = load_config(write(""));
  const TrackerConfig defaults;
  EXPECT_EQ(config.tracker.ga.population, defaults.ga.population);
  EXPECT_EQ(config.tracker.search.z_mm, defaults.search.z_mm);
  EXPECT_EQ(config.tracker.backend, defaults.backend);
  EXPECT_FALSE(config.T_H_cam.has_value());
}

TEST_F(ConfigFileTest, YawTurnsTheCameraToStarboard) {
  const ConfigFile config = load_config(write("rig: {T_H_cam: {rpy_deg: [0, 0, 90]}}\n"));
  ASSERT_TRUE(config.T_H_cam.has_value());
  const Eigen::Vector3d optical_axis_in_H = config.T_H_cam->rotation * Eigen::Vector3d::UnitZ();
  EXPECT_LT((optical_axis_in_H - Eigen::Vector3d::UnitY()).norm(), 1e-12) << optical_axis_in_H.transpose();
  EXPECT_EQ(config.T_H_cam->translation_mm, Eigen::Vector3d::Zero());
}

TEST_F(ConfigFileTest, AutoGenerationsIsZero) {
  EXPECT_EQ(load_config(write("ga: {generations_per_frame: auto}\n")).tracker.ga.generations_per_frame, 0);
  EXPECT_EQ(error("ga: {generations_per_frame: fast}\n"), "ga.generations_per_frame: expected an integer, got 'fast'");
}

TEST_F(ConfigFileTest, UnknownKeyIsNamed) {
  EXPECT_EQ(error("ga: {populaton: 80}\n"), "ga.populaton: unknown key");
  EXPECT_EQ(error("serach: {e_max: 0.3}\n"), "serach: unknown key");
  EXPECT_EQ(error("rig: {T_H_cam: {rpy: [0, 0, 0]}}\n"), "rig.T_H_cam.rpy: unknown key");
}

TEST_F(ConfigFileTest, WrongTypeIsNamed) {
  EXPECT_EQ(error("ga: {population: abc}\n"), "ga.population: expected an integer, got 'abc'");
  EXPECT_EQ(error("ga: {population: 60.5}\n"), "ga.population: expected an integer, got '60.5'");
  EXPECT_EQ(error("fitness: {detect_threshold: high}\n"), "fitness.detect_threshold: expected a number, got 'high'");
  EXPECT_EQ(error("search: {x_mm: [-400, 400, 0]}\n"), "search.x_mm: expected a list of 2 numbers");
  EXPECT_EQ(error("ga: 60\n"), "ga: expected a map of keys, got '60'");
  EXPECT_EQ(error("ga: {seed: -1}\n"), "ga.seed: integer -1 out of range");
}

TEST_F(ConfigFileTest, OutOfRangeValueIsNamed) {
  EXPECT_EQ(error("ga: {selection_rate: 1.5}\n"), "ga.selection_rate: must be in (0, 1), got 1.5");
  EXPECT_EQ(error("ga: {population: 3}\n"), "ga.population: must be in 4..1048576, got 3");
  EXPECT_EQ(error("ga: {bits: 17}\n"), "ga.bits: must be in 2..16, got 17");
  EXPECT_EQ(error("search: {z_mm: [1200, 200]}\n"), "search.z_mm: must be [lo, hi] with lo < hi, got [1200, 200]");
  EXPECT_EQ(error("search: {e_max: 0.6}\n"), "search.e_max: must be in (0, 0.57735], got 0.6");
  EXPECT_EQ(error("fitness: {ring_scale: 1}\n"), "fitness.ring_scale: must be > 1, got 1");
  EXPECT_EQ(error("fitness: {detect_threshold: .nan}\n"), "fitness.detect_threshold: non-finite value '.nan'");
}

TEST(Validate, AcceptsTheDefaultsAndRejectsEachRangeByName) {
  const TrackerConfig defaults;  // named: GCC 12 warns on a temporary inside EXPECT_NO_THROW's try block
  EXPECT_NO_THROW(validate(defaults));
  const std::vector<std::pair<std::string, void (*)(TrackerConfig&)>> cases = {
      {"cpu_threads", [](TrackerConfig& c) { c.cpu_threads = -1; }},
      {"ga.mutation_rate", [](TrackerConfig& c) { c.ga.mutation_rate = -0.1; }},
      {"ga.generations_per_frame", [](TrackerConfig& c) { c.ga.generations_per_frame = -1; }},
      {"ga.frame_budget_ms", [](TrackerConfig& c) { c.ga.frame_budget_ms = 0; }},
      {"ga.reseed_fraction", [](TrackerConfig& c) { c.ga.reseed_fraction = 1.5; }},
      {"fitness.detect_threshold", [](TrackerConfig& c) { c.fitness.detect_threshold = 1.1; }},
      {"search.x_mm",
       [](TrackerConfig& c) {
         c.search.x_mm = {5, 5};
       }},
      {"ga.selection_rate", [](TrackerConfig& c) { c.ga.selection_rate = std::nan(""); }},
  };
  for (const auto& [key, spoil] : cases) {
    TrackerConfig config;
    spoil(config);
    const std::string message = error_of<std::invalid_argument>([&] { validate(config); });
    EXPECT_EQ(message.rfind(key + ": ", 0), 0u) << message;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Frame sources

class FrameSource : public ::testing::Test {
 protected:
  // Frame i of a side is filled with a grey level that encodes the side and i, to check the pairing.
  static cv::Scalar shade(int side, int i) { return cv::Scalar::all(10 + 100 * side + 10 * i); }

  void write_frames(const std::string& side, int count, cv::Size size = {64, 48}, int first = 0) {
    fs::create_directories(dir_ / side);
    for (int i = first; i < first + count; ++i)
      cv::imwrite(file(side, i), cv::Mat(size, CV_8UC3, shade(side == "right", i)));
  }
  std::string file(const std::string& side, int index) const {
    char name[32];
    std::snprintf(name, sizeof name, "/%04d.png", index);
    return dir_ / side + name;
  }
  std::string pattern(const std::string& side) const { return dir_ / side + "/%04d.png"; }

  ScratchDir dir_{"io-frames"};
};

TEST_F(FrameSource, ReadsAPairOfSequencesToTheEnd) {
  write_frames("left", 3);
  write_frames("right", 3);
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  EXPECT_EQ(source->frame_count(), 3);
  EXPECT_EQ(source->fps(), 0);
  cv::Mat left, right;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(source->read(left, right));
    ASSERT_EQ(left.type(), CV_8UC3);
    EXPECT_EQ(left.size(), cv::Size(64, 48));
    EXPECT_EQ(left.at<cv::Vec3b>(0, 0)[0], shade(0, i)[0]);
    EXPECT_EQ(right.at<cv::Vec3b>(0, 0)[0], shade(1, i)[0]);
  }
  EXPECT_FALSE(source->read(left, right));
}

TEST_F(FrameSource, SequenceMayStartAtOne) {
  write_frames("left", 2, {64, 48}, 1);
  write_frames("right", 2, {64, 48}, 1);
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(left.at<cv::Vec3b>(0, 0)[0], shade(0, 1)[0]);
}

TEST_F(FrameSource, MissingRightFrameInTheMiddleIsNamed) {
  write_frames("left", 4);
  write_frames("right", 4);
  fs::remove(file("right", 2));
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }),
            pattern("right") + ": frame 2 missing (" + file("right", 2) + ")");
}

TEST_F(FrameSource, RightSequenceStartingLaterIsNotPairedOffByOne) {
  write_frames("left", 3, {64, 48}, 0);
  write_frames("right", 3, {64, 48}, 1);
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  EXPECT_CONTAINS(error_of<InputError>([&] { source->read(left, right); }), pattern("right") + ": frame 0 missing");
}

TEST_F(FrameSource, SizesThatDifferAreNamed) {
  write_frames("left", 1, {64, 48});
  write_frames("right", 1, {80, 60});
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }), "frame 0: left 64x48 and right 80x60 differ");
}

TEST_F(FrameSource, CorruptImageIsNamed) {
  write_frames("left", 3);
  write_frames("right", 3);
  write_text(file("left", 1), "not a png");
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }),
            pattern("left") + ": frame 1 cannot be decoded (" + file("left", 1) + ")");
}

TEST_F(FrameSource, SourceThatDoesNotOpenIsNamed) {
  write_frames("right", 1);
  const auto opening = [&](const std::string& left, const std::string& right) {
    return error_of<InputError>([&] { open_stereo_pair(left, right); });
  };
  EXPECT_EQ(opening(pattern("left"), pattern("right")).rfind(pattern("left") + ": cannot open", 0), 0u);
  EXPECT_EQ(opening(pattern("right"), pattern("left")).rfind(pattern("left") + ": cannot open", 0), 0u)
      << "the side that takes the other's first index must exist too";
  const std::string video = dir_ / "missing.avi";
  EXPECT_EQ(error_of<InputError>([&] { open_side_by_side(video); }), video + ": cannot open");
  const std::string bad_pattern = dir_ / "left/%s.png";
  EXPECT_CONTAINS(error_of<InputError>([&] { open_side_by_side(bad_pattern); }), bad_pattern + ": cannot open");
}

TEST_F(FrameSource, GreyImagesAreDeliveredAsBgr) {
  fs::create_directories(dir_ / "grey");
  cv::imwrite(dir_ / "grey/0000.png", cv::Mat(48, 64, CV_8UC1, cv::Scalar(77)));
  write_frames("right", 1);
  const auto source = open_stereo_pair(dir_ / "grey/%04d.png", pattern("right"));
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(left.type(), CV_8UC3);
  EXPECT_EQ(left.at<cv::Vec3b>(5, 5), cv::Vec3b(77, 77, 77));
}

TEST_F(FrameSource, SideBySideIsSplitInHalves) {
  fs::create_directories(dir_ / "sbs");
  cv::Mat both(48, 128, CV_8UC3, cv::Scalar(255, 0, 0));
  both.colRange(64, 128).setTo(cv::Scalar(0, 0, 255));
  cv::imwrite(dir_ / "sbs/0000.png", both);
  const auto source = open_side_by_side(dir_ / "sbs/%04d.png");
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(left.size(), cv::Size(64, 48));
  EXPECT_EQ(right.size(), cv::Size(64, 48));
  EXPECT_EQ(left.at<cv::Vec3b>(10, 63), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(right.at<cv::Vec3b>(10, 0), cv::Vec3b(0, 0, 255));
  EXPECT_FALSE(source->read(left, right));
}

TEST_F(FrameSource, SideBySideOfOddWidthIsAnError) {
  fs::create_directories(dir_ / "sbs");
  cv::imwrite(dir_ / "sbs/0000.png", cv::Mat(48, 129, CV_8UC3, cv::Scalar::all(0)));
  const auto source = open_side_by_side(dir_ / "sbs/%04d.png");
  cv::Mat left, right;
  EXPECT_CONTAINS(error_of<InputError>([&] { source->read(left, right); }), "frame 0 is 129 pixels wide");
}

TEST_F(FrameSource, VideoThatEndsBeforeTheOtherIsNamed) {
  const auto write_video = [&](const std::string& name, int frames) {
    cv::VideoWriter writer(dir_ / name, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {64, 48});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < frames; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, shade(0, i)));
  };
  write_video("left.avi", 3);
  write_video("right.avi", 2);
  const auto source = open_stereo_pair(dir_ / "left.avi", dir_ / "right.avi");
  EXPECT_EQ(source->frame_count(), 3);
  EXPECT_DOUBLE_EQ(source->fps(), 10);
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }), dir_ / "right.avi" + ": frame 2 missing");
}

// ---------------------------------------------------------------------------------------------------------------
// Pose output

const char* const kHeader =
    "frame,time_s,fitness,detected,x_mm,y_mm,z_mm,qw,qx,qy,qz,hx_mm,hy_mm,hz_mm,yaw_deg,pitch_deg,roll_deg,"
    "generations,evaluations,frame_ms,sigma_x_mm,sigma_y_mm,sigma_z_mm,sigma_deg,filt_x_mm,filt_y_mm,filt_z_mm,"
    "filt_qw,filt_qx,filt_qy,filt_qz,hidden_sphere,rotation_held,gene_x_mm,gene_y_mm,gene_z_mm,gene_qw,gene_qx,gene_qy,"
    "gene_qz,smooth_fitness,gene_smooth_fitness,segment_ms,evolve_ms,refine_ms,adapt_filter_ms";

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);) parts.push_back(part);
  return parts;
}

// A known pose: the marker 500 mm ahead, turned 30 degrees about the optical axis, given with w < 0.
PoseRow sample_row() {
  PoseRow row;
  row.frame = 7;
  row.time_s = 7.0 / 30;
  TrackResult& r = row.result;
  r.T_cam_marker.rotation.coeffs() =
      -Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ())).coeffs();
  r.T_cam_marker.translation_mm = {12.5, -3.25, 500};
  r.T_H_marker = default_T_H_cam() * r.T_cam_marker;
  r.fitness = 0.93125;
  r.detected = true;
  r.generations = 9;
  r.evaluations = 540;
  r.times = {.segment_ms = 1.25, .evolve_ms = 8.5, .refine_ms = 2.125, .adapt_filter_ms = 0.375, .frame_ms = 12.345};
  // The GA's best gene, 0.75 mm nearer than the refined pose and turned 10 degrees about y, given with w < 0.
  r.T_cam_marker_gene.translation_mm = {12.5, -3.25, 499.25};
  r.T_cam_marker_gene.rotation.coeffs() =
      -Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 18, Eigen::Vector3d::UnitY())).coeffs();
  r.smooth_fitness = 0.9375;
  r.gene_smooth_fitness = 0.90625;
  r.uncertainty.sigma_mm = {0.25, 0.5, 1.75};
  r.uncertainty.sigma_deg = 0.125;
  r.T_cam_marker_filtered.translation_mm = {12, -3, 499.5};
  r.T_cam_marker_filtered.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitX()));
  r.hidden_sphere = 2;
  r.rotation_held = true;
  r.hue_classes = {builtin_hue_classes(), builtin_hue_classes()};
  r.hue_classes[1][0].hue_lo_deg = 345.5;
  r.hue_classes[1][0].val_min = 0.0625;
  r.adaptation_reset = false;
  return row;
}

// The row's values, as the expected text of each column.
std::map<std::string, double> expected_values(const PoseRow& row) {
  const TrackResult& r = row.result;
  const Eigen::Quaterniond q = canonical(r.T_cam_marker.rotation);
  const EulerDeg rpy = to_rpy_deg(r.T_H_marker.rotation);
  return {{"frame", 7},
          {"time_s", row.time_s},
          {"fitness", r.fitness},
          {"detected", 1},
          {"x_mm", 12.5},
          {"y_mm", -3.25},
          {"z_mm", 500},
          {"qw", q.w()},
          {"qx", q.x()},
          {"qy", q.y()},
          {"qz", q.z()},
          {"hx_mm", 500},
          {"hy_mm", 12.5},
          {"hz_mm", -3.25},
          {"yaw_deg", rpy.yaw_deg},
          {"pitch_deg", rpy.pitch_deg},
          {"roll_deg", rpy.roll_deg},
          {"generations", 9},
          {"evaluations", 540},
          {"frame_ms", 12.345},
          {"sigma_x_mm", 0.25},
          {"sigma_y_mm", 0.5},
          {"sigma_z_mm", 1.75},
          {"sigma_deg", 0.125},
          {"filt_x_mm", 12},
          {"filt_y_mm", -3},
          {"filt_z_mm", 499.5},
          {"filt_qw", std::cos(M_PI / 6)},
          {"filt_qx", std::sin(M_PI / 6)},
          {"filt_qy", 0},
          {"filt_qz", 0},
          {"hidden_sphere", 2},
          {"rotation_held", 1},
          {"gene_x_mm", 12.5},
          {"gene_y_mm", -3.25},
          {"gene_z_mm", 499.25},
          {"gene_qw", std::cos(M_PI / 36)},
          {"gene_qx", 0},
          {"gene_qy", std::sin(M_PI / 36)},
          {"gene_qz", 0},
          {"smooth_fitness", 0.9375},
          {"gene_smooth_fitness", 0.90625},
          {"segment_ms", 1.25},
          {"evolve_ms", 8.5},
          {"refine_ms", 2.125},
          {"adapt_filter_ms", 0.375}};
}

void expect_values(const std::map<std::string, double>& got) {
  const auto expected = expected_values(sample_row());
  ASSERT_EQ(got.size(), expected.size());
  for (const auto& [key, value] : expected) {
    ASSERT_TRUE(got.count(key)) << key;
    EXPECT_NEAR(got.at(key), value, 1e-4) << key;
  }
  EXPECT_GT(got.at("qw"), 0) << "canonical quaternion";
}

TEST(PoseWriter, CsvHasTheContractHeaderAndRowsThatParseBack) {
  ScratchDir dir("io-pose");
  const std::string path = dir / "poses.csv";
  PoseWriter writer(path);
  writer.write(sample_row());
  // Read while the writer is still open: each row is flushed at once.
  EXPECT_EQ(split(test::read_text(path), '\n').at(0), kHeader);
  const CsvTable table(path);
  ASSERT_EQ(table.rows(), 1u);
  std::map<std::string, double> got;
  for (const std::string& name : split(kHeader, ',')) got[name] = table.at(0, table.column(name));
  expect_values(got);
}

TEST(PoseWriter, JsonlCarriesTheSameKeys) {
  ScratchDir dir("io-pose");
  const std::string path = dir / "poses.jsonl";
  PoseWriter(path).write(sample_row());
  const std::vector<std::string> lines = split(test::read_text(path), '\n');
  ASSERT_EQ(lines.size(), 1u);
  const std::string& line = lines[0];
  ASSERT_EQ(line.front(), '{');
  ASSERT_EQ(line.back(), '}');
  // The flat keys, then the adaptation state as one nested object (JSONL only).
  const std::string nested = ",\"adaptation\":";
  const auto at = line.find(nested);
  ASSERT_NE(at, std::string::npos);
  const std::string adaptation = line.substr(at + nested.size(), line.size() - 1 - at - nested.size());
  EXPECT_EQ(adaptation.substr(0, 15), "{\"reset\":false,");
  EXPECT_NE(adaptation.find("\"left\":{\"red\":{\"hue_deg\":[340.00,20.00],\"sat_min\":0.3500,\"val_min\":0.1500}"),
            std::string::npos)
      << adaptation;
  EXPECT_NE(adaptation.find("\"right\":{\"red\":{\"hue_deg\":[345.50,20.00],\"sat_min\":0.3500,\"val_min\":0.0625}"),
            std::string::npos)
      << adaptation;
  EXPECT_NE(adaptation.find("\"blue\":{\"hue_deg\":[190.00,260.00]"), std::string::npos) << adaptation;
  std::map<std::string, double> got;
  std::vector<std::string> keys;
  for (const std::string& pair : split(line.substr(1, at - 1), ',')) {
    const auto colon = pair.find(':');
    ASSERT_NE(colon, std::string::npos) << pair;
    const std::string key = pair.substr(0, colon);
    ASSERT_TRUE(key.size() > 2 && key.front() == '"' && key.back() == '"') << key;
    keys.push_back(key.substr(1, key.size() - 2));
    got[keys.back()] = std::stod(pair.substr(colon + 1));
  }
  EXPECT_EQ(keys, split(kHeader, ','));
  expect_values(got);
}

TEST(PoseWriter, BadEndingOrPathIsAnError) {
  ScratchDir dir("io-pose");
  const std::string text = dir / "poses.txt";
  EXPECT_CONTAINS(error_of<UsageError>([&] { PoseWriter writer(text); }), text);
  const std::string nowhere = dir / "no/such/folder/poses.csv";
  EXPECT_EQ(error_of<InputError>([&] { PoseWriter writer(nowhere); }), nowhere + ": cannot create");
}

// ---------------------------------------------------------------------------------------------------------------
// Overlay

TEST(OverlayWriter, DrawsTheModelInItsHalfInTheClassColour) {
  ScratchDir dir("io-overlay");
  const std::string folder = dir / "overlay";
  const Marker marker = default_marker();  // red, green, blue
  const cv::Mat left(120, 160, CV_8UC3, cv::Scalar::all(0)), right = left.clone();
  std::vector<ProjectedSphere> model = {{0, 0, true, 40, 60, 20}, {1, 2, true, 110, 60, 20}, {1, 1, false, 40, 60, 20}};
  {
    OverlayWriter writer(folder, 0);
    writer.write(left, right, marker, model, 0.93);
    writer.write(left, right, marker, model, 0.5);
  }
  EXPECT_TRUE(fs::exists(folder + "/0001.png"));
  const cv::Mat image = cv::imread(folder + "/0000.png");
  ASSERT_EQ(image.size(), cv::Size(320, 120));
  // Sum of each channel along the circle of each sphere: its class colour dominates.
  const auto colour_on_circle = [&](double cx, double cy, double r) {
    cv::Scalar sum;
    for (int k = 0; k < 360; ++k) {
      const cv::Point p(cvRound(cx + r * std::cos(k * M_PI / 180)), cvRound(cy + r * std::sin(k * M_PI / 180)));
      const cv::Vec3b c = image.at<cv::Vec3b>(p);
      sum += cv::Scalar(c[0], c[1], c[2]);
    }
    return sum;
  };
  // Red's range [340, 20] wraps: its centre is hue 0, pure red. Blue's [190, 260] centres on 225, blue with
  // a quarter of green.
  const cv::Scalar red = colour_on_circle(40, 60, 20), blue = colour_on_circle(160 + 110, 60, 20);
  EXPECT_GT(red[2], 10 * (red[0] + red[1] + 1));
  EXPECT_GT(blue[0], 3 * blue[1]);
  EXPECT_GT(blue[1], 10 * (blue[2] + 1));
  EXPECT_EQ(colour_on_circle(160 + 40, 60, 20), cv::Scalar::all(0)) << "an invisible sphere is not drawn";
  EXPECT_EQ(image.at<cv::Vec3b>(60, 40), cv::Vec3b(0, 0, 0)) << "only the outline is drawn";
}

TEST(OverlayWriter, WritesAVideo) {
  ScratchDir dir("io-overlay");
  const std::string path = dir / "overlay.avi";
  {
    OverlayWriter writer(path, 30);
    const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar::all(40));
    for (int i = 0; i < 3; ++i) writer.write(frame, frame, default_marker(), {}, 0.1);
  }
  cv::VideoCapture video(path);
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 3);
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_WIDTH), 128);
}

TEST(OverlayWriter, FolderThatCannotBeCreatedIsNamed) {
  ScratchDir dir("io-overlay");
  const std::string file = dir / "a-file";
  write_text(file, "x");
  EXPECT_CONTAINS(error_of<InputError>([&] { OverlayWriter writer(file + "/overlay", 0); }), file + "/overlay");
  EXPECT_CONTAINS(error_of<InputError>([&] { OverlayWriter writer(file + "/overlay.avi", 0); }), file + "/overlay.avi");
}

}  // namespace
}  // namespace dualeye
