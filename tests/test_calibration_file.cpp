// Calibration files (host/files/calibration_file): every bad input is a UsageError that names the file and the
// key; good files in any OpenCV storage format read back to what was written.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "host/files/calibration_file.hpp"
#include "dualeye/errors.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::error_of;
using test::ScratchDir;
using test::write_text;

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

// A stereoCalibrate run with the board's square size in metres gives T in metres: 0.12 read as millimetres would
// track nothing. The bounds are |T| in [1, 5000] mm; the rig itself (120 mm) sits well inside them.
TEST_F(CalibrationFile, TranslationThatLooksLikeAnotherUnitIsRejected) {
  const std::string metres = write(with(calibration_keys(), "T", matrix(3, 1, "-0.12, 0, 0")));
  EXPECT_EQ(error_of<UsageError>([&] { load_calibration(metres); }),
            metres + ": key T: baseline 0.12 mm is under 1 mm: the calibration looks like metres; dualeye's is in "
                     "millimetres (multiply T by 1000)");
  const std::string too_long = write(with(calibration_keys(), "T", matrix(3, 1, "-120000, 0, 0")));
  EXPECT_CONTAINS(error_of<UsageError>([&] { load_calibration(too_long); }),
                  too_long + ": key T: baseline 120000 mm is over 5000 mm: no stereo rig is that wide");
  for (const char* within : {"-1, 0, 0", "0, 0, 5000"})
    EXPECT_NO_THROW(load_calibration(write(with(calibration_keys(), "T", matrix(3, 1, within))))) << within;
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
            broken + ": cannot open/parse: line 2, column 19: end of sequence flow not found");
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

}  // namespace
}  // namespace dualeye
