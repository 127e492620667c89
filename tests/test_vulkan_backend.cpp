// The Vulkan backend against the scalar reference, on rendered frames, on whatever Vulkan device the machine
// has (lavapipe in CI: these tests fail, never skip, without one).
//
// What must agree, and why:
// - Counts: the device computes the circle in float, the reference in double, so a span end can move by one
//   lattice point when a circle edge passes within ~1e-4 px of a pixel centre. Where the bounds signature of
//   the device's spans equals the reference's (same rows, same clipped disk and outer spans) the class counts
//   must be identical; so must the lattice area when the whole outer disk lies in the image (the signature then
//   covers every row of it; a clipped disk's area also has rows and columns the signature does not see, each
//   end of which may move by a point: allowed 4 + 0.01 r points). Over each test's populations together, at
//   least 99 % of the spheres both see must match signatures, so a broken kernel cannot pass by disagreeing
//   everywhere (on lavapipe about 99.6 % do: the misses are circle edges within float's ~1e-5 px of a pixel).
// - Fitness: a pose whose spheres all match signatures must score within 1e-5 (float rounding of a few
//   divisions of counts below 2^24). Otherwise each sphere may be off by kFlips lattice points (inside, ring
//   or area) plus the clipped-area allowance, over its own area, divided by the 2 x spheres it is averaged over.
// - Visibility: the same, unless the reference's deciding quantity (the cone's k / |C|^2 and D / Cz^2, a
//   silhouette vertex's distance to the lens model's valid radius) is within 1e-4 relative of its threshold,
//   where float may fall either way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "engine/fitness/agreement.hpp"
#include "engine/fitness/reference_backend.hpp"
#include "engine/tracker/fallback_backend.hpp"
#include "engine/tracker/make_backend.hpp"
#include "engine/vulkan/context.hpp"
#include "engine/vulkan/fitness_kernel.hpp"
#include "engine/vulkan/vulkan_backend.hpp"
#include "host/perf/bench_frame.hpp"
#include "host/sim/scene.hpp"

namespace dualeye {
namespace {

constexpr double kMatchedFitnessTolerance = 1e-5;
constexpr double kFlips = 3;
constexpr double kVisibilityMargin = 1e-4;
constexpr double kMinSignatureAgreement = 0.99;

std::unique_ptr<VulkanBackend> make_vulkan(const StereoRig& rig, const Marker& marker, const std::string& selector) {
  try {
    return VulkanBackend::create(rig, marker, FitnessParams{}, selector);
  } catch (const VulkanUnavailable& e) {
    ADD_FAILURE() << "no usable Vulkan device (CI installs lavapipe: mesa-vulkan-drivers): " << e.what();
    return nullptr;
  }
}

// How close the reference's visibility decision of one sphere was, relative to its thresholds.
double visibility_margin(const CameraModel& camera, const Eigen::Vector3d& C, double r, const Ellipse& e) {
  const double k = C.squaredNorm() - r * r, D = C.z() * C.z() - r * r;
  double margin = std::min(std::abs(k) / C.squaredNorm(), std::abs(D) / (C.z() * C.z()));
  if (!(k > 0) || !(C.z() > 0) || !(D > 0)) return margin;
  const Eigen::Vector2d minor(-e.major_axis.y(), e.major_axis.x());
  const Eigen::Vector2d vertices[4] = {e.center + e.semi_major * e.major_axis, e.center - e.semi_major * e.major_axis,
                                       e.center + e.semi_minor * minor, e.center - e.semi_minor * minor};
  for (const Eigen::Vector2d& v : vertices) {
    margin = std::min(margin, std::abs(v.norm() - camera.max_valid_radius()) / camera.max_valid_radius());
  }
  return margin;
}

struct Agreement {
  long visible = 0, signature_matches = 0, visibility_near_threshold = 0, poses = 0;
  double max_fitness_diff = 0;
  Agreement& operator+=(const Agreement& o) {
    visible += o.visible, signature_matches += o.signature_matches, poses += o.poses;
    visibility_near_threshold += o.visibility_near_threshold;
    max_fitness_diff = std::max(max_fitness_diff, o.max_fitness_diff);
    return *this;
  }
};

class VulkanAgainstReference : public ::testing::Test {
 protected:

  // Runs the comparison for one population on `rig` and `marker` (the rendered frames serve any rig of their size,
  // and any marker whose classes they were segmented for).
  Agreement compare(const StereoRig& rig, const std::vector<Transform>& poses) {
    return compare(rig, scene_.marker, poses);
  }
  Agreement compare(const StereoRig& rig, const Marker& marker, const std::vector<Transform>& poses) {
    Agreement a;
    std::unique_ptr<VulkanBackend> vulkan = make_vulkan(rig, marker, "");
    if (!vulkan) return a;
    ReferenceBackend reference(rig, marker, FitnessParams{});
    reference.set_frame(left_, right_);
    vulkan->set_frame(left_, right_);
    std::vector<double> fitness(poses.size());
    vulkan->evaluate(poses, fitness);
    const PoseTraces traces = vulkan->trace(poses);
    const CameraModel cameras[2] = {CameraModel(rig.left), CameraModel(rig.right)};
    const std::size_t n = marker.spheres.size();
    const double ring = FitnessParams{}.ring_scale;
    for (std::size_t p = 0; p < poses.size(); ++p) {
      const PoseFitness ref = reference.evaluate_detail(poses[p]);
      bool all_matched = true;
      double tolerance = 0;
      for (int cam = 0; cam < 2; ++cam) {
        const CameraIntrinsics& in = cameras[cam].intrinsics();
        for (std::size_t s = 0; s < n; ++s) {
          const SphereSilhouette& rs = ref.silhouettes[cam][s];
          const SphereTrace& t = traces[(p * 2 + cam) * n + s];
          if (rs.visible != t.visible) {
            Eigen::Vector3d C = poses[p].apply(marker.spheres[s].center_marker_mm);
            if (cam == 1) C = rig.T_right_left.apply(C);
            const double margin = visibility_margin(cameras[cam], C, 0.5 * marker.spheres[s].diameter_mm,
                                                    rs.ellipse_norm);
            EXPECT_LT(margin, kVisibilityMargin) << "pose " << p << " camera " << cam << " sphere " << s
                                                 << ": reference visible " << rs.visible;
            ++a.visibility_near_threshold;
            all_matched = false;
            tolerance = 1;  // a sphere seen by one side only: its whole score may differ
            continue;
          }
          if (!rs.visible) continue;
          ++a.visible;
          const DiskCounts& rc = ref.counts[cam][s];
          const double r = rs.circle.r_px;
          const double clipped_area_slack = 4 + 0.01 * r;
          tolerance += (kFlips + clipped_area_slack) / std::max<double>(1, static_cast<double>(rc.inside_area)) /
                       (2.0 * static_cast<double>(n));
          if (bounds_signature(rs.circle, ring, in.width_px, in.height_px) != t.bounds_signature) {
            all_matched = false;
            continue;
          }
          ++a.signature_matches;
          EXPECT_EQ(t.counts.inside_class, rc.inside_class) << "pose " << p << " camera " << cam << " sphere " << s;
          EXPECT_EQ(t.counts.ring_class, rc.ring_class) << "pose " << p << " camera " << cam << " sphere " << s;
          const double reach = std::max(1.0, ring) * r + 1;
          const bool whole = rs.circle.cx_px - reach >= 0 && rs.circle.cx_px + reach <= in.width_px - 1 &&
                             rs.circle.cy_px - reach >= 0 && rs.circle.cy_px + reach <= in.height_px - 1;
          if (whole) {
            EXPECT_EQ(t.counts.inside_area, rc.inside_area) << "pose " << p << " camera " << cam << " sphere " << s;
          } else {
            EXPECT_LE(std::abs(t.counts.inside_area - rc.inside_area), clipped_area_slack)
                << "pose " << p << " camera " << cam << " sphere " << s;
          }
        }
      }
      const double diff = std::abs(fitness[p] - ref.fitness);
      a.max_fitness_diff = std::max(a.max_fitness_diff, diff);
      EXPECT_LE(diff, all_matched ? kMatchedFitnessTolerance : tolerance + kMatchedFitnessTolerance)
          << "pose " << p << ": vulkan " << fitness[p] << ", reference " << ref.fitness;
    }
    a.poses = static_cast<long>(poses.size());
    return a;
  }

