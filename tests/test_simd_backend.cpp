// The simd backend against the scalar reference on rendered frames. The simd backend is bit-identical to the
// reference: the same circles (every double), the same counts, bounds_signature of the reference's circle and
// the same fitness, compared with ==, no tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "engine/fitness/reference_backend.hpp"
#include "engine/fitness/simd/kernel_tables.hpp"
#include "engine/fitness/simd/simd_backend.hpp"
#include "engine/fitness/simd/simd_kernels.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye {
namespace {

std::vector<Transform> near_truth(std::size_t n, unsigned seed) {
  return perf::population_near(perf::bench_frame().T_cam_marker_truth, n, seed);
}

void expect_same_circle(const Circle& a, const Circle& b, const std::string& where) {
  EXPECT_EQ(a.cx_px, b.cx_px) << where;
  EXPECT_EQ(a.cy_px, b.cy_px) << where;
  EXPECT_EQ(a.r_px, b.r_px) << where;
}

void expect_same_counts(const DiskCounts& a, const DiskCounts& b, const std::string& where) {
  EXPECT_EQ(a.inside_class, b.inside_class) << where;
  EXPECT_EQ(a.inside_area, b.inside_area) << where;
  EXPECT_EQ(a.ring_class, b.ring_class) << where;
}

// The simd kernels' camera on the image's tables (kept in `table`); no lens model: count_circle needs none.
simd::KernelCamera kernel_camera(const SegmentedImage& image, std::vector<std::uint16_t>& table) {
  simd::KernelCamera camera;
  camera.width = image.width(), camera.height = image.height();
  simd::attach_tables(image, table, camera);
  return camera;
}

// An image whose every pixel is in each class with probability 1/2: every span end changes a count.
SegmentedImage random_classes(int width, int height, int classes, unsigned seed) {
  SegmentedImage image(width, height, classes);
  std::mt19937 rng(seed);
  for (int k = 0; k < image.num_classes(); ++k) {
    for (int row = 0; row < image.height(); ++row) {
      std::int32_t* prefix = image.prefix_row(k, row);
      for (int col = 0; col < image.width(); ++col) {
        prefix[col + 1] = prefix[col] + static_cast<std::int32_t>(rng() % 2);
      }
    }
  }
  return image;
}

// Every trace, and fitness from evaluate, equal to the reference's; visible counts the visible spheres.
void expect_identical(const std::vector<Transform>& poses, int threads, std::size_t& visible,
                      const FitnessParams& params = {}) {
  const perf::BenchFrame& f = perf::bench_frame();
  ReferenceBackend reference(f.scene.rig, f.scene.marker, params);
  reference.set_frame(f.left, f.right);
  SimdBackend simd(f.scene.rig, f.scene.marker, params, threads);
  simd.set_frame(f.left, f.right);
  std::vector<double> fitness(poses.size());
  simd.evaluate(poses, fitness);
  const PoseTraces traces = simd.trace(poses);
  const std::size_t spheres = f.scene.marker.spheres.size();
  ASSERT_EQ(traces.size(), poses.size() * 2 * spheres);
  const int width = f.left.width(), height = f.left.height();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const PoseFitness truth = reference.evaluate_detail(poses[i]);
    ASSERT_EQ(fitness[i], truth.fitness) << "pose " << i;
    for (int cam = 0; cam < 2; ++cam) {
      for (std::size_t s = 0; s < spheres; ++s) {
        const std::string where = "pose " + std::to_string(i) + " camera " + std::to_string(cam) + " sphere " +
                                  std::to_string(s);
        const SphereTrace& t = traces[(i * 2 + cam) * spheres + s];
        const SphereSilhouette& ref = truth.silhouettes[cam][s];
        ASSERT_EQ(t.visible, ref.visible) << where;
        if (!ref.visible) continue;
        ++visible;
        expect_same_circle(t.circle, ref.circle, where);
        expect_same_counts(t.counts, truth.counts[cam][s], where);
        EXPECT_EQ(t.bounds_signature, bounds_signature(ref.circle, params.ring_scale, width, height)) << where;
      }
    }
  }
}

TEST(SimdBackend, DispatchesToAnInstructionSet) {
  const perf::BenchFrame& f = perf::bench_frame();
  SimdBackend simd(f.scene.rig, f.scene.marker, FitnessParams{}, 1);
  EXPECT_STRNE(simd.target(), "");
  EXPECT_STREQ(simd.name(), "simd");
}

