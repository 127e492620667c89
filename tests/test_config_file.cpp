// Tracker configuration files (host/files/config_file): defaults, the rig and `auto`, and every bad value is a
// UsageError that names the file and the key. tests/test_config_table.cpp reads every key of the tables.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "dualeye/camera.hpp"
#include "host/files/config_file.hpp"
#include "support/loader_fixture.hpp"

namespace dualeye {
namespace {

// load_config has an overload that starts from a given config: the fixture loads over the defaults.
class ConfigFileTest : public test::LoaderTest<static_cast<ConfigFile (*)(const std::string&)>(&load_config)> {
 protected:
  ConfigFileTest() : LoaderTest("io-config", "cfg.yml") {}
};

TEST_F(ConfigFileTest, BackendKeys) {
  EXPECT_EQ(load_config(write("device: 1\n")).tracker.device, "1") << "an index is kept as the selector text";
  EXPECT_EQ(error("cpu_threads: -1\n"), "cpu_threads: must be in 0..256, got -1");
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
  EXPECT_EQ(error("fitness: {ring_scale: 1}\n"), "fitness.ring_scale: must be in (1, 4], got 1");
  EXPECT_EQ(error("fitness: {detect_threshold: .nan}\n"), "fitness.detect_threshold: non-finite value '.nan'");
}

}  // namespace
}  // namespace dualeye
