#include "host/files/calibration_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>
#include <yaml-cpp/yaml.h>

#include "dualeye/errors.hpp"
#include "host/files/rig_checks.hpp"
#include "host/files/ros_camera_info.hpp"
#include "host/files/storage_xml.hpp"
#include "host/files/text_file.hpp"
#include "host/files/yaml_field.hpp"

namespace dualeye {
namespace {

// The contract's keys hold matrices of at most 3x3 or 14 coefficients; a file asking for more is not one.
constexpr int kMaxMatrixSide = 64;

// The file as a YAML tree, whichever of OpenCV's three forms it is in. Read by yaml-cpp (YAML, JSON) and our
// XML reader, both bounded, never by cv::FileStorage, whose parsers crash on malformed files.
YAML::Node read_storage(const std::string& file) {
  std::string text = read_text_file(file);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') {
    try {
      return parse_storage_xml(text);
    } catch (const XmlSyntaxError& e) {
      throw UsageError(file + ": cannot open/parse: line " + std::to_string(e.line) + ": " + e.what());
    }
  }
  // OpenCV writes "%YAML:1.0", which is not a YAML 1.2 directive; as a comment it keeps the line numbers.
  if (text.starts_with("%YAML:")) text[0] = '#';
  YAML::Node root = parse_yaml(text, file);
  if (!root.IsNull() && !root.IsMap()) throw UsageError(file + ": cannot open/parse: the top level is not a map of keys");
  return root;
}

// The integer in 1..max `value` holds; 0 when it holds none.
int positive_integer(const YAML::Node& value, int max) {
  int n = 0;
  if (!value.IsScalar() || !YAML::convert<int>::decode(value, n) || n <= 0 || n > max) return 0;
  return n;
}

// A matrix as row-major doubles.
struct Matrix {
  int rows = 0, cols = 0;
  std::vector<double> values;

  double at(int r, int c) const { return values[static_cast<std::size_t>(r * cols + c)]; }
  std::size_t total() const { return values.size(); }
  std::string shape() const { return std::to_string(rows) + "x" + std::to_string(cols); }
};

// One key's value, with the file it came from for the error message.
struct Entry {
  std::string file, key;
  YAML::Node node;

  [[noreturn]] void fail(const std::string& what) const { throw UsageError(file + ": key " + key + ": " + what); }

  // A FileStorage matrix (rows, cols, dt, data), or a plain list or number written by hand.
  Matrix matrix() const {
    Matrix m;
    if (node.IsMap()) {
      m = storage_matrix();
    } else if (node.IsSequence()) {
      m = {1, static_cast<int>(node.size()), {}};
      if (node.size() > static_cast<std::size_t>(kMaxMatrixSide)) fail("more than " + side_limit() + " values");
      for (const YAML::Node& element : node) m.values.push_back(number(element, "a list element is not a number"));
      if (m.values.empty()) m.rows = 0;
    } else if (node.IsScalar()) {
      m = {1, 1, {number(node, "not a number")}};
    } else {
      fail("not a matrix");
    }
    return m;
  }

  Matrix matrix_of_shape(int rows, int cols) const {
    const Matrix m = matrix();
    if (m.rows != rows || m.cols != cols) fail("expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " + m.shape());
    return m;
  }

 private:
  static std::string side_limit() { return std::to_string(kMaxMatrixSide); }

  double number(const YAML::Node& value, const char* what) const {
    double x = 0;
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, x)) fail(std::string("not a matrix (") + what + ")");
    if (!std::isfinite(x)) fail("non-finite value");
    return x;
  }

  Matrix storage_matrix() const {
    const YAML::Node rows = node["rows"], cols = node["cols"], dt = node["dt"], data = node["data"];
    if (!rows || !cols || !dt || !data) fail("not a matrix (expected rows, cols, dt and data)");
    Matrix m{positive_integer(rows, kMaxMatrixSide), positive_integer(cols, kMaxMatrixSide), {}};
    if (m.rows == 0 || m.cols == 0) fail("not a matrix (rows and cols must be integers in [1, " + side_limit() + "])");
    const int channels = channels_of(dt);
    if (channels != 1) fail("expected a matrix of one channel, got " + std::to_string(channels));
    const std::size_t expected = static_cast<std::size_t>(m.rows) * static_cast<std::size_t>(m.cols);
    const std::size_t given = data.IsSequence() ? data.size() : data.IsScalar() ? 1 : 0;
    if (given != expected)
      fail("not a matrix (data has " + std::to_string(given) + " values, " + m.shape() + " needs " + std::to_string(expected) + ")");
    if (data.IsScalar())
      m.values.push_back(number(data, "data is not a number"));
    else
      for (const YAML::Node& element : data) m.values.push_back(number(element, "a data element is not a number"));
    return m;
  }

  // OpenCV's dt: an optional channel count, then one type letter (u c w s i f d h).
  int channels_of(const YAML::Node& dt) const {
    const std::string text = dt.IsScalar() ? dt.Scalar() : "";
    std::size_t digits = 0;
    while (digits < text.size() && digits < 3 && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
    const bool valid = digits + 1 == text.size() && std::string_view("ucwsifdh").find(text.back()) != std::string_view::npos;
    if (!valid) fail("not a matrix (dt '" + text + "' is not one of OpenCV's element types)");
    return digits == 0 ? 1 : std::stoi(text.substr(0, digits));
  }
};