  static void print(const std::string& what, const Agreement& a) {
    std::printf("%s: %ld poses, %ld visible spheres, %ld signature matches (%.3f %%), %ld visibility flips near a "
                "threshold, max |fitness diff| %.2e\n",
                what.c_str(), a.poses, a.visible, a.signature_matches,
                a.visible ? 100.0 * static_cast<double>(a.signature_matches) / static_cast<double>(a.visible) : 0.0,
                a.visibility_near_threshold, a.max_fitness_diff);
  }
  static void expect_agreement(const Agreement& total) {
    print("all", total);
    EXPECT_GT(total.visible, 0);
    EXPECT_GE(static_cast<double>(total.signature_matches), kMinSignatureAgreement * static_cast<double>(total.visible));
  }

  const sim::Scene& scene_ = perf::bench_frame().scene;
  const Transform& truth_ = perf::bench_frame().T_cam_marker_truth;
  const SegmentedImage& left_ = perf::bench_frame().left;
  const SegmentedImage& right_ = perf::bench_frame().right;
};

TEST_F(VulkanAgainstReference, PopulationsNearTheTruth) {
  Agreement total;
  for (std::size_t n : {1, 7, 64, 1000, 20000}) {
    std::vector<Transform> poses = perf::population_near(truth_, n, static_cast<unsigned>(n));
    poses.front() = truth_;
    const Agreement a = compare(scene_.rig, poses);
    print("near, " + std::to_string(n), a);
    EXPECT_GT(a.visible, 0);
    total += a;
  }
  expect_agreement(total);
}

TEST_F(VulkanAgainstReference, PopulationsUniformOverTheSearchBox) {
  Agreement total;
  for (std::size_t n : {1, 7, 64, 1000, 20000}) {
    const Agreement a = compare(scene_.rig, perf::population_anywhere(n, 100 + static_cast<unsigned>(n)));
    print("uniform, " + std::to_string(n), a);
    total += a;
  }
  expect_agreement(total);
}

// Every term of OpenCV's model (rational, thin prism, tilt) through the float lens model.
TEST_F(VulkanAgainstReference, FullLensModel) {
  StereoRig rig = scene_.rig;
  rig.left.distortion = {-0.12, 0.05, 4e-4, -3e-4, -0.01, 0.02, 0.004, 0.001, 2e-4, -1e-4, 1.5e-4, 5e-5, 0.01, -0.008};
  rig.right.distortion = {-0.1, 0.03, -2e-4, 1e-4, 0.004, 0.01, 0.002, 0.0005, -1e-4, 2e-4, -5e-5, 1e-4, -0.006, 0.01};
  const Agreement near = compare(rig, perf::population_near(truth_, 5000, 3));
  print("full lens model, near", near);
  const Agreement uniform = compare(rig, perf::population_anywhere(5000, 4));
  print("full lens model, uniform", uniform);
  Agreement total = near;
  expect_agreement(total += uniform);
}

// The kernel is built unrolled for markers of 2, 3 and 4 spheres and with a loop for other counts
// (shaders/fitness.comp): each build must agree with the reference. Markers cut from the scene's (its first two
// spheres) and grown from it (copies of its spheres moved 40 mm along x, in the same classes), on the rendered
// frames.
TEST_F(VulkanAgainstReference, EveryBuildOfTheKernelBySphereCount) {
  const std::vector<Transform> near = perf::population_near(truth_, 500, 8);
  for (const std::size_t count : {2u, 4u, 5u}) {
    Marker marker = scene_.marker;
    marker.spheres.resize(std::min(count, marker.spheres.size()));
    for (std::size_t i = 0; marker.spheres.size() < count; ++i) {
      Sphere copy = scene_.marker.spheres[i];
      copy.center_marker_mm.x() += 40.0;
      marker.spheres.push_back(copy);
    }
    const Agreement a = compare(scene_.rig, marker, near);
    print(std::to_string(count) + " spheres", a);
    expect_agreement(a);
  }
}

// The evaluation pipeline counts a disk inside the image in parts (core rectangle, caps, lenses) and every other
// disk (at an edge, r < 2, outer reach over 180 px) row by row; the trace pipeline always walks rows. Poses that
// put circles on each path: the fast pipeline's fitness must agree with the reference on all of them (compare:
// within 1e-5 where every sphere's row spans match, and within the agreement tolerance bench uses everywhere).
TEST_F(VulkanAgainstReference, FastPipelineOnBothDiskPaths) {
  std::vector<Transform> poses = perf::population_near(truth_, 500, 11);
  const std::vector<Transform> anywhere = perf::population_anywhere(3000, 12);
  poses.insert(poses.end(), anywhere.begin(), anywhere.end());
  // On the truth's line of sight in any attitude: from 1/30 to 1/3 of its distance (huge circles) and from 5 to 50
  // times it (tiny ones).
  for (std::size_t i = 0; i < 600; ++i) {
    Transform T = anywhere[i];
    const double decade = std::pow(10.0, static_cast<double>(i % 300) / 299.0);
    T.translation_mm = truth_.translation_mm * (i < 300 ? decade / 30.0 : 5.0 * decade);
    poses.push_back(T);
  }
  // Which path each visible circle takes, by the shader's test in double (a circle within rounding of a bound
  // may go either way on the device; the counts only show that every path is exercised).
  ReferenceBackend reference(scene_.rig, scene_.marker, FitnessParams{});
  reference.set_frame(left_, right_);
  const double ring = FitnessParams{}.ring_scale;
  long parts = 0, edge = 0, tiny = 0, huge = 0;
  std::vector<double> expected(poses.size());
  for (std::size_t p = 0; p < poses.size(); ++p) {
    const PoseFitness ref = reference.evaluate_detail(poses[p]);
    expected[p] = ref.fitness;
    for (int cam = 0; cam < 2; ++cam) {
      const int w = cam == 0 ? scene_.rig.left.width_px : scene_.rig.right.width_px;
      const int h = cam == 0 ? scene_.rig.left.height_px : scene_.rig.right.height_px;
      for (const SphereSilhouette& rs : ref.silhouettes[cam]) {
        if (!rs.visible) continue;
        const double cx = rs.circle.cx_px, cy = rs.circle.cy_px, r = rs.circle.r_px, reach = std::max(1.0, ring) * r;
        const bool inside = std::floor(cy - reach) - 1 >= 0 && std::ceil(cy + reach) + 1 < h && cx - reach >= 1 &&
                            cx + reach + 2 <= w;
        if (r < 2) {
          ++tiny;
        } else if (reach > 180) {
          ++huge;
        } else if (!inside) {
          ++edge;
        } else {
          ++parts;
        }
      }
    }
  }
  std::printf("circles: %ld in parts, %ld at an edge, %ld under 2 px, %ld over 180 px\n", parts, edge, tiny, huge);
  EXPECT_GT(parts, 1000);
  EXPECT_GT(edge, 100);
  EXPECT_GT(tiny, 100);
  EXPECT_GT(huge, 50);
  const Agreement a = compare(scene_.rig, poses);
  print("both disk paths", a);
  expect_agreement(a);

  std::unique_ptr<VulkanBackend> vulkan = make_vulkan(scene_.rig, scene_.marker, "");
  ASSERT_NE(vulkan, nullptr);
  vulkan->set_frame(left_, right_);
  std::vector<double> fitness(poses.size());
  vulkan->evaluate(poses, fitness);
  for (std::size_t p = 0; p < poses.size(); ++p) {
    EXPECT_LE(std::abs(fitness[p] - expected[p]), agreement_tolerance("vulkan")) << "pose " << p;
  }
}

// The fitness of `poses` from one FitnessKernel built with `tables` memory and `reads`; storage: whether it read
// the tables as a storage texel buffer.
std::vector<float> kernel_fitness(const vk::VulkanContext& context, const sim::Scene& scene, const SegmentedImage& left,
                                  const SegmentedImage& right, const std::vector<Transform>& poses, vk::Memory tables,
                                  vk::TableReads reads, bool* storage = nullptr) {
  vk::FitnessKernel kernel(context, scene.rig, scene.marker, FitnessParams{}, tables, reads);
  if (storage != nullptr) *storage = kernel.reads_storage_texels();
  kernel.set_frame(left, right);
  vk::DeviceBuffer pose_buffer(context, poses.size() * vk::FitnessKernel::kPoseFloats * sizeof(float));
  vk::DeviceBuffer fitness(context, poses.size() * sizeof(float));
  vk::FitnessKernel::pack_poses(poses, pose_buffer.as<float>());
  vk::CommandStream stream(context);
  const VkCommandBuffer cmd = stream.begin();
  kernel.record(cmd, pose_buffer, fitness, static_cast<std::uint32_t>(poses.size()));
  vk::compute_barrier(cmd);
  stream.submit_and_wait();
  const std::span<const float> out = fitness.as<const float>();
  return std::vector<float>(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(poses.size()));
}

// The staging path (what a discrete GPU without host-visible device-local memory takes), forced on this device:
// tables copied from a staging buffer must score every pose exactly as tables written in place, and the truth
// well (so that two kernels reading no tables at all could not agree by both scoring nothing).
TEST_F(VulkanAgainstReference, StagedTablesScoreAsTablesWrittenInPlace) {
  const vk::VulkanContext context("");
  EXPECT_FALSE(vk::DeviceBuffer(context, 64, vk::Memory::kDeviceOnly).mapped());
  const std::vector<Transform> poses = perf::population_near(truth_, 1000, 5);
  const auto score = [&](vk::Memory tables) {
    return kernel_fitness(context, scene_, left_, right_, poses, tables, vk::TableReads::kStorageWhereSupported);
  };
  const std::vector<float> in_place = score(vk::Memory::kDeviceLocal), staged = score(vk::Memory::kDeviceOnly);
  EXPECT_GT(in_place.front(), 0.5f) << "the truth scores poorly: the tables were not read";
  for (std::size_t i = 0; i < poses.size(); ++i) EXPECT_EQ(staged[i], in_place[i]) << "pose " << i;
}

// The kernel for devices without r16ui storage texel buffers (texelFetch from a uniform texel buffer), forced on
// lavapipe, which has them: it must score every pose exactly as the kernel reading storage texels does, on both
// disk paths (poses near the truth and anywhere), and the truth well.
TEST_F(VulkanAgainstReference, SampledTablesScoreAsStorageTables) {
  const vk::VulkanContext context("");
  std::vector<Transform> poses = perf::population_near(truth_, 1000, 6);
  const std::vector<Transform> anywhere = perf::population_anywhere(1000, 7);
  poses.insert(poses.end(), anywhere.begin(), anywhere.end());
  bool storage = false, sampled_storage = true;
  const auto score = [&](vk::TableReads reads, bool* storage_used) {
    return kernel_fitness(context, scene_, left_, right_, poses, vk::Memory::kDeviceLocal, reads, storage_used);
  };
  const std::vector<float> from_storage = score(vk::TableReads::kStorageWhereSupported, &storage);
  const std::vector<float> sampled = score(vk::TableReads::kSampled, &sampled_storage);
  EXPECT_FALSE(sampled_storage);
  if (!storage) GTEST_SKIP() << "device '" << context.info().name << "' has no r16ui storage texel buffers";
  EXPECT_GT(from_storage.front(), 0.5f) << "the truth scores poorly: the tables were not read";
  for (std::size_t i = 0; i < poses.size(); ++i) EXPECT_EQ(sampled[i], from_storage[i]) << "pose " << i;
}

TEST(VulkanDevices, SelectedByIndexAndByNameIgnoringCase) {
  std::vector<VulkanDeviceInfo> devices;
  try {
    devices = list_vulkan_devices();
  } catch (const VulkanUnavailable& e) {
    FAIL() << "no Vulkan driver (CI installs lavapipe: mesa-vulkan-drivers): " << e.what();
  }
  ASSERT_FALSE(devices.empty()) << "no Vulkan device";
  const sim::Scene scene = sim::default_scene();
  std::unique_ptr<VulkanBackend> first = make_vulkan(scene.rig, scene.marker, "0");
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->device().index, 0);
  EXPECT_EQ(first->device().name, devices[0].name);