TEST(SimdBackend, IdenticalToReferenceNearTheTruth) {
  for (int threads : {1, 2}) {
    for (std::size_t n : {1u, 7u, 60u, 1000u, 5000u}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + " population " + std::to_string(n));
      std::size_t visible = 0;
      expect_identical(near_truth(n, static_cast<unsigned>(n + threads)), threads, visible);
      EXPECT_GT(visible, 0u);
    }
  }
}

TEST(SimdBackend, IdenticalToReferenceAnywhereInTheSearchSpace) {
  std::size_t visible = 0;
  for (int threads : {1, 2}) {
    for (std::size_t n : {1u, 7u, 60u, 1000u, 5000u}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + " population " + std::to_string(n));
      expect_identical(perf::population_anywhere(n, static_cast<unsigned>(100 + n + threads)), threads, visible);
    }
  }
  EXPECT_GT(visible, 100u);
}

// A frame that scores 4,096 poses or more writes the parts' tables and counts usual disks in parts (lanes across
// circles, the others row by row in the same block): populations of every kind past that size.
TEST(SimdBackend, IdenticalToReferenceInPartsOnLargePopulations) {
  std::size_t visible = 0;
  expect_identical(near_truth(4200, 14), 2, visible);
  expect_identical(perf::population_anywhere(4200, 15), 2, visible);
  EXPECT_GT(visible, 8000u);
}

TEST(SimdBackend, IdenticalToReferenceWithOtherRings) {
  for (double ring_scale : {1.0, 0.5, 2.0, -1.5}) {
    SCOPED_TRACE("ring_scale " + std::to_string(ring_scale));
    FitnessParams params;
    params.ring_scale = ring_scale;
    std::size_t visible = 0;
    expect_identical(near_truth(300, 3), 2, visible, params);
    EXPECT_GT(visible, 0u);
  }
}

