#include "host/io/calibration_file.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include <opencv2/core.hpp>

#include "host/io/errors.hpp"

namespace dualeye {
namespace {

// OpenCV 4.6 rejects YAML without its "%YAML:1.0" line, which hand-written and other tools' files lack; such
// text is given the line, so any YAML the contract's keys are written in reads.
bool lacks_format_line(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  const char lead = first == std::string::npos ? '\0' : text[first];
  return lead != '%' && lead != '<' && lead != '{';  // YAML directive, XML, JSON
}

// OpenCV 4.6 reports a parse error's "(line): reason" where the function name belongs, and the function as the
// error text; the user needs the line of their file and the reason.
std::string parse_error_text(const cv::Exception& e, int added_lines) {
  const std::size_t close = e.func.find("): ");
  if (e.code != cv::Error::StsParseError || e.func.empty() || e.func.front() != '(' || close == std::string::npos)
    return e.err;
  const int line = std::atoi(e.func.substr(1, close - 1).c_str()) - added_lines;
  return "line " + std::to_string(line) + ": " + e.func.substr(close + 3);
}

cv::FileStorage open_storage(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file) || !in)
    throw UsageError(file + ": cannot open/parse: no such file or not readable");
  std::ostringstream read;
  read << in.rdbuf();  // an empty file sets failbit here, and is read as a file without keys
  const bool add_line = lacks_format_line(read.str());
  try {
    cv::FileStorage storage((add_line ? "%YAML:1.0\n" : "") + read.str(),
                            cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (storage.isOpened()) return storage;
  } catch (const cv::Exception& e) {
    throw UsageError(file + ": cannot open/parse: " + parse_error_text(e, add_line ? 1 : 0));
  }
  throw UsageError(file + ": cannot open/parse: not YAML, XML or JSON");
}

// One key's value, with the file it came from for the error message.
struct Entry {
  std::string file, key;
  cv::FileNode node;

  [[noreturn]] void fail(const std::string& what) const { throw UsageError(file + ": key " + key + ": " + what); }

  // A FileStorage matrix, or a plain list or number written by hand, as doubles.
  cv::Mat matrix() const {
    cv::Mat value;
    if (node.isMap()) {
      try {
        node >> value;
      } catch (const cv::Exception&) {
        fail("not a matrix (expected rows, cols, dt and data)");
      }
    } else if (node.isSeq()) {
      for (const cv::FileNode& element : node) {
        if (!element.isReal() && !element.isInt()) fail("not a matrix (a list element is not a number)");
        value.push_back(static_cast<double>(element));
      }
      if (!value.empty()) value = value.reshape(1, 1);
    } else if (node.isReal() || node.isInt()) {
      value = cv::Mat(1, 1, CV_64F, cv::Scalar(static_cast<double>(node)));
    } else {
      fail("not a matrix");
    }
    if (value.channels() != 1) fail("expected a matrix of one channel, got " + std::to_string(value.channels()));
    value.convertTo(value, CV_64F);
    if (!cv::checkRange(value)) fail("non-finite value");
    return value;
  }

  cv::Mat matrix_of_shape(int rows, int cols) const {
    const cv::Mat value = matrix();
    if (value.rows != rows || value.cols != cols) fail("expected " + shape(rows, cols) + ", got " + shape(value));
    return value;
  }

  static std::string shape(int rows, int cols) { return std::to_string(rows) + "x" + std::to_string(cols); }
  static std::string shape(const cv::Mat& m) { return shape(m.rows, m.cols); }
};

// The keys of one file, or of two (intrinsics, extrinsics) searched in order.
class CalibrationFiles {
 public:
  explicit CalibrationFiles(const std::string& paths) : paths_(paths) {
    std::stringstream list(paths);
    for (std::string file; std::getline(list, file, ',');) files_.emplace_back(file, open_storage(file));
  }

  // The first of `names` any file holds (M1, else K1); nullopt when none.
  std::optional<Entry> find(std::initializer_list<const char*> names) const {
    for (const char* name : names)
      for (const auto& [file, storage] : files_)
        if (cv::FileNode node = storage[name]; !node.empty()) return Entry{file, name, node};
    return std::nullopt;
  }

