#include "host/baseline/blob_triangulation.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <opencv2/imgproc.hpp>

#include "engine/geometry/camera_model.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye::baseline {
namespace {

// Centroids of the `count` largest 8-connected blobs of label `label` (largest first), in pixels (centres at
// integers, as OpenCV); fewer when the image has fewer blobs of at least min_px.
std::vector<Eigen::Vector2d> largest_blob_centroids(const SegmentedImage& seg, std::uint8_t label, int min_px,
                                                    std::size_t count) {
  cv::Mat1b mask(seg.height(), seg.width());
  const std::uint8_t* labels = seg.labels().data();
  for (int i = 0; i < seg.width() * seg.height(); ++i) mask.data[i] = labels[i] == label ? 255 : 0;
  cv::Mat components, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, components, stats, centroids, 8, CV_32S);
  std::vector<int> blobs;
  for (int c = 1; c < n; ++c)
    if (stats.at<int>(c, cv::CC_STAT_AREA) >= min_px) blobs.push_back(c);
  std::sort(blobs.begin(), blobs.end(), [&](int a, int b) {
    return stats.at<int>(a, cv::CC_STAT_AREA) > stats.at<int>(b, cv::CC_STAT_AREA);
  });
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < std::min(count, blobs.size()); ++i)
    out.emplace_back(centroids.at<double>(blobs[i], 0), centroids.at<double>(blobs[i], 1));
  return out;
}

// Linear (DLT) triangulation from undistorted normalised coordinates: left camera [I | 0], right [R | t].
Eigen::Vector3d triangulate(const Eigen::Vector2d& left, const Eigen::Vector2d& right, const Transform& T_right_left) {
  Eigen::Matrix<double, 3, 4> P_left = Eigen::Matrix<double, 3, 4>::Zero(), P_right;
  P_left.leftCols<3>().setIdentity();
  P_right.leftCols<3>() = T_right_left.rotation_matrix();
  P_right.col(3) = T_right_left.translation_mm;
  Eigen::Matrix4d A;
  A.row(0) = left.x() * P_left.row(2) - P_left.row(0);
  A.row(1) = left.y() * P_left.row(2) - P_left.row(1);
  A.row(2) = right.x() * P_right.row(2) - P_right.row(0);
  A.row(3) = right.y() * P_right.row(2) - P_right.row(1);
  const Eigen::Vector4d X = Eigen::JacobiSVD<Eigen::Matrix4d>(A, Eigen::ComputeFullV).matrixV().col(3);
  return X.head<3>() / X.w();
}

}  // namespace

struct BlobTriangulation::Impl {
  StereoRig rig;
  Marker marker;
  int min_blob_px;
  CameraModel cameras[2];
};

BlobTriangulation::BlobTriangulation(const StereoRig& rig, const Marker& marker, int min_blob_px)
    : impl_(new Impl{rig, marker, min_blob_px, {CameraModel(rig.left), CameraModel(rig.right)}}) {}
BlobTriangulation::~BlobTriangulation() = default;
BlobTriangulation::BlobTriangulation(BlobTriangulation&&) noexcept = default;

// Spheres sharing a colour (the big marker's two greens) make blobs ambiguous: every assignment of a class's
// blobs to its spheres, in each camera, is fitted and the smallest residual wins, as a careful user would do.
BlobPose BlobTriangulation::estimate(const ImageViewBGR& left, const ImageViewBGR& right) const {
  const Impl& s = *impl_;
  const SegmentedImage segmented[2] = {segment(left, s.marker.classes), segment(right, s.marker.classes)};
  BlobPose out;
  const std::size_t n = s.marker.spheres.size();
  // Per class: its spheres, and its blobs per camera.
  std::map<int, std::vector<std::size_t>> spheres_of;
  for (std::size_t i = 0; i < n; ++i) spheres_of[s.marker.spheres[i].class_index].push_back(i);
  std::map<int, std::vector<Eigen::Vector2d>> normalised[2];
  for (const auto& [k, members] : spheres_of) {
    for (int cam = 0; cam < 2; ++cam) {
      const std::vector<Eigen::Vector2d> blobs = largest_blob_centroids(
          segmented[cam], static_cast<std::uint8_t>(k + 1), s.min_blob_px, members.size());
      if (blobs.size() < members.size()) {
        out.failure = "no " + s.marker.spheres[members[blobs.size()]].color + " blob in the " +
                      (cam == 0 ? "left" : "right") + " image";
        return out;
      }
      for (const Eigen::Vector2d& b : blobs) normalised[cam][k].push_back(s.cameras[cam].undistort_pixel(b));
    }
  }
  // Odometer over every class's blob permutations in both cameras.
  std::map<int, std::vector<std::size_t>> order[2];
  for (const auto& [k, members] : spheres_of)
    for (int cam = 0; cam < 2; ++cam) {
      order[cam][k].resize(members.size());
      std::iota(order[cam][k].begin(), order[cam][k].end(), 0);
    }
  double best_residual = std::numeric_limits<double>::infinity();
  Eigen::Matrix3Xd model(3, n), measured(3, n);
  for (std::size_t i = 0; i < n; ++i) model.col(static_cast<Eigen::Index>(i)) = s.marker.spheres[i].center_marker_mm;
  while (true) {
    for (const auto& [k, members] : spheres_of)
      for (std::size_t j = 0; j < members.size(); ++j)
        measured.col(static_cast<Eigen::Index>(members[j])) = triangulate(
            normalised[0][k][order[0][k][j]], normalised[1][k][order[1][k][j]], s.rig.T_right_left);
    const Eigen::Matrix4d T = Eigen::umeyama(model, measured, false);  // Kabsch: rotation and translation only
    const Eigen::Matrix3Xd fitted = (T.topLeftCorner<3, 3>() * model).colwise() + T.topRightCorner<3, 1>();
    const double residual = (fitted - measured).squaredNorm();
    if (residual < best_residual) {
      best_residual = residual;
      Transform T_cam_marker;
      T_cam_marker.rotation = canonical(Eigen::Quaterniond(Eigen::Matrix3d(T.topLeftCorner<3, 3>())));
      T_cam_marker.translation_mm = T.topRightCorner<3, 1>();
      out.T_cam_marker = T_cam_marker;
      out.centres_cam_mm.assign(n, Eigen::Vector3d::Zero());
      for (std::size_t i = 0; i < n; ++i) out.centres_cam_mm[i] = measured.col(static_cast<Eigen::Index>(i));
    }
    bool advanced = false;
    for (int cam = 0; cam < 2 && !advanced; ++cam)
      for (auto& [k, perm] : order[cam])
        if (std::next_permutation(perm.begin(), perm.end())) {
          advanced = true;
          break;
        }
    if (!advanced) break;
  }
  return out;
}

}  // namespace dualeye::baseline
