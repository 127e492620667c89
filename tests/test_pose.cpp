// Rotations and transforms against hand-written matrices and known angles.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "dualeye/camera.hpp"
#include "dualeye/control.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {
namespace {

constexpr double kPi = std::numbers::pi;

double rad(double deg) { return deg * kPi / 180.0; }

// Fossen's Z-Y-X rotation written out element by element, independent of Eigen's AngleAxis.
Eigen::Matrix3d rz_ry_rx(double roll_deg, double pitch_deg, double yaw_deg) {
  const double cr = std::cos(rad(roll_deg)), sr = std::sin(rad(roll_deg));
  const double cp = std::cos(rad(pitch_deg)), sp = std::sin(rad(pitch_deg));
  const double cy = std::cos(rad(yaw_deg)), sy = std::sin(rad(yaw_deg));
  Eigen::Matrix3d Rz, Ry, Rx;
  Rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  Ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  Rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  return Rz * Ry * Rx;
}

TEST(Pose, FromRpyMatchesZYXMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-180, 180), pitch(-89, 89);
  for (int i = 0; i < 200; ++i) {
    const double roll = angle(rng), p = pitch(rng), yaw = angle(rng);
    const Eigen::Quaterniond q = from_rpy_deg({roll, p, yaw});
    EXPECT_GE(q.w(), 0.0);
    EXPECT_LT((q.toRotationMatrix() - rz_ry_rx(roll, p, yaw)).norm(), 1e-12);
  }
}