  Entry require(std::initializer_list<const char*> names) const {
    if (auto entry = find(names)) return *entry;
    std::string key = *names.begin();
    for (auto alias = names.begin() + 1; alias != names.end(); ++alias) key += std::string(" (or ") + *alias + ")";
    throw UsageError(paths_ + ": key " + key + " missing");
  }

 private:
  std::string paths_;
  std::vector<std::pair<std::string, cv::FileStorage>> files_;
};

CameraIntrinsics read_camera(const CalibrationFiles& files, const char* matrix_key, const char* alias_key,
                             const char* distortion_key) {
  const Entry matrix_entry = files.require({matrix_key, alias_key});
  const cv::Mat M = matrix_entry.matrix_of_shape(3, 3);
  CameraIntrinsics camera;
  camera.fx_px = M.at<double>(0, 0);
  camera.fy_px = M.at<double>(1, 1);
  camera.cx_px = M.at<double>(0, 2);
  camera.cy_px = M.at<double>(1, 2);
  if (!(camera.fx_px > 0 && camera.fy_px > 0))
    matrix_entry.fail("focal lengths must be > 0, got fx " + std::to_string(camera.fx_px) + ", fy " +
                      std::to_string(camera.fy_px));

  const Entry distortion_entry = files.require({distortion_key});
  const cv::Mat D = distortion_entry.matrix();
  constexpr std::array<int, 5> kLengths{4, 5, 8, 12, 14};  // OpenCV's distortion models
  const bool vector = D.rows == 1 || D.cols == 1;
  if (!vector || std::find(kLengths.begin(), kLengths.end(), static_cast<int>(D.total())) == kLengths.end())
    distortion_entry.fail("expected 4, 5, 8, 12 or 14 coefficients, got " + Entry::shape(D));
  camera.distortion.assign(D.begin<double>(), D.end<double>());
  return camera;
}

Eigen::Quaterniond read_rotation(const Entry& entry) {
  const cv::Mat R_cv = entry.matrix_of_shape(3, 3);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = R_cv.at<double>(r, c);
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > 1e-3 || R.determinant() < 0)
    entry.fail("not a rotation matrix (|R^T R - I| = " + std::to_string(error) +
               ", det = " + std::to_string(R.determinant()) + ")");
  return canonical(Eigen::Quaterniond(R));
}

Eigen::Vector3d read_translation(const Entry& entry) {
  const cv::Mat T = entry.matrix();
  if (T.total() != 3 || (T.rows != 1 && T.cols != 1)) entry.fail("expected 3x1, got " + Entry::shape(T));
  return {T.at<double>(0), T.at<double>(1), T.at<double>(2)};
}

int read_size(const Entry& entry) {
  if (!entry.node.isInt() || static_cast<int>(entry.node) <= 0) entry.fail("expected a positive integer");
  return static_cast<int>(entry.node);
}

void set_image_size(StereoRig& rig, int width_px, int height_px) {
  for (CameraIntrinsics* camera : {&rig.left, &rig.right}) {
    camera->width_px = width_px;
    camera->height_px = height_px;
  }
}

void read_image_size(const CalibrationFiles& files, StereoRig& rig) {
  const auto width = files.find({"image_width"});
  const auto height = files.find({"image_height"});
  if (!width && !height) return;
  // Both or neither: a lone one is a typo, and half a size cannot be checked against the frames.
  const int width_px = read_size(width ? *width : files.require({"image_width"}));
  const int height_px = read_size(height ? *height : files.require({"image_height"}));
  set_image_size(rig, width_px, height_px);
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
  StereoRig rig;
  rig.left = read_camera(files, "M1", "K1", "D1");
  rig.right = read_camera(files, "M2", "K2", "D2");
  rig.T_right_left.rotation = read_rotation(files.require({"R"}));
  rig.T_right_left.translation_mm = read_translation(files.require({"T"}));
  read_image_size(files, rig);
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
  if (rig.left.width_px == 0 && rig.left.height_px == 0) return set_image_size(rig, width_px, height_px);
  if (rig.left.width_px != width_px || rig.left.height_px != height_px)
    throw UsageError(calib_paths + ": image_width/image_height " + std::to_string(rig.left.width_px) + "x" +
                     std::to_string(rig.left.height_px) + " do not match the frames " + std::to_string(width_px) + "x" +
                     std::to_string(height_px));
}

}  // namespace dualeye
