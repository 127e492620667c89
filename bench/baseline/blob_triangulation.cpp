#include "bench/baseline/blob_triangulation.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <opencv2/imgproc.hpp>

#include "engine/geometry/camera_model.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye::baseline {
namespace {

// Centroid of the largest 8-connected blob of label `label`, in pixels (centres at integers, as OpenCV).
std::optional<Eigen::Vector2d> largest_blob_centroid(const SegmentedImage& seg, std::uint8_t label, int min_px) {
  cv::Mat1b mask(seg.height(), seg.width());
  const std::uint8_t* labels = seg.labels().data();
  for (int i = 0; i < seg.width() * seg.height(); ++i) mask.data[i] = labels[i] == label ? 255 : 0;
  cv::Mat components, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, components, stats, centroids, 8, CV_32S);
  int best = 0, best_area = min_px - 1;
  for (int c = 1; c < n; ++c) {
    const int area = stats.at<int>(c, cv::CC_STAT_AREA);
    if (area > best_area) best = c, best_area = area;
  }
  if (best == 0) return std::nullopt;
  return Eigen::Vector2d(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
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

BlobPose BlobTriangulation::estimate(const ImageViewBGR& left, const ImageViewBGR& right) const {
  const Impl& s = *impl_;
  const SegmentedImage segmented[2] = {segment(left, s.marker.classes), segment(right, s.marker.classes)};
  BlobPose out;
  const std::size_t n = s.marker.spheres.size();
  Eigen::Matrix3Xd model(3, n), measured(3, n);
  for (std::size_t i = 0; i < n; ++i) {
    const Sphere& sphere = s.marker.spheres[i];
    Eigen::Vector2d normalised[2];
    for (int cam = 0; cam < 2; ++cam) {
      const auto centroid = largest_blob_centroid(segmented[cam], static_cast<std::uint8_t>(sphere.class_index + 1),
                                                  s.min_blob_px);
      if (!centroid) {
        out.failure = "no " + sphere.color + " blob in the " + (cam == 0 ? "left" : "right") + " image";
        return out;
      }
      normalised[cam] = s.cameras[cam].undistort_pixel(*centroid);
    }
    out.centres_cam_mm.push_back(triangulate(normalised[0], normalised[1], s.rig.T_right_left));
    model.col(static_cast<Eigen::Index>(i)) = sphere.center_marker_mm;
    measured.col(static_cast<Eigen::Index>(i)) = out.centres_cam_mm.back();
  }
  const Eigen::Matrix4d T = Eigen::umeyama(model, measured, false);  // Kabsch: rotation and translation only
  Transform T_cam_marker;
  T_cam_marker.rotation = canonical(Eigen::Quaterniond(Eigen::Matrix3d(T.topLeftCorner<3, 3>())));
  T_cam_marker.translation_mm = T.topRightCorner<3, 1>();
  out.T_cam_marker = T_cam_marker;
  return out;
}

}  // namespace dualeye::baseline
