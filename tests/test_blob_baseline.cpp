// The feature-based baseline (host/baseline/) against rendered truth: a millimetre or two on clean frames, as a
// user of blob centroids and triangulation would get, and a clear failure when a sphere is hidden.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/stats/quantile.hpp"
#include "host/baseline/blob_triangulation.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"
#include "host/sim/scene.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

TEST(BlobBaseline, CleanFramesWithinTwoMillimetres) {
  const sim::Scene scene = sim::default_scene();
  const sim::StereoRenderer renderer(scene);
  const baseline::BlobTriangulation blobs(scene.rig, scene.marker);
  std::vector<double> errors;
  // In view of both cameras (the right one sits 150 mm to the left-camera frame's +x).
  const Eigen::Vector3d places[] = {{10, 15, 650}, {60, 20, 550}, {90, -30, 800}, {75, 0, 600}, {40, 40, 700}};
  const EulerDeg turns[] = {{3, -4, 5}, {-8, 6, 0}, {0, 10, -12}, {5, 5, 5}, {-3, -9, 15}};
  for (int i = 0; i < 5; ++i) {
    Transform truth;
    truth.translation_mm = places[i];
    truth.rotation = from_rpy_deg(turns[i]);
    const sim::StereoFrame frame = renderer.render(truth, 1 + i);
    const baseline::BlobPose pose = blobs.estimate(view_of(frame.left), view_of(frame.right));
    ASSERT_TRUE(pose.T_cam_marker.has_value()) << pose.failure;
    errors.push_back((pose.T_cam_marker->translation_mm - truth.translation_mm).norm());
    EXPECT_LT(rotation_angle_deg(pose.T_cam_marker->rotation, truth.rotation), 3.0) << "pose " << i;
  }
  for (double e : errors) std::printf("baseline position error %.2f mm\n", e);
  for (double e : errors) EXPECT_LT(e, 4.0);
  EXPECT_LT(stats::median(errors), 2.0);
}

// Two green spheres: the blobs' assignment is found by the smallest rigid-fit residual.
TEST(BlobBaseline, SpheresSharingAColour) {
  const sim::RenderScenario& big = sim::find_render_scenario("big-marker");
  ASSERT_EQ(big.scene.marker.spheres.size(), 4u);
  const Transform truth = big.T_cam_marker(0.5);
  const sim::StereoFrame frame = sim::StereoRenderer(big.scene).render(truth, 3);
  const baseline::BlobPose pose = baseline::BlobTriangulation(big.scene.rig, big.scene.marker)
                                      .estimate(view_of(frame.left), view_of(frame.right));
  ASSERT_TRUE(pose.T_cam_marker.has_value()) << pose.failure;
  EXPECT_LT((pose.T_cam_marker->translation_mm - truth.translation_mm).norm(), 3.0);
  EXPECT_LT(rotation_angle_deg(pose.T_cam_marker->rotation, truth.rotation), 2.0);
}

TEST(BlobBaseline, AHiddenSphereIsAFailureNamingIt) {
  const sim::Scene scene = sim::default_scene();
  Transform truth;
  truth.translation_mm = {10, 15, 650};
  const sim::StereoFrame frame = sim::StereoRenderer(scene).render(truth, 1, {0});
  const baseline::BlobPose pose = baseline::BlobTriangulation(scene.rig, scene.marker)
                                      .estimate(view_of(frame.left), view_of(frame.right));
  EXPECT_FALSE(pose.T_cam_marker.has_value());
  EXPECT_EQ(pose.failure, "no red blob in the left image");
}

}  // namespace
}  // namespace dualeye