// The keys of one file, or of two (intrinsics, extrinsics) searched in order.
class CalibrationFiles {
 public:
  explicit CalibrationFiles(const std::string& paths) : paths_(paths) {
    std::stringstream list(paths);
    for (std::string file; std::getline(list, file, ',');) files_.emplace_back(file, read_storage(file));
  }
  // Files read already, named by their paths.
  explicit CalibrationFiles(std::vector<std::pair<std::string, YAML::Node>> files)
      : paths_(files.empty() ? "" : files.front().first), files_(std::move(files)) {}

  // The first of `names` any file holds (M1, else K1); nullopt when none.
  std::optional<Entry> find(std::initializer_list<const char*> names) const {
    for (const char* name : names)
      for (const auto& [file, root] : files_) {
        if (!root.IsMap()) continue;  // an empty file has no keys
        if (const YAML::Node node = root[name]; node && !node.IsNull()) return Entry{file, name, node};
      }
    return std::nullopt;
  }

  // The files as a ROS camera_info pair (left, right) when any of them is one; nullopt when none is.
  std::optional<std::pair<YamlField, YamlField>> ros_pair() const {
    const auto is_ros = [](const auto& file) { return is_ros_camera_info(file.second); };
    const auto ros = std::count_if(files_.begin(), files_.end(), is_ros);
    if (ros == 0) return std::nullopt;
    if (files_.size() != 2 || ros != 2)
      throw UsageError(paths_ + ": a ROS camera_info file describes one camera: give the left and the right camera's "
                                "files as left.yaml,right.yaml");
    return std::pair{YamlField::root(files_[0].second, files_[0].first),
                     YamlField::root(files_[1].second, files_[1].first)};
  }

  Entry require(std::initializer_list<const char*> names) const {
    if (auto entry = find(names)) return *entry;
    std::string key = *names.begin();
    for (auto alias = names.begin() + 1; alias != names.end(); ++alias) key += std::string(" (or ") + *alias + ")";
    throw UsageError(paths_ + ": key " + key + " missing");
  }

 private:
  std::string paths_;
  std::vector<std::pair<std::string, YAML::Node>> files_;
};

CameraIntrinsics read_camera(const CalibrationFiles& files, std::initializer_list<const char*> matrix_keys,
                             const char* distortion_key) {
  const Entry matrix_entry = files.require(matrix_keys);
  const Matrix M = matrix_entry.matrix_of_shape(3, 3);
  CameraIntrinsics camera;
  if (const auto defect = set_pinhole(M.values, camera)) matrix_entry.fail(*defect);

  const Entry distortion_entry = files.require({distortion_key});
  const Matrix D = distortion_entry.matrix();
  constexpr std::array<int, 5> kLengths{4, 5, 8, 12, 14};  // OpenCV's distortion models
  const bool vector = D.rows == 1 || D.cols == 1;
  if (!vector || std::find(kLengths.begin(), kLengths.end(), static_cast<int>(D.total())) == kLengths.end())
    distortion_entry.fail("expected 4, 5, 8, 12 or 14 coefficients, got " + D.shape());
  camera.distortion = D.values;
  return camera;
}

Eigen::Quaterniond read_rotation(const Entry& entry) {
  const Matrix R_file = entry.matrix_of_shape(3, 3);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = R_file.at(r, c);
  if (const auto defect = rotation_defect(R)) entry.fail(*defect);
  return canonical(Eigen::Quaterniond(R));
}

Eigen::Vector3d read_translation(const Entry& entry) {
  const Matrix T = entry.matrix();
  if (T.total() != 3 || (T.rows != 1 && T.cols != 1)) entry.fail("expected 3x1, got " + T.shape());
  const Eigen::Vector3d T_mm(T.values[0], T.values[1], T.values[2]);
  if (const auto defect = baseline_defect(
          T_mm.norm(), "the calibration looks like metres; dualeye's is in millimetres (multiply T by 1000)",
          "no stereo rig is that wide: dualeye's T is in millimetres (was the board's square size in a smaller unit?)"))
    entry.fail(*defect);
  return T_mm;
}

int read_size(const Entry& entry) {
  const int size = positive_integer(entry.node, kMaxImageSide);
  if (size == 0) entry.fail("expected a positive integer up to " + std::to_string(kMaxImageSide));
  return size;
}

