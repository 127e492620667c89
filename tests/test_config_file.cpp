// Tracker configuration files (host/io/config_file): every key is read, and every bad value is a UsageError that
// names the file and the key.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "dualeye/camera.hpp"
#include "host/io/config_file.hpp"
#include "support/loader_fixture.hpp"

namespace dualeye {
namespace {

class ConfigFileTest : public test::LoaderTest<&load_config> {
 protected:
  ConfigFileTest() : LoaderTest("io-config", "cfg.yml") {}
};

TEST_F(ConfigFileTest, ReadsEveryKey) {
  const ConfigFile config = load_config(write(R"(
search:  {x_mm: [-300, 350], y_mm: [-150, 100], z_mm: [250, 1100], e_max: 0.4}
ga:      {population: 80, generations_per_frame: 7, selection_rate: 0.5, mutation_rate: 0.02,
          bits: 10, seed: 4000000000, frame_budget_ms: 20, reseed_fraction: 0.25}
fitness: {detect_threshold: 0.7, ring_scale: 1.8}
backend: cpu
device: llvmpipe
cpu_threads: 3
rig:     {T_H_cam: {translation_mm: [100, -20, 35], rpy_deg: [0, 0, 0]}}
)"));
  const TrackerConfig& t = config.tracker;
  EXPECT_EQ(t.search.x_mm, (std::array<double, 2>{-300, 350}));
  EXPECT_EQ(t.search.y_mm, (std::array<double, 2>{-150, 100}));
  EXPECT_EQ(t.search.z_mm, (std::array<double, 2>{250, 1100}));
  EXPECT_EQ(t.search.e_max, 0.4);
  EXPECT_EQ(t.ga.population, 80);
  EXPECT_EQ(t.ga.generations_per_frame, 7);
  EXPECT_EQ(t.ga.selection_rate, 0.5);
  EXPECT_EQ(t.ga.mutation_rate, 0.02);
  EXPECT_EQ(t.ga.bits, 10);
  EXPECT_EQ(t.ga.seed, 4000000000u);
  EXPECT_EQ(t.ga.frame_budget_ms, 20);
  EXPECT_EQ(t.ga.reseed_fraction, 0.25);
  EXPECT_EQ(t.fitness.detect_threshold, 0.7);
  EXPECT_EQ(t.fitness.ring_scale, 1.8);
  EXPECT_EQ(t.backend, "cpu");
  EXPECT_EQ(t.device, "llvmpipe");
  EXPECT_EQ(t.cpu_threads, 3);
  ASSERT_TRUE(config.T_H_cam.has_value());
  EXPECT_EQ(config.T_H_cam->translation_mm, Eigen::Vector3d(100, -20, 35));
  EXPECT_LT(rotation_angle_deg(config.T_H_cam->rotation, default_T_H_cam().rotation), 1e-9)
      << "rpy [0, 0, 0] is the contract's default forward-looking mount";
}

TEST_F(ConfigFileTest, BackendKeys) {
  EXPECT_EQ(load_config(write("device: 1\n")).tracker.device, "1") << "an index is kept as the selector text";
  EXPECT_EQ(error("cpu_threads: -1\n"), "cpu_threads: must be in 0..256, got -1");
}

TEST_F(ConfigFileTest, AdaptationRefineAndFilterKeys) {
  const TrackerConfig t = load_config(write(R"(
adaptation: {enabled: false, smoothing: 0.25, hue_margin_deg: 6, max_hue_shift_deg: 20, sat_floor: 0.2,
             val_floor: 0.05, min_fitness: 0.5, reset_frames: 9}
refine:     {enabled: false, max_iterations: 12, step_mm: 0.5, step_deg: 0.25, hold_hidden_rotation: false,
             hidden_score: 0.2}
filter:     {enabled: true, alpha: 0.4, beta: 0.05, rotation_alpha: 0.3, gate_mm: 30, gate_deg: 10}
)")).tracker;
  EXPECT_FALSE(t.adaptation.enabled);
  EXPECT_EQ(t.adaptation.smoothing, 0.25);
  EXPECT_EQ(t.adaptation.hue_margin_deg, 6);
  EXPECT_EQ(t.adaptation.max_hue_shift_deg, 20);
  EXPECT_EQ(t.adaptation.sat_floor, 0.2);
  EXPECT_EQ(t.adaptation.val_floor, 0.05);
  EXPECT_EQ(t.adaptation.min_fitness, 0.5);
  EXPECT_EQ(t.adaptation.reset_frames, 9);
  EXPECT_FALSE(t.refine.enabled);
  EXPECT_EQ(t.refine.max_iterations, 12);
  EXPECT_EQ(t.refine.step_mm, 0.5);
  EXPECT_EQ(t.refine.step_deg, 0.25);
  EXPECT_FALSE(t.refine.hold_hidden_rotation);
  EXPECT_EQ(t.refine.hidden_score, 0.2);
  EXPECT_TRUE(t.filter.enabled);
  EXPECT_EQ(t.filter.alpha, 0.4);
  EXPECT_EQ(t.filter.beta, 0.05);
  EXPECT_EQ(t.filter.rotation_alpha, 0.3);
  EXPECT_EQ(t.filter.gate_mm, 30);
  EXPECT_EQ(t.filter.gate_deg, 10);
  EXPECT_EQ(error("filter: {alpah: 0.4}\n"), "filter.alpah: unknown key");
  EXPECT_EQ(error("adaptation: {reset_frames: 0}\n"), "adaptation.reset_frames: must be >= 1, got 0");
  EXPECT_EQ(error("refine: {step_mm: -1}\n"), "refine.step_mm: must be > 0, got -1");
}

TEST_F(ConfigFileTest, EmptyFileKeepsTheDefaults) {
  const ConfigFile config = load_config(write(""));
  const TrackerConfig defaults;
  EXPECT_EQ(config.tracker.ga.population, defaults.ga.population);
  EXPECT_EQ(config.tracker.search.z_mm, defaults.search.z_mm);
  EXPECT_EQ(config.tracker.backend, defaults.backend);
  EXPECT_FALSE(config.T_H_cam.has_value());
}

TEST_F(ConfigFileTest, YawTurnsTheCameraToStarboard) {
  const ConfigFile config = load_config(write("rig: {T_H_cam: {rpy_deg: [0, 0, 90]}}\n"));
  ASSERT_TRUE(config.T_H_cam.has_value());
  const Eigen::Vector3d optical_axis_in_H = config.T_H_cam->rotation * Eigen::Vector3d::UnitZ();
  EXPECT_LT((optical_axis_in_H - Eigen::Vector3d::UnitY()).norm(), 1e-12) << optical_axis_in_H.transpose();
  EXPECT_EQ(config.T_H_cam->translation_mm, Eigen::Vector3d::Zero());
}

TEST_F(ConfigFileTest, AutoGenerationsIsZero) {
  EXPECT_EQ(load_config(write("ga: {generations_per_frame: auto}\n")).tracker.ga.generations_per_frame, 0);
  EXPECT_EQ(error("ga: {generations_per_frame: fast}\n"), "ga.generations_per_frame: expected an integer, got 'fast'");
}

TEST_F(ConfigFileTest, UnknownKeyIsNamed) {
  EXPECT_EQ(error("ga: {populaton: 80}\n"), "ga.populaton: unknown key");
  EXPECT_EQ(error("serach: {e_max: 0.3}\n"), "serach: unknown key");
  EXPECT_EQ(error("rig: {T_H_cam: {rpy: [0, 0, 0]}}\n"), "rig.T_H_cam.rpy: unknown key");
}

TEST_F(ConfigFileTest, WrongTypeIsNamed) {
  EXPECT_EQ(error("ga: {population: abc}\n"), "ga.population: expected an integer, got 'abc'");
  EXPECT_EQ(error("ga: {population: 60.5}\n"), "ga.population: expected an integer, got '60.5'");
  EXPECT_EQ(error("fitness: {detect_threshold: high}\n"), "fitness.detect_threshold: expected a number, got 'high'");
  EXPECT_EQ(error("search: {x_mm: [-400, 400, 0]}\n"), "search.x_mm: expected a list of 2 numbers");
  EXPECT_EQ(error("ga: 60\n"), "ga: expected a map of keys, got '60'");
  EXPECT_EQ(error("ga: {seed: -1}\n"), "ga.seed: integer -1 out of range");
}

TEST_F(ConfigFileTest, OutOfRangeValueIsNamed) {
  EXPECT_EQ(error("ga: {selection_rate: 1.5}\n"), "ga.selection_rate: must be in (0, 1), got 1.5");
  EXPECT_EQ(error("ga: {population: 3}\n"), "ga.population: must be in 4..1048576, got 3");
  EXPECT_EQ(error("ga: {bits: 17}\n"), "ga.bits: must be in 2..16, got 17");
  EXPECT_EQ(error("search: {z_mm: [1200, 200]}\n"), "search.z_mm: must be [lo, hi] with lo < hi, got [1200, 200]");
  EXPECT_EQ(error("search: {e_max: 0.6}\n"), "search.e_max: must be in (0, 0.57735], got 0.6");
  EXPECT_EQ(error("fitness: {ring_scale: 1}\n"), "fitness.ring_scale: must be > 1, got 1");
  EXPECT_EQ(error("fitness: {detect_threshold: .nan}\n"), "fitness.detect_threshold: non-finite value '.nan'");
}

}  // namespace
}  // namespace dualeye
