// The coarse level of the fitness (engine/fitness/coarse_level.hpp) against constructed truths: a point seen at a
// coarse pixel's centre through the fine camera is seen at that coarse pixel through the coarse one; class
// membership by hand-counted blocks; and the reference fitness of the rendered truth on the coarse level.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "engine/fitness/coarse_level.hpp"
#include "engine/fitness/reference_backend.hpp"
#include "engine/geometry/camera_model.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye {
namespace {

// Odd width: the last fine column is no whole coarse pixel.
CameraIntrinsics distorted_camera() {
  return {.width_px = 641, .height_px = 480, .fx_px = 700, .fy_px = 690, .cx_px = 322.7, .cy_px = 236.1,
          .distortion = {-0.2, 0.05, 0.001, -0.002, 0.0}};
}

TEST(CoarseLevel, ACoarsePixelCentreSeenThroughTheFineCameraLandsOnThatCoarsePixel) {
  const CameraIntrinsics fine = distorted_camera();
  for (int factor : {2, 3, 4}) {
    const CameraModel fine_model(fine), coarse_model(coarse_intrinsics(fine, factor));
    EXPECT_EQ(coarse_model.intrinsics().width_px, 641 / factor);
    EXPECT_EQ(coarse_model.intrinsics().height_px, 480 / factor);
    for (const auto& [C, R] : {std::pair{0, 0}, std::pair{37, 21}, std::pair{150 / factor * 2, 100}}) {
      // The fine point at the centre of the coarse pixel's block, back into a ray, then through the coarse camera.
      const Eigen::Vector2d centre(factor * C + (factor - 1) / 2.0, factor * R + (factor - 1) / 2.0);
      const Eigen::Vector2d xy = fine_model.undistort_pixel(centre);
      Eigen::Vector2d coarse;
      ASSERT_TRUE(coarse_model.project(Eigen::Vector3d(xy.x() * 500, xy.y() * 500, 500), coarse));
      EXPECT_NEAR(coarse.x(), C, 1e-6) << "factor " << factor;
      EXPECT_NEAR(coarse.y(), R, 1e-6) << "factor " << factor;
    }
  }
  EXPECT_THROW(coarse_intrinsics(fine, 0), std::invalid_argument);
  EXPECT_THROW(coarse_intrinsics(fine, 481), std::invalid_argument);
}

// Tables written from a per-class mask, as segment_into would.
SegmentedImage image_of(const std::vector<std::vector<std::string>>& masks) {
  const int height = static_cast<int>(masks[0].size()), width = static_cast<int>(masks[0][0].size());
  SegmentedImage image(width, height, static_cast<int>(masks.size()));
  for (int k = 0; k < image.num_classes(); ++k)
    for (int row = 0; row < height; ++row)
      for (int col = 0; col < width; ++col)
        image.prefix_row(k, row)[col + 1] = image.prefix_row(k, row)[col] + (masks[k][row][col] == '#');
  return image;
}

TEST(CoarseLevel, ACoarsePixelIsInAClassWhenHalfItsFinePixelsAre) {
  // Factor 2 over 7 x 4: class 0's blocks hold 4, 2, 1 fine pixels (top) and 0, 0, 3 (bottom), class 1's 0, 3, 2
  // and 1, 0, 4; column 6 is past the last whole block, so its pixels count nowhere.
  const SegmentedImage fine = image_of({{"##.#..#",
                                         "##.##.#",
                                         "....#.#",
                                         "....##."},
                                        {"..##.#.",
                                         "...#.#.",
                                         "#...##.",
                                         "....##."}});
  SegmentedImage coarse;
  downsample_into(fine, 2, coarse);
  ASSERT_EQ(coarse.width(), 3);
  ASSERT_EQ(coarse.height(), 2);
  const auto in = [&](int k, int row, int col) { return coarse.row_count(k, row, col, col); };
  EXPECT_EQ(in(0, 0, 0), 1);
  EXPECT_EQ(in(0, 0, 1), 1);  // 2 of 4: half
  EXPECT_EQ(in(0, 0, 2), 0);  // 1 of 4
  EXPECT_EQ(coarse.row_count(0, 1, 0, 2), 1);  // 0, 0, 3
  EXPECT_EQ(in(0, 1, 2), 1);
  EXPECT_EQ(in(1, 0, 0), 0);
  EXPECT_EQ(in(1, 0, 1), 1);
  EXPECT_EQ(in(1, 0, 2), 1);
  EXPECT_EQ(in(1, 1, 0), 0);  // 1 of 4
  EXPECT_EQ(in(1, 1, 2), 1);
  // Labels: the first class a coarse pixel is in.
  EXPECT_EQ(coarse.labels(), (std::vector<std::uint8_t>{1, 1, 2, 0, 0, 1}));
  // Factor 3: a block of 9 needs 5 (class 0 holds 4, class 1 holds 5).
  const SegmentedImage nine = image_of({{"###", "#..", "..."}, {"###", "##.", "..."}});
  downsample_into(nine, 3, coarse);
  EXPECT_EQ(coarse.row_count(0, 0, 0, 0), 0);
  EXPECT_EQ(coarse.row_count(1, 0, 0, 0), 1);
}

// The renderer's truth scores on the coarse level about as on the full image, and far above a pose 40 mm off.
TEST(CoarseLevel, TheRenderedTruthScoresOnTheCoarseLevelAsOnTheFullImage) {
  const perf::BenchFrame& f = perf::bench_frame();
  ReferenceBackend full(f.scene.rig, f.scene.marker, FitnessParams{});
  full.set_frame(f.left, f.right);
  Transform off = f.T_cam_marker_truth;
  off.translation_mm.x() += 40;
  const std::vector<Transform> poses{f.T_cam_marker_truth, off};
  std::vector<double> fine(2), coarse(2);
  full.evaluate(poses, fine);
  for (int factor : {2, 4}) {
    ReferenceBackend level(coarse_rig(f.scene.rig, factor), f.scene.marker, FitnessParams{});
    SegmentedImage left, right;
    downsample_into(f.left, factor, left);
    downsample_into(f.right, factor, right);
    level.set_frame(left, right);
    level.evaluate(poses, coarse);
    std::printf("factor %d: truth %.3f (full %.3f), 40 mm off %.3f (full %.3f)\n", factor, coarse[0], fine[0],
                coarse[1], fine[1]);
    EXPECT_NEAR(coarse[0], fine[0], 0.1) << factor;
    EXPECT_LT(coarse[1], coarse[0] - 0.3) << factor;
  }
}

}  // namespace
}  // namespace dualeye