void set_image_size(std::initializer_list<CameraIntrinsics*> cameras, int width_px, int height_px) {
  for (CameraIntrinsics* camera : cameras) {
    camera->width_px = width_px;
    camera->height_px = height_px;
  }
}

void read_image_size(const CalibrationFiles& files, std::initializer_list<CameraIntrinsics*> cameras) {
  const auto width = files.find({"image_width"});
  const auto height = files.find({"image_height"});
  if (!width && !height) return;
  // Both or neither: a lone one is a typo, and half a size cannot be checked against the frames.
  const int width_px = read_size(width ? *width : files.require({"image_width"}));
  const int height_px = read_size(height ? *height : files.require({"image_height"}));
  set_image_size(cameras, width_px, height_px);
}

cv::Mat camera_matrix(const CameraIntrinsics& camera) {
  return (cv::Mat_<double>(3, 3) << camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
}

// A rig without distortion is written as OpenCV's five zeros, which load_calibration reads back.
cv::Mat distortion_row(const CameraIntrinsics& camera) {
  if (camera.distortion.empty()) return cv::Mat::zeros(1, 5, CV_64F);
  return cv::Mat(camera.distortion, true).reshape(1, 1);
}

}  // namespace

StereoRig load_calibration(const std::string& paths) {
  const CalibrationFiles files(paths);
  if (const auto ros = files.ros_pair()) return read_ros_stereo_pair(ros->first, ros->second);
  StereoRig rig;
  rig.left = read_camera(files, {"M1", "K1"}, "D1");
  rig.right = read_camera(files, {"M2", "K2"}, "D2");
  rig.T_right_left.rotation = read_rotation(files.require({"R"}));
  rig.T_right_left.translation_mm = read_translation(files.require({"T"}));
  read_image_size(files, {&rig.left, &rig.right});
  rig.T_H_cam = default_T_H_cam();
  return rig;
}

void save_calibration(const StereoRig& rig, const std::string& path) {
  try {
    cv::FileStorage out(path, cv::FileStorage::WRITE);
    if (!out.isOpened()) throw InputError(path + ": cannot write");
    const Eigen::Matrix3d R = rig.T_right_left.rotation_matrix();
    cv::Mat R_cv(3, 3, CV_64F), T_cv(3, 1, CV_64F);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R_cv.at<double>(r, c) = R(r, c);
      T_cv.at<double>(r) = rig.T_right_left.translation_mm[r];
    }
    out << "M1" << camera_matrix(rig.left) << "D1" << distortion_row(rig.left);
    out << "M2" << camera_matrix(rig.right) << "D2" << distortion_row(rig.right);
    out << "R" << R_cv << "T" << T_cv;
    // Absent sizes stay absent: the loader then takes them from the frames.
    if (rig.left.width_px > 0) out << "image_width" << rig.left.width_px << "image_height" << rig.left.height_px;
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot write: " + e.err);
  }
}

void check_image_size(StereoRig& rig, const std::string& calib_paths, int width_px, int height_px) {
  check_image_size(rig.left, calib_paths, width_px, height_px);
  set_image_size({&rig.right}, width_px, height_px);
}

void check_image_size(CameraIntrinsics& camera, const std::string& calib_paths, int width_px, int height_px) {
  if (camera.width_px == 0 && camera.height_px == 0) return set_image_size({&camera}, width_px, height_px);
  if (camera.width_px != width_px || camera.height_px != height_px)
    throw UsageError(calib_paths + ": image_width/image_height " + std::to_string(camera.width_px) + "x" +
                     std::to_string(camera.height_px) + " do not match the frames " + std::to_string(width_px) +
                     "x" + std::to_string(height_px));
}

CameraIntrinsics load_mono_calibration(const std::string& path) {
  // One file, never a comma-joined list: a path may hold a comma, and one camera needs one file.
  const YAML::Node document = read_storage(path);
  // camera_info names its model; OpenCV's calibration sample does not (its matrices carry a dt instead).
  if (document.IsMap() && document["distortion_model"]) return read_ros_camera(YamlField::root(document, path));
  const CalibrationFiles files(std::vector<std::pair<std::string, YAML::Node>>{{path, document}});
  CameraIntrinsics camera = read_camera(files, {"camera_matrix"}, "distortion_coefficients");
  read_image_size(files, {&camera});
  return camera;
}

void save_mono_calibration(const CameraIntrinsics& camera, const std::string& path) {
  try {
    cv::FileStorage out(path, cv::FileStorage::WRITE);
    if (!out.isOpened()) throw InputError(path + ": cannot write");
    out << "camera_matrix" << camera_matrix(camera) << "distortion_coefficients" << distortion_row(camera);
    if (camera.width_px > 0) out << "image_width" << camera.width_px << "image_height" << camera.height_px;
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot write: " + e.err);
  }
}

}  // namespace dualeye