// Circles whose centres and radii sit on or 1 ulp off lattice points, where rows' spans end exactly on the
// circle and the sqrt guess must be settled by the predicate.
void check_lattice_circles() {
  const perf::BenchFrame& f = perf::bench_frame();
  std::vector<std::uint16_t> table;
  const simd::KernelCamera camera = kernel_camera(f.left, table);
  const auto around = [](double v) {
    return std::vector<double>{std::nextafter(v, -1e300), v, std::nextafter(v, 1e300)};
  };
  std::vector<double> centres;
  for (double c : {-3.0, 0.0, 100.0, 100.5, 317.0, 639.0, 640.5}) {
    for (double v : around(c)) centres.push_back(v);
  }
  std::vector<double> radii = {0.0, 1e-300, 0.5, 1.0, 2.0};
  for (double r2 : {25.0, 50.0, 65.0, 325.0, 425.0, 1105.0}) {  // sums of two squares in several ways
    for (double v : around(std::sqrt(r2))) radii.push_back(v);
  }
  for (double v : around(20.0)) radii.push_back(v);
  radii.push_back(900.0);
  int checked = 0;
  for (double ring_scale : {1.5, 1.0, 2.0}) {
    for (double cx : centres) {
      for (double cy : centres) {
        for (double r : radii) {
          const Circle circle{cx, cy, r};
          const DiskCounts want = count_disk(f.left, 0, circle, ring_scale);
          const DiskCounts got = simd::count_circle(camera, 0, circle, ring_scale);
          expect_same_counts(got, want,
                             "circle " + std::to_string(cx) + " " + std::to_string(cy) + " " + std::to_string(r));
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// The papers' definition shares FitnessDefinition with the reference, so it too must come out bit-identical.
TEST(SimdBackend, IdenticalToReferenceWithThePapersFitness) {
  FitnessParams params;
  params.definition = "papers";
  for (double reference_mm : {600.0, 350.0}) {
    params.papers_reference_mm = reference_mm;
    std::size_t visible = 0;
    expect_identical(near_truth(300, 5), 2, visible, params);
    expect_identical(perf::population_anywhere(300, 6), 1, visible, params);
    EXPECT_GT(visible, 0u);
  }
}

TEST(SimdBackend, CountsIdenticalOnLatticeCircles) { check_lattice_circles(); }

// Circles whose span ends fall within 1e-3 .. 1e-13 px (about the float error of the fast path and far below it) of a lattice column (chosen through r for a row dy and
// a column offset dx: r = hypot(dx + eps, dy)), and whose top and bottom rows sit a few ulps either side of
// dy^2 = r^2: spans the certified fast path must hand to the exact proof, or certify correctly.
void check_grazing_circles() {
  const perf::BenchFrame& f = perf::bench_frame();
  std::vector<std::uint16_t> table;
  const simd::KernelCamera camera = kernel_camera(f.left, table);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  const auto check = [&](const Circle& circle, double ring_scale) {
    const DiskCounts want = count_disk(f.left, 0, circle, ring_scale);
    const DiskCounts got = simd::count_circle(camera, 0, circle, ring_scale);
    char where[160];
    std::snprintf(where, sizeof where, "circle %.17g %.17g %.17g ring %g", circle.cx_px, circle.cy_px, circle.r_px,
                  ring_scale);
    expect_same_counts(got, want, where);
    ++checked;
  };
  for (double eps : {1e-3, 1e-4, 5e-5, 3e-5, 2e-5, 1e-5, 1e-6, 1e-7, 1e-9, 1e-12, 1e-13, 0.0}) {
    for (double sign : {-1.0, 1.0}) {
      for (int trial = 0; trial < 120; ++trial) {
        // Centres just above a power of two put the left end on a finer float grid than the centre's.
        const double cx = trial % 2 ? 20 + 600 * unit(rng) : (trial % 4 ? 256 : 512) + 8 * unit(rng);
        const double cy = 20 + 440 * unit(rng);
        const double dy = std::floor(cy) + 1 + std::floor(15 * unit(rng)) - cy;  // a row below cy
        const double k = 5 + std::floor(10 * unit(rng));
        const double dx = trial % 3 ? std::ceil(cx) + k - cx : cx - (std::floor(cx) - k);  // to a column right, left
        const double r = std::hypot(dx + sign * eps, dy);
        check({cx, cy, r}, 1.5);
        check({cx, cy, r / 1.5}, 1.5);  // the ring's outer edge grazes instead
        // The last row of the disk: r a few ulps around |dy|, centred on or off a column.
        for (double r_top : {std::nextafter(std::abs(dy), 0.0), std::abs(dy), std::nextafter(std::abs(dy), 1e9)}) {
          check({cx, cy, r_top}, 1.5);
          check({std::round(cx), cy, r_top}, 1.5);
          check({std::round(cx) + sign * eps, cy, r_top}, 1.0);
        }
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(SimdBackend, CountsIdenticalWhenSpanEndsGrazeTheLattice) { check_grazing_circles(); }

// Circles whose reach ends a fraction or an ulp either side of where the kernel stops clamping columns (a
// column of slack inside the image on the left, two on the right, rows from 0 to height - 1).
// The rendered frames have no class pixels at their borders, so the image here is random pixels of two classes.
void check_image_edge_circles() {
  const SegmentedImage image = random_classes(97, 71, 2, 5);
  std::vector<std::uint16_t> table;
  const simd::KernelCamera camera = kernel_camera(image, table);
  const double width = camera.width, height = camera.height;
  int checked = 0;
  for (double ring_scale : {1.5, 1.0}) {
    for (double r : {3.25, 10.5, 21.5}) {
      const double reach = std::max(r, ring_scale * r);
      std::vector<double> xs = {width / 2}, ys = {height / 2};
      for (double e : {-3.0, -1.5, -0.5, -1e-9, 0.0, 1e-9, 0.5}) {
        xs.push_back(reach + 1 + e), xs.push_back(width - reach - 2 + e);
        ys.push_back(reach + 1 + e), ys.push_back(height - 2 - reach + e);
      }
      for (double cx : xs) {
        for (double cy : ys) {
          for (int c = 0; c < image.num_classes(); ++c) {
            const Circle circle{cx, cy, r};
            char where[160];
            std::snprintf(where, sizeof where, "circle %.17g %.17g %.17g ring %g class %d", cx, cy, r, ring_scale, c);
            expect_same_counts(simd::count_circle(camera, c, circle, ring_scale),
                               count_disk(image, c, circle, ring_scale), where);
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(SimdBackend, CountsIdenticalAtTheImageEdges) { check_image_edge_circles(); }

// The kernel counts a disk of a usual size inside the image in parts (core rectangle, caps of rows, lenses of
// columns; disk_parts-inl.h) and others row by row. Disks of every size either side of the limits of the parts
// (radius 2, an outer reach of 180 px), on a random image of three classes where every pixel matters, with rings
// and without: each count must be the reference's.
void check_disk_sizes() {
  const SegmentedImage image = random_classes(640, 480, 3, 11);
  std::mt19937 rng(11);
  std::vector<std::uint16_t> table;
  const simd::KernelCamera camera = kernel_camera(image, table);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  for (double ring_scale : {1.5, 1.0, 2.0}) {
    for (double r :
         {1.99, 2.0, 2.01, 3.7, 11.2, 21.8, 44.4, 89.99, 90.0, 90.01, 119.99, 120.0, 120.01, 179.99, 180.01}) {
      for (int trial = 0; trial < 12; ++trial) {
        const double reach = std::max(r, ring_scale * r) + 2;
        const double cx = reach + (image.width() - 2 * reach) * unit(rng);
        const double cy = reach + (image.height() - 2 * reach) * unit(rng);
        const Circle circle{cx, cy, r};
        char where[160];
        std::snprintf(where, sizeof where, "circle %.17g %.17g %.17g ring %g", cx, cy, r, ring_scale);
        for (int c = 0; c < image.num_classes(); ++c) {
          expect_same_counts(simd::count_circle(camera, c, circle, ring_scale),
                             count_disk(image, c, circle, ring_scale), where);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(SimdBackend, CountsIdenticalForDisksOfEverySize) { check_disk_sizes(); }

// The kernels differ per instruction set (lane counts; the scalar target certifies spans one by one): every
// target compiled in that this machine runs, the scalar one always among them, must give the reference's counts
// and fitness.
TEST(SimdBackend, EveryTargetIdenticalToReference) {
  std::vector<std::string> covered;
  for (const char* target : simd::runnable_targets()) {
    SCOPED_TRACE(target);
    simd::dispatch_to_for_test(target);
    ASSERT_STREQ(simd::dispatched_target(), target);
    covered.push_back(target);
    std::size_t visible = 0;
    expect_identical(near_truth(200, 11), 1, visible);
    expect_identical(perf::population_anywhere(200, 12), 1, visible);
    expect_identical(perf::population_anywhere(4200, 13), 1, visible);  // in parts (see above)
    EXPECT_GT(visible, 0u);
    check_lattice_circles();
    check_grazing_circles();
    check_image_edge_circles();
    check_disk_sizes();
  }
  simd::dispatch_to_for_test(nullptr);
  EXPECT_NE(std::find(covered.begin(), covered.end(), "SCALAR"), covered.end());
  EXPECT_GE(covered.size(), 2u);
}

TEST(SimdBackend, RejectsFramesAsTheReferenceDoes) {
  const perf::BenchFrame& f = perf::bench_frame();
  ReferenceBackend reference(f.scene.rig, f.scene.marker, FitnessParams{});
  SimdBackend simd(f.scene.rig, f.scene.marker, FitnessParams{});
  const SegmentedImage small(320, 240, static_cast<int>(f.scene.marker.classes.size()));
  const SegmentedImage one_class(f.left.width(), f.left.height(), 1);
  const auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  for (const auto& frames : {std::pair{&small, &f.right}, std::pair{&f.left, &small},
                             std::pair{&one_class, &f.right}, std::pair{&f.left, &one_class}}) {
    // Plain names, not a structured binding: clang before 16 cannot capture a binding in a lambda.
    const auto* left = frames.first;
    const auto* right = frames.second;
    const std::string want = message([&] { reference.set_frame(*left, *right); });
    EXPECT_NE(want, "no throw");
    EXPECT_EQ(message([&] { simd.set_frame(*left, *right); }), want);
  }
}

TEST(SimdBackend, EvaluateChecksSizesAndFrame) {
  const perf::BenchFrame& f = perf::bench_frame();
  SimdBackend simd(f.scene.rig, f.scene.marker, FitnessParams{});
  const std::vector<Transform> poses(3);
  std::vector<double> fitness(3);
  EXPECT_THROW(simd.evaluate(poses, fitness), std::logic_error);
  simd.set_frame(f.left, f.right);
  std::vector<double> short_fitness(2);
  EXPECT_THROW(simd.evaluate(poses, short_fitness), std::invalid_argument);
  EXPECT_NO_THROW(simd.evaluate(poses, fitness));
}

}  // namespace
}  // namespace dualeye
