// The fitness landscape on rendered images: its peak sits at the renderer's true pose (within the depth
// resolution that disparity gives) and it falls off around it in every degree of freedom.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/fitness/reference_backend.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scene.hpp"
#include "host/io/image_view.hpp"

namespace dualeye {
namespace {


class RenderedFitness : public ::testing::Test {
 protected:
  void SetUp() override {
    truth_.translation_mm = {25, -15, 620};
    truth_.rotation = from_rpy_deg({4, -6, 8});
    const sim::StereoFrame frame = sim::StereoRenderer(scene_).render(truth_, 11);
    left_ = segment(view_of(frame.left), scene_.marker.classes);
    right_ = segment(view_of(frame.right), scene_.marker.classes);
    backend_.set_frame(left_, right_);
  }
  double fitness(const Transform& T) {
    double f = 0;
    backend_.evaluate(std::span(&T, 1), std::span(&f, 1));
    return f;
  }
  Transform shifted(const Eigen::Vector3d& d_mm, const Eigen::Vector3d& rpy_deg = Eigen::Vector3d::Zero()) {
    Transform T = truth_;
    T.translation_mm += d_mm;
    T.rotation = truth_.rotation * from_rpy_deg({rpy_deg.x(), rpy_deg.y(), rpy_deg.z()});
    return T;
  }

  sim::Scene scene_ = sim::default_scene();
  Transform truth_;
  SegmentedImage left_, right_;
  ReferenceBackend backend_{scene_.rig, scene_.marker, FitnessParams{}};
};

TEST_F(RenderedFitness, TruePoseScoresHigh) { EXPECT_GT(fitness(truth_), 0.8); }

TEST_F(RenderedFitness, PeakOfAnExhaustiveTranslationSearchIsAtTheTruth) {
  double best = -1;
  Eigen::Vector3d best_d = Eigen::Vector3d::Zero();
  for (int dx = -6; dx <= 6; ++dx)
    for (int dy = -6; dy <= 6; ++dy)
      for (int dz = -10; dz <= 10; ++dz) {
        const Eigen::Vector3d d(dx, dy, dz);
        const double f = fitness(shifted(d));
        if (f > best) best = f, best_d = d;
      }
  std::printf("exhaustive 1 mm grid: peak %.4f at offset (%.0f, %.0f, %.0f) mm, truth scores %.4f\n", best,
              best_d.x(), best_d.y(), best_d.z(), fitness(truth_));
  EXPECT_LE(std::abs(best_d.x()), 1.0);
  EXPECT_LE(std::abs(best_d.y()), 1.0);
  EXPECT_LE(std::abs(best_d.z()), 3.5);  // disparity: ~4 mm of depth per pixel at this range
}

TEST_F(RenderedFitness, FallsOffInEveryDegreeOfFreedom) {
  const double at_truth = fitness(truth_);
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const Eigen::Vector3d u = sign * Eigen::Vector3d::Unit(axis);
      const double near_t = fitness(shifted(5 * u)), far_t = fitness(shifted(15 * u));
      const double near_r = fitness(shifted({0, 0, 0}, 4 * u)), far_r = fitness(shifted({0, 0, 0}, 12 * u));
      EXPECT_LT(near_t, at_truth) << "axis " << axis;
      EXPECT_LT(far_t, near_t + 1e-12) << "axis " << axis;
      EXPECT_LT(near_r, at_truth) << "axis " << axis;
      EXPECT_LT(far_r, near_r + 1e-12) << "axis " << axis;
    }
  }
  EXPECT_LT(fitness(shifted({200, 0, 0})), 0.05) << "nothing there: about zero";
}

}  // namespace
}  // namespace dualeye