  // lavapipe where it is listed (CI), else the first device's name; either way in another case.
  const auto lavapipe = std::find_if(devices.begin(), devices.end(),
                                     [](const VulkanDeviceInfo& d) { return d.name.find("llvmpipe") != std::string::npos; });
  const VulkanDeviceInfo& wanted = lavapipe != devices.end() ? *lavapipe : devices[0];
  std::string selector = lavapipe != devices.end() ? "LLVMpipe" : wanted.name;
  std::transform(selector.begin(), selector.end(), selector.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  std::unique_ptr<VulkanBackend> by_name = make_vulkan(scene.rig, scene.marker, selector);
  ASSERT_NE(by_name, nullptr);
  EXPECT_EQ(by_name->device().name, wanted.name);
}

TEST(VulkanBackendContract, EvaluateBeforeSetFrameIsAnError) {
  const sim::Scene scene = sim::default_scene();
  std::unique_ptr<VulkanBackend> vulkan = make_vulkan(scene.rig, scene.marker, "");
  ASSERT_NE(vulkan, nullptr);
  const Transform pose;
  double fitness = 0;
  EXPECT_THROW(vulkan->evaluate(std::span(&pose, 1), std::span(&fitness, 1)), std::logic_error);
}

TEST(VulkanDevices, UnmatchedSelectorNamesItselfAndListsTheDevices) {
  const sim::Scene scene = sim::default_scene();
  try {
    VulkanBackend::create(scene.rig, scene.marker, FitnessParams{}, "no-such-gpu-9000");
    FAIL() << "a selector matching no device was accepted";
  } catch (const VulkanUnavailable& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no-such-gpu-9000"), std::string::npos) << message;
    for (const VulkanDeviceInfo& d : list_vulkan_devices()) {
      EXPECT_NE(message.find(d.name), std::string::npos) << message;
    }
  }
  EXPECT_THROW(VulkanBackend::create(scene.rig, scene.marker, FitnessParams{}, "7"), VulkanUnavailable);
}

TEST_F(VulkanAgainstReference, DeviceLossFallsBackToSimdWithOneNotice) {
  std::vector<std::string> notices;
  BackendOptions options;
  options.notice = [&](const std::string& line) { notices.push_back(line); };
  std::unique_ptr<FitnessBackend> backend = make_backend("vulkan", scene_.rig, scene_.marker, FitnessParams{}, options);
  auto* fallback = dynamic_cast<FallbackBackend*>(backend.get());
  ASSERT_NE(fallback, nullptr) << "make_backend(\"vulkan\") did not use Vulkan: "
                               << (notices.empty() ? "" : notices.back());
  ASSERT_STREQ(backend->name(), "vulkan");
  backend->set_frame(left_, right_);
  ReferenceBackend reference(scene_.rig, scene_.marker, FitnessParams{});
  reference.set_frame(left_, right_);

  const std::vector<Transform> poses = perf::population_near(truth_, 64, 9);
  std::vector<double> expected(poses.size()), fitness(poses.size());
  reference.evaluate(poses, expected);
  auto* vulkan = dynamic_cast<VulkanBackend*>(&fallback->active());
  ASSERT_NE(vulkan, nullptr);
  vulkan->simulate_device_loss();
  for (int call = 0; call < 2; ++call) {
    backend->evaluate(poses, fitness);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      // simd rounds as the reference does (engine/fitness/simd/simd_backend.hpp).
      EXPECT_NEAR(fitness[i], expected[i], 1e-9) << "call " << call << " pose " << i;
    }
  }
  EXPECT_TRUE(fallback->fell_back());
  EXPECT_STREQ(backend->name(), "simd");
  const long losses = std::count_if(notices.begin(), notices.end(),
                                    [](const std::string& n) { return n.find("lost") != std::string::npos; });
  EXPECT_EQ(losses, 1);
  const auto loss = std::find_if(notices.begin(), notices.end(),
                                 [](const std::string& n) { return n.find("lost") != std::string::npos; });
  ASSERT_NE(loss, notices.end());
  EXPECT_NE(loss->find("simd"), std::string::npos) << *loss;
}

}  // namespace
}  // namespace dualeye