TEST(Pose, SingleAxisRotationsMoveAxesAsExpected) {
  // yaw +90 turns the bow (x) to starboard (y); pitch +90 raises the bow (x to -z, z down); roll +90 puts y to z.
  EXPECT_LT((from_rpy_deg({0, 0, 90}) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_LT((from_rpy_deg({0, 90, 0}) * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((from_rpy_deg({90, 0, 0}) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(Pose, RpyRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-179.9, 179.9), pitch(-89.9, 89.9);
  for (int i = 0; i < 500; ++i) {
    const EulerDeg in{angle(rng), pitch(rng), angle(rng)};
    const EulerDeg out = to_rpy_deg(from_rpy_deg(in));
    EXPECT_NEAR(out.roll_deg, in.roll_deg, 1e-8);
    EXPECT_NEAR(out.pitch_deg, in.pitch_deg, 1e-8);
    EXPECT_NEAR(out.yaw_deg, in.yaw_deg, 1e-8);
  }
}

TEST(Pose, RpyFromMatrixBuiltByHand) {
  const Eigen::Quaterniond q(rz_ry_rx(10, -20, 30));
  const EulerDeg out = to_rpy_deg(q);
  EXPECT_NEAR(out.roll_deg, 10, 1e-10);
  EXPECT_NEAR(out.pitch_deg, -20, 1e-10);
  EXPECT_NEAR(out.yaw_deg, 30, 1e-10);
}

TEST(Pose, GimbalLockStillReproducesTheRotation) {
  for (const double pitch : {90.0, -90.0}) {
    const Eigen::Matrix3d R = rz_ry_rx(25, pitch, -40);
    const EulerDeg out = to_rpy_deg(Eigen::Quaterniond(R));
    EXPECT_TRUE(std::isfinite(out.roll_deg) && std::isfinite(out.yaw_deg));
    EXPECT_NEAR(out.pitch_deg, pitch, 1e-6);
    EXPECT_LT((rz_ry_rx(out.roll_deg, out.pitch_deg, out.yaw_deg) - R).norm(), 1e-6);
  }
}

TEST(Pose, RotationAngleOfKnownRotations) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const auto about = [&](double deg) { return Eigen::Quaterniond(Eigen::AngleAxisd(rad(deg), axis)); };
  EXPECT_NEAR(rotation_angle_deg(id, id), 0, 1e-12);
  EXPECT_NEAR(rotation_angle_deg(id, about(90)), 90, 1e-10);
  EXPECT_NEAR(rotation_angle_deg(id, about(180)), 180, 1e-10);
  EXPECT_NEAR(rotation_angle_deg(id, about(270)), 90, 1e-10);  // the short way round
  EXPECT_NEAR(rotation_angle_deg(about(30), about(75)), 45, 1e-10);
  EXPECT_NEAR(rotation_angle_deg(about(30), about(75)), rotation_angle_deg(about(75), about(30)), 1e-12);
  Eigen::Quaterniond negated = about(40);
  negated.coeffs() *= -1.0;  // the same rotation
  EXPECT_NEAR(rotation_angle_deg(about(40), negated), 0, 1e-6);
  // Tiny angles must not vanish into acos's flat top.
  EXPECT_NEAR(rotation_angle_deg(id, about(1e-6)), 1e-6, 1e-12);
}

TEST(Pose, TransformCompositionAndInverse) {
  const Transform T_a_b{from_rpy_deg({10, 20, 30}), Eigen::Vector3d(100, -50, 600)};
  const Transform T_b_c{from_rpy_deg({-45, 5, 170}), Eigen::Vector3d(-3, 7, 11)};
  const Eigen::Vector3d X_c(12, -34, 56);
  EXPECT_LT(((T_a_b * T_b_c).apply(X_c) - T_a_b.apply(T_b_c.apply(X_c))).norm(), 1e-9);
  const Transform identity = T_a_b * T_a_b.inverse();
  EXPECT_NEAR(rotation_angle_deg(identity.rotation, Eigen::Quaterniond::Identity()), 0, 1e-6);
  EXPECT_LT(identity.translation_mm.norm(), 1e-9);
  EXPECT_LT((T_a_b.inverse().apply(T_a_b.apply(X_c)) - X_c).norm(), 1e-9);
}

TEST(Camera, DefaultMountingMapsCameraAxesIntoVehicleFrame) {
  const Transform T_H_cam = default_T_H_cam();
  EXPECT_GE(T_H_cam.rotation.w(), 0.0);
  EXPECT_NEAR(T_H_cam.rotation.norm(), 1.0, 1e-12);
  EXPECT_LT((T_H_cam.apply(Eigen::Vector3d(1, 2, 3)) - Eigen::Vector3d(3, 1, 2)).norm(), 1e-12);
  EXPECT_LT(T_H_cam.translation_mm.norm(), 1e-15);
}

// The one convention for printed angles: relative to facing the vehicle squarely, Z-Y-X about H's axes. Each
// rotation is built about an H axis by hand and applied to the facing attitude (the default camera's).
TEST(Camera, MarkerAttitudeIsZeroFacingSquarelyAndEachAngleIsAboutItsHAxis) {
  const Eigen::Quaterniond facing = default_T_H_cam().rotation;
  const auto about = [](const Eigen::Vector3d& axis_H, double deg) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(rad(deg), axis_H));
  };
  const EulerDeg square = marker_attitude_rpy_deg(facing);
  EXPECT_NEAR(square.yaw_deg, 0, 1e-9);
  EXPECT_NEAR(square.pitch_deg, 0, 1e-9);
  EXPECT_NEAR(square.roll_deg, 0, 1e-9);
  const EulerDeg yawed = marker_attitude_rpy_deg(about(Eigen::Vector3d::UnitZ(), 20) * facing);
  EXPECT_NEAR(yawed.yaw_deg, 20, 1e-9);
  EXPECT_NEAR(yawed.pitch_deg, 0, 1e-9);
  EXPECT_NEAR(yawed.roll_deg, 0, 1e-9);
  EXPECT_NEAR(marker_attitude_rpy_deg(about(Eigen::Vector3d::UnitY(), 15) * facing).pitch_deg, 15, 1e-9);
  EXPECT_NEAR(marker_attitude_rpy_deg(about(Eigen::Vector3d::UnitX(), -25) * facing).roll_deg, -25, 1e-9);
  // The controller's yaw (axis_pose, dock's and servo's run.csv) is this yaw.
  const Transform T_H_marker{about(Eigen::Vector3d::UnitZ(), 20) * about(Eigen::Vector3d::UnitY(), 5) * facing,
                             Eigen::Vector3d(600, 0, -67)};
  EXPECT_NEAR(axis_pose(T_H_marker, facing).yaw_deg, 20, 1e-9);
  EXPECT_NEAR(marker_attitude_rpy_deg(T_H_marker.rotation).yaw_deg, 20, 1e-9);
}

}  // namespace
}  // namespace dualeye
