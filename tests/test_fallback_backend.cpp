// FallbackBackend: a device backend that is lost mid-run hands over to the CPU backend, and the frame in hand
// is scored there. The primary here is a stand-in that scores like the reference until it "loses" its device,
// so the test needs no GPU; test_vulkan_backend does the same through the real Vulkan backend.
#include <gtest/gtest.h>

#include "engine/fitness/reference_backend.hpp"
#include "engine/tracker/fallback_backend.hpp"
#include "engine/vulkan/vulkan_backend.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye {
namespace {

class LosesDevice final : public FitnessBackend {
 public:
  LosesDevice(const perf::BenchFrame& f, int calls_before_loss)
      : inner_(f.scene.rig, f.scene.marker, {}), calls_left_(calls_before_loss) {}
  const char* name() const override { return "stand-in"; }
  void set_frame(const SegmentedImage& l, const SegmentedImage& r) override { inner_.set_frame(l, r); }
  void evaluate(std::span<const Transform> poses, std::span<double> fitness) override {
    if (calls_left_-- <= 0) throw VulkanDeviceLost("vkQueueSubmit: VK_ERROR_DEVICE_LOST");
    inner_.evaluate(poses, fitness);
  }

 private:
  ReferenceBackend inner_;
  int calls_left_;
};

TEST(FallbackBackend, HandsOverOnDeviceLossAndScoresTheFrameInHand) {
  const perf::BenchFrame& f = perf::bench_frame();
  std::vector<std::string> notices;
  int fallbacks_made = 0;
  FallbackBackend backend(
      std::make_unique<LosesDevice>(f, 1),
      [&] {
        ++fallbacks_made;
        return std::make_unique<ReferenceBackend>(f.scene.rig, f.scene.marker, FitnessParams{});
      },
      [&](const std::string& line) { notices.push_back(line); });
  backend.set_frame(f.left, f.right);
  EXPECT_STREQ(backend.name(), "stand-in");

  ReferenceBackend truth(f.scene.rig, f.scene.marker, {});
  truth.set_frame(f.left, f.right);
  const std::vector<Transform> poses = perf::population_near(f.T_cam_marker_truth, 20);
  std::vector<double> expected(poses.size()), got(poses.size(), -9);
  truth.evaluate(poses, expected);

  backend.evaluate(poses, got);  // the primary's last good call
  EXPECT_EQ(got, expected);
  EXPECT_FALSE(backend.fell_back());

  std::fill(got.begin(), got.end(), -9);
  backend.evaluate(poses, got);  // lost here: the fallback must score this call on the frame set before
  EXPECT_TRUE(backend.fell_back());
  EXPECT_EQ(got, expected);
  EXPECT_STREQ(backend.name(), "reference");
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0], "stand-in: vkQueueSubmit: VK_ERROR_DEVICE_LOST; continuing on reference");

  backend.set_frame(f.left, f.right);
  backend.evaluate(poses, got);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(fallbacks_made, 1) << "the fallback is made once";
  EXPECT_EQ(notices.size(), 1u) << "and reported once";
}

TEST(FallbackBackend, OtherErrorsPassThrough) {
  const perf::BenchFrame& f = perf::bench_frame();
  FallbackBackend backend(
      std::make_unique<ReferenceBackend>(f.scene.rig, f.scene.marker, FitnessParams{}),
      [&] { return std::make_unique<ReferenceBackend>(f.scene.rig, f.scene.marker, FitnessParams{}); },
      [](const std::string&) { FAIL() << "no fallback expected"; });
  backend.set_frame(f.left, f.right);
  std::vector<Transform> poses(3);
  std::vector<double> fitness(2);
  EXPECT_THROW(backend.evaluate(poses, fitness), std::invalid_argument);
  EXPECT_FALSE(backend.fell_back());
}

}  // namespace
}  // namespace dualeye
