// The config key tables against the file reader, the binary and docs/config.md: every key reads from a file
// into its own field and no other, every range is enforced with the key named, the repro files that once hung
// the tracker are refused at once, the papers' preset and its overrides, and the page's tables are the code's.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dualeye/camera.hpp"
#include "engine/model/config_keys.hpp"
#include "host/io/config_doc.hpp"
#include "host/files/config_file.hpp"
#include "dualeye/errors.hpp"
#include "host/files/file_keys.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// "a.b.c" and "v" as the YAML "a: {b: {c: v}}" (one key per file).
std::string nested(const std::string& dotted, const std::string& value) {
  const auto dot = dotted.find('.');
  if (dot == std::string::npos) return dotted + ": " + value;
  return dotted.substr(0, dot) + ": {" + nested(dotted.substr(dot + 1), value) + "}";
}

// Every key of the file at a valid value that is not its default.
const std::vector<std::pair<std::string, std::string>> kEveryKey = {
    {"preset", "papers"},
    {"search.x_mm", "[-300, 350]"},
    {"search.y_mm", "[-150, 100]"},
    {"search.z_mm", "[250, 1100]"},
    {"search.e_max", "0.4"},
    {"ga.search", "wide"},
    {"ga.population", "80"},
    {"ga.generations_per_frame", "7"},
    {"ga.selection_rate", "0.5"},
    {"ga.mutation_rate", "0.02"},
    {"ga.bits", "10"},
    {"ga.seed", "4000000000"},
    {"ga.frame_budget_ms", "20"},
    {"ga.reseed_fraction", "0.25"},
    {"ga.islands", "3"},
    {"ga.island_restart_frames", "5"},
    {"ga.leader_restart_frames", "2"},
    {"ga.leader_generations", "4"},
    {"ga.polish_rounds", "2"},
    {"ga.pivot_rate", "0.2"},
    {"ga.coarse_level", "2"},
    {"ga.fine_genes", "64"},
    {"ga.pivot_max_deg", "30"},
    {"fitness.detect_threshold", "0.7"},
    {"fitness.ring_scale", "1.8"},
    {"fitness.definition", "papers"},
    {"fitness.papers_reference_mm", "450"},
    {"adaptation.enabled", "false"},
    {"adaptation.smoothing", "0.25"},
    {"adaptation.hue_margin_deg", "6"},
    {"adaptation.max_hue_shift_deg", "20"},
    {"adaptation.sat_floor", "0.2"},
    {"adaptation.val_floor", "0.05"},
    {"adaptation.min_fitness", "0.5"},
    {"adaptation.reset_frames", "9"},
    {"refine.enabled", "false"},
    {"refine.max_iterations", "12"},
    {"refine.step_mm", "0.5"},
    {"refine.step_deg", "0.25"},
    {"refine.hold_hidden_rotation", "false"},
    {"refine.hidden_score", "0.2"},
    {"refine.max_scale_change", "0.1"},
    {"refine.unmix_edges", "false"},
    {"refine.pixel_encoding", "srgb"},
    {"filter.enabled", "true"},
    {"filter.alpha", "0.4"},
    {"filter.beta", "0.05"},
    {"filter.rotation_alpha", "0.3"},
    {"filter.gate_mm", "30"},
    {"filter.gate_deg", "10"},
    {"backend", "cpu"},
    {"device", "llvmpipe"},
    {"cpu_threads", "3"},
    {"rig.T_H_cam.translation_mm", "[100, -20, 35]"},
    {"rig.T_H_cam.rpy_deg", "[0, 0, 90]"},
    {"vehicle", "bluerov2"},
    {"vehicle_damping_scale", "4"},
    {"vehicle_lag_scale", "0.5"},
    {"control.law", "sta"},
    {"control.p_kp", "[0.001, 0.002, 0.003, 0.004]"},
    {"control.kp", "[0.1, 0.2, 0.3, 0.4]"},
    {"control.ki", "[0.01, 0.02, 0.03, 0.04]"},
    {"control.kd", "[0.5, 0.6, 0.7, 0.8]"},
    {"control.onoff_threshold_mm", "7"},
    {"control.sta_beta", "[2, 3, 4, 5]"},
    {"control.sta_k1", "[0.1, 0.1, 0.1, 0.2]"},
    {"control.sta_k2", "[0.3, 0.3, 0.3, 0.4]"},
    {"control.linearise_dead_band", "false"},
    {"control.plugin.path", "./libctl.so"},
    {"control.plugin.params", "gain 2"},
    {"control.driver.path", "./libdrv.so"},
    {"control.driver.params", "port 7"},
    {"docking.servo.x_mm", "650"},
    {"docking.servo.y_mm", "5"},
    {"docking.servo.z_mm", "-60"},
    {"docking.servo.yaw_deg", "2"},
    {"docking.dock_x_mm", "300"},
    {"docking.approach_mm_per_s", "30"},
    {"docking.enter_error_mm", "15"},
    {"docking.enter_hold_s", "0.2"},
    {"docking.not_before_s", "1"},
    {"docking.abort_error_mm", "30"},
    {"docking.docked_x_error_mm", "10"},
    {"docking.docked_yz_error_mm", "12"},
    {"docking.docked_hold_s", "0.4"},
    {"docking.docking_timeout_s", "25"},
    {"docking.stay_s", "4"},
    {"docking.launched_error_mm", "25"},
    {"docking.lost_s", "0.7"},
    {"docking.search_yaw_effort", "0.3"},
    {"docking.search_sweep_s", "6"},
    {"docking.search_timeout_s", "40"},
    {"docking.stale_pose_s", "0.3"},
    {"servo.watchdog_ms", "150"},
    {"servo.pair_tolerance_ms", "4"},
    {"servo.recover_after_s", "2.5"},
    {"servo.min_generations", "3"},
    {"servo.mavlink.endpoint", "127.0.0.1:14550"},
    {"servo.mavlink.system_id", "2"},
    {"servo.mavlink.component_id", "191"},
    {"servo.json.endpoint", "127.0.0.1:9870"},
    {"led.method", "pnp"},
    {"led.white_v_min", "200"},
    {"led.white_s_max", "50"},
    {"led.min_area_px", "5"},
    {"led.max_area_px", "900"},
    {"led.min_circularity", "0.7"},
    {"led.max_jump_px", "25"},
    {"led.history_frames", "8"},
    {"led.hue_half_width_deg", "30"},
    {"led.colour_s_min", "120"},
    {"led.colour_v_min", "80"},
    {"led.colour_radius_factor", "2"},
    {"led.colour_min_px", "6"},
    {"led.colour_reach_px", "5"},
    {"led.relation_tolerance_mm", "15"},
    {"led.relation_min_angle_deg", "10"},
    {"led.velocity_time_constant_s", "0.5"},
    {"led.pnp_max_reprojection_px", "2.5"},
    {"led.max_assignments", "500"},
};

// Every value of a table's struct, by dotted key, as the file writes it.
template <class Root>
void add_values(std::map<std::string, std::string>& out, std::span<const config::Key<Root>> keys, const Root& root) {
  for (const config::KeyRow& r : config::rows(keys, root)) out[r.name] = r.default_value;
}

std::map<std::string, std::string> values(const TrackerConfig& tracker) {
  std::map<std::string, std::string> out;
  add_values(out, config::tracker_keys(), tracker);
  return out;
}

// The engine structs' and the dock and servo sections' values.
std::map<std::string, std::string> values(const ConfigFile& c) {
  std::map<std::string, std::string> out = values(c.tracker);
  add_values(out, config::control_keys(), c.dock.control);
  add_values(out, config::docking_keys(), c.dock.docking);
  add_values(out, dock_keys(), c.dock);
  add_values(out, servo_keys(), c.servo);
  add_values(out, led::led_keys(), c.led);
  return out;
}

// Many keys in one file as block YAML, each section written once, in the order the keys first name them.
std::string file_of(const std::vector<std::pair<std::string, std::string>>& keys, const std::string& indent = "") {
  std::vector<std::string> heads;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> below;
  std::map<std::string, std::string> leaves;
  for (const auto& [dotted, value] : keys) {
    const auto dot = dotted.find('.');
    const std::string head = dotted.substr(0, dot);
    if (std::find(heads.begin(), heads.end(), head) == heads.end()) heads.push_back(head);
    if (dot == std::string::npos)
      leaves[head] = value;
    else
      below[head].emplace_back(dotted.substr(dot + 1), value);
  }
  std::string out;
  for (const std::string& head : heads)
    out += leaves.count(head) ? indent + head + ": " + leaves[head] + "\n"
                              : indent + head + ":\n" + file_of(below[head], indent + "  ");
  return out;
}

class ConfigTable : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = dir_ / "cfg.yml";
    test::write_text(path, text);
    return path;
  }
  // The UsageError's message after "<file>: ", which it must start with.
  std::string error(const std::string& text) {
    const std::string path = write(text);
    try {
      load_config(path);
    } catch (const UsageError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "names the file first: " << message;
      return message.substr(std::min(message.size(), path.size() + 2));
    }
    ADD_FAILURE() << "accepted: " << text;
    return "";
  }
  ScratchDir dir_{"config-table"};
};

TEST_F(ConfigTable, EveryKeyOfTheTablesIsInThisTest) {
  std::set<std::string> tested, tabled;
  for (const auto& [name, value] : kEveryKey) tested.insert(name);
  for (const config::KeyRow& r : all_key_rows()) tabled.insert(r.name);
  EXPECT_EQ(tested, tabled) << "a key was added to or removed from a table: update kEveryKey and the checks below";
}

TEST_F(ConfigTable, EveryKeyReadsIntoItsField) {
  const ConfigFile c = load_config(write(file_of(kEveryKey)));
  const TrackerConfig& t = c.tracker;
  EXPECT_EQ(t.search.x_mm, (std::array<double, 2>{-300, 350}));
  EXPECT_EQ(t.search.y_mm, (std::array<double, 2>{-150, 100}));
  EXPECT_EQ(t.search.z_mm, (std::array<double, 2>{250, 1100}));
  EXPECT_EQ(t.search.e_max, 0.4);
  EXPECT_EQ(t.ga.search, "wide");
  EXPECT_EQ(t.ga.population, 80);
  EXPECT_EQ(t.ga.generations_per_frame, 7);
  EXPECT_EQ(t.ga.selection_rate, 0.5);
  EXPECT_EQ(t.ga.mutation_rate, 0.02);
  EXPECT_EQ(t.ga.bits, 10);
  EXPECT_EQ(t.ga.seed, 4000000000u);
  EXPECT_EQ(t.ga.frame_budget_ms, 20);
  EXPECT_EQ(t.ga.reseed_fraction, 0.25);
  EXPECT_EQ(t.ga.islands, 3);
  EXPECT_EQ(t.ga.island_restart_frames, 5);
  EXPECT_EQ(t.ga.leader_restart_frames, 2);
  EXPECT_EQ(t.ga.leader_generations, 4);
  EXPECT_EQ(t.ga.polish_rounds, 2);
  EXPECT_EQ(t.ga.pivot_rate, 0.2);
  EXPECT_EQ(t.ga.coarse_level, 2);
  EXPECT_EQ(t.ga.fine_genes, 64);
  EXPECT_EQ(t.ga.pivot_max_deg, 30);
  EXPECT_EQ(t.fitness.detect_threshold, 0.7);
  EXPECT_EQ(t.fitness.ring_scale, 1.8);
  EXPECT_EQ(t.fitness.definition, "papers");
  EXPECT_EQ(t.fitness.papers_reference_mm, 450);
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
  EXPECT_EQ(t.refine.max_scale_change, 0.1);
  EXPECT_FALSE(t.refine.unmix_edges);
  EXPECT_EQ(t.refine.pixel_encoding, "srgb");
  EXPECT_TRUE(t.filter.enabled);
  EXPECT_EQ(t.filter.alpha, 0.4);
  EXPECT_EQ(t.filter.beta, 0.05);
  EXPECT_EQ(t.filter.rotation_alpha, 0.3);
  EXPECT_EQ(t.filter.gate_mm, 30);
  EXPECT_EQ(t.filter.gate_deg, 10);
  EXPECT_EQ(t.backend, "cpu");
  EXPECT_EQ(t.device, "llvmpipe");
  EXPECT_EQ(t.cpu_threads, 3);
  ASSERT_TRUE(c.T_H_cam.has_value());
  EXPECT_EQ(c.T_H_cam->translation_mm, Eigen::Vector3d(100, -20, 35));
  EXPECT_LT((c.T_H_cam->rotation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 1e-12)
      << "yaw 90 turns the optical axis to starboard";
  const DockConfig& d = c.dock;
  EXPECT_EQ(d.vehicle, "bluerov2");
  EXPECT_EQ(d.vehicle_damping_scale, 4);
  EXPECT_EQ(d.vehicle_lag_scale, 0.5);
  EXPECT_EQ(d.control.law, "sta");
  EXPECT_TRUE(d.law_given);
  EXPECT_EQ(d.control.p_kp, (AxisValues{0.001, 0.002, 0.003, 0.004}));
  EXPECT_EQ(d.control.kp, (AxisValues{0.1, 0.2, 0.3, 0.4}));
  EXPECT_EQ(d.control.ki, (AxisValues{0.01, 0.02, 0.03, 0.04}));
  EXPECT_EQ(d.control.kd, (AxisValues{0.5, 0.6, 0.7, 0.8}));
  EXPECT_EQ(d.control.onoff_threshold_mm, 7);
  EXPECT_EQ(d.control.sta_beta, (AxisValues{2, 3, 4, 5}));
  EXPECT_EQ(d.control.sta_k1, (AxisValues{0.1, 0.1, 0.1, 0.2}));
  EXPECT_EQ(d.control.sta_k2, (AxisValues{0.3, 0.3, 0.3, 0.4}));
  EXPECT_FALSE(d.control.linearise_dead_band);
  EXPECT_EQ(d.control.plugin_path, "./libctl.so");
  EXPECT_EQ(d.control.plugin_params, "gain 2");
  EXPECT_EQ(d.driver_path, "./libdrv.so");
  EXPECT_EQ(d.driver_params, "port 7");
  const DockingParams& k = d.docking;
  EXPECT_EQ(k.servo.x_mm, 650);
  EXPECT_EQ(k.servo.y_mm, 5);
  EXPECT_EQ(k.servo.z_mm, -60);
  EXPECT_EQ(k.servo.yaw_deg, 2);
  EXPECT_EQ(k.dock_x_mm, 300);
  EXPECT_EQ(k.approach_mm_per_s, 30);
  EXPECT_EQ(k.enter_error_mm, 15);
  EXPECT_EQ(k.enter_hold_s, 0.2);
  EXPECT_EQ(k.not_before_s, 1);
  EXPECT_EQ(k.abort_error_mm, 30);
  EXPECT_EQ(k.docked_x_error_mm, 10);
  EXPECT_EQ(k.docked_yz_error_mm, 12);
  EXPECT_EQ(k.docked_hold_s, 0.4);
  EXPECT_EQ(k.docking_timeout_s, 25);
  EXPECT_EQ(k.stay_s, 4);
  EXPECT_EQ(k.launched_error_mm, 25);
  EXPECT_EQ(k.lost_s, 0.7);
  EXPECT_EQ(k.search_yaw_effort, 0.3);
  EXPECT_EQ(k.search_sweep_s, 6);
  EXPECT_EQ(k.search_timeout_s, 40);
  EXPECT_EQ(k.stale_pose_s, 0.3);
  const ServoConfig& s = c.servo;
  EXPECT_EQ(s.watchdog_ms, 150);
  EXPECT_EQ(s.pair_tolerance_ms, 4);
  EXPECT_EQ(s.recover_after_s, 2.5);
  EXPECT_EQ(s.min_generations, 3);
  EXPECT_EQ(s.mavlink_endpoint, "127.0.0.1:14550");
  EXPECT_EQ(s.mavlink_system_id, 2);
  EXPECT_EQ(s.mavlink_component_id, 191);
  EXPECT_EQ(s.json_endpoint, "127.0.0.1:9870");
  const led::LedParams& l = c.led;
  EXPECT_EQ(l.method, "pnp");
  EXPECT_EQ(l.white_v_min, 200);
  EXPECT_EQ(l.white_s_max, 50);
  EXPECT_EQ(l.min_area_px, 5);
  EXPECT_EQ(l.max_area_px, 900);
  EXPECT_EQ(l.min_circularity, 0.7);
  EXPECT_EQ(l.max_jump_px, 25);
  EXPECT_EQ(l.history_frames, 8);
  EXPECT_EQ(l.hue_half_width_deg, 30);
  EXPECT_EQ(l.colour_s_min, 120);
  EXPECT_EQ(l.colour_v_min, 80);
  EXPECT_EQ(l.colour_radius_factor, 2);
  EXPECT_EQ(l.colour_min_px, 6);
  EXPECT_EQ(l.colour_reach_px, 5);
  EXPECT_EQ(l.relation_tolerance_mm, 15);
  EXPECT_EQ(l.relation_min_angle_deg, 10);
  EXPECT_EQ(l.velocity_time_constant_s, 0.5);
  EXPECT_EQ(l.pnp_max_reprojection_px, 2.5);
  EXPECT_EQ(l.max_assignments, 500);
}

// Each key alone changes its own value and nothing else (two keys wired to one field would fail here).
TEST_F(ConfigTable, EachKeyAloneChangesOnlyItsValue) {
  const ConfigFile nothing_read;
  const std::map<std::string, std::string> defaults = values(nothing_read);
  for (const auto& [name, value] : kEveryKey) {
    if (name == "preset" || name.starts_with("rig.")) continue;  // below and in EveryKeyReadsIntoItsField
    const std::map<std::string, std::string> read = values(load_config(write(nested(name, value) + "\n")));
    for (const auto& [other, text] : read)
      EXPECT_EQ(text != defaults.at(other), other == name) << name << ": " << value << " gave " << other << " = " << text;
  }
  EXPECT_FALSE(load_config(write("vehicle: bluerov2\n")).T_H_cam.has_value());
  const ConfigFile mount = load_config(write("rig: {T_H_cam: {translation_mm: [1, 2, 3]}}\n"));
  ASSERT_TRUE(mount.T_H_cam.has_value());
  EXPECT_EQ(mount.T_H_cam->translation_mm, Eigen::Vector3d(1, 2, 3));
  EXPECT_LT(rotation_angle_deg(mount.T_H_cam->rotation, default_T_H_cam().rotation), 1e-9);
}

template <class A>
struct value_of;
template <class T, class Root>
struct value_of<config::Access<T, Root>> {
  using type = T;
};

// Just past each finite bound of every number and integer key: refused, naming the key and its range.
TEST_F(ConfigTable, EveryBoundIsEnforcedWithTheKeyNamed) {
  int probes = 0;
  const auto beyond = [&](const std::string& name, const config::Bounds& b, bool integer) {
    for (const double v : {b.lo - 1, b.hi + 1}) {
      if (!std::isfinite(v)) continue;
      ++probes;
      const std::string written = integer ? std::to_string(static_cast<long long>(v)) : config::written(v);
      const std::string message = error(nested(name, written) + "\n");
      EXPECT_EQ(message, name + ": must be " + config::rule_text(b, integer) + ", got " + written);
    }
  };
  const auto each = [&](auto keys) {
    for (const auto& key : keys)
      std::visit(
          [&](const auto& access) {
            using T = typename value_of<std::remove_cvref_t<decltype(access)>>::type;
            if constexpr (std::is_same_v<T, double>) beyond(key.name, key.rule.bounds, false);
            if constexpr (std::is_same_v<T, int>) beyond(key.name, key.rule.bounds, true);
          },
          key.value);
  };
  each(config::tracker_keys());
  each(config::control_keys());
  each(config::docking_keys());
  each(servo_keys());
  each(led::led_keys());
  EXPECT_GE(probes, 40) << "every bounded key probed";
}

TEST_F(ConfigTable, LimitsAgainstAbsurdValuesAreDocumentedNumbers) {
  EXPECT_EQ(error("ga: {population: 1048577}\n"), "ga.population: must be in 4..1048576, got 1048577");
  EXPECT_EQ(error("ga: {islands: 65}\n"), "ga.islands: must be in 1..64, got 65");
  EXPECT_EQ(error("cpu_threads: 257\n"), "cpu_threads: must be in 0..256, got 257");
  EXPECT_EQ(error("ga: {leader_generations: 1001}\n"), "ga.leader_generations: must be in 0..1000, got 1001");
  EXPECT_EQ(error("ga: {generations_per_frame: 10001}\n"),
            "ga.generations_per_frame: must be in 0..10000, got 10001");
  EXPECT_EQ(error("ga: {population: 200000}\n"),
            "ga.population: must be <= 174762 with ga.islands 6 (1048576 genes in all), got 200000");
  EXPECT_NO_THROW(load_config(write("ga: {search: wide, population: 1048576}\n")))
      << "wide has one population: islands do not multiply it";
  EXPECT_NO_THROW(load_config(write("ga: {population: 1048576, islands: 1}\ncpu_threads: 256\n")));
}

TEST_F(ConfigTable, WrongTypesAndUnknownKeysAreNamed) {
  EXPECT_EQ(error("ga: {selection_rate: 2}\n"), "ga.selection_rate: must be in (0, 1), got 2");
  EXPECT_EQ(error("ga: {generations_per_frame: soon}\n"), "ga.generations_per_frame: expected an integer, got 'soon'");
  EXPECT_EQ(error("control: {kp: [0.1, -1, 0, 0]}\n"), "control.kp[1]: must be >= 0, got -1");
  EXPECT_EQ(error("docking: {servo: {x_mm: ahead}}\n"), "docking.servo.x_mm: expected a number, got 'ahead'");
  EXPECT_EQ(error("docking: {servo: {w_mm: 1}}\n"), "docking.servo.w_mm: unknown key");
  EXPECT_EQ(error("control: {driver: {file: x}}\n"), "control.driver.file: unknown key");
  EXPECT_EQ(error("rig: {T_H_cam: {rpy_deg: [0, 0]}}\n"), "rig.T_H_cam.rpy_deg: expected a list of 3 numbers");
  EXPECT_EQ(error("rig: {T_H_cam: 5}\n"), "rig.T_H_cam: expected a map of keys, got '5'");
  EXPECT_EQ(error("ga: {islands: 1}\nga: {population: 400}\n"), "ga: written twice");
  EXPECT_EQ(error("ga: {seed: 1, seed: 2}\n"), "ga.seed: written twice");
  EXPECT_EQ(error("filter: {enabled: maybe}\n"), "filter.enabled: expected true or false, got 'maybe'");
  EXPECT_EQ(error("backend: warp\n"), "backend: must be auto, cpu, reference, simd or vulkan, got 'warp'");
  EXPECT_EQ(error("control: {law: bang-bang}\n"), "control.law: must be p, p-onoff, pid, sta or plugin, got 'bang-bang'");
  EXPECT_EQ(error("control: {law: plugin}\n"), "control.plugin.path: required when control.law is 'plugin'");
  EXPECT_EQ(error("preset: paper\n"), "preset: must be defaults or papers, got 'paper'");
  EXPECT_EQ(error("search: {e_max: 0.6}\n"), "search.e_max: must be in (0, 0.57735], got 0.6");
  EXPECT_EQ(error("led: {method: ransac}\n"), "led.method: must be paper or pnp, got 'ransac'");
  EXPECT_EQ(error("led: {min_area_px: 50, max_area_px: 40}\n"),
            "led.min_area_px: must be < led.max_area_px 40, got 50");
  EXPECT_EQ(error("led: {colour: red}\n"), "led.colour: unknown key");
}

TEST_F(ConfigTable, ThePapersPresetAndItsOverrides) {
  const TrackerConfig papers = load_config(write("preset: papers\n")).tracker;
  EXPECT_EQ(papers.ga.search, "islands");
  EXPECT_EQ(papers.ga.islands, 1);
  EXPECT_EQ(papers.ga.population, 60);
  EXPECT_EQ(papers.ga.generations_per_frame, 9);
  EXPECT_EQ(papers.ga.selection_rate, 0.6);
  EXPECT_EQ(papers.ga.mutation_rate, 0.01);
  EXPECT_EQ(papers.ga.leader_generations, 0);
  EXPECT_EQ(papers.ga.polish_rounds, 0);
  EXPECT_EQ(papers.ga.pivot_rate, 0);
  EXPECT_FALSE(papers.refine.enabled);
  EXPECT_FALSE(papers.adaptation.enabled);
  const TrackerConfig defaults;
  EXPECT_EQ(papers.ga.bits, defaults.ga.bits) << "keys the preset does not name stay the defaults";
  EXPECT_EQ(papers.fitness.detect_threshold, defaults.fitness.detect_threshold);
  EXPECT_EQ(papers.search.z_mm, defaults.search.z_mm);
  EXPECT_EQ(values(papers_tracker_config()), values(papers)) << "the key is the public papers_tracker_config()";

  // Explicit keys win wherever they stand in the file.
  const TrackerConfig over = load_config(write("ga: {islands: 3}\nrefine: {enabled: true}\npreset: papers\n")).tracker;
  EXPECT_EQ(over.ga.islands, 3);
  EXPECT_TRUE(over.refine.enabled);
  EXPECT_EQ(over.ga.pivot_rate, 0);
  EXPECT_FALSE(over.adaptation.enabled);

  // gasweep starts from the papers'; `preset: defaults` in its file goes back to dualeye's.
  const std::string plain = write("ga: {population: 400}\n");
  const TrackerConfig swept = load_config(plain, papers_tracker_config()).tracker;
  EXPECT_EQ(swept.ga.population, 400);
  EXPECT_EQ(swept.ga.islands, 1);
  const TrackerConfig back = load_config(write("preset: defaults\n"), papers_tracker_config()).tracker;
  EXPECT_EQ(values(back), values(defaults));
}

TEST(ConfigDoc, TheKeyTablesOfDocsConfigMdAreTheGeneratedOnes) {
  const std::string page = test::read_text((test::tests_dir().parent_path() / "docs" / "config.md").string());
  EXPECT_EQ(generated_part(page, "docs/config.md"), config_key_tables())
      << "regenerate: build/dualeye config-doc --update docs/config.md";
}

TEST(ConfigDoc, TablesShowEveryKeyWithItsDefaultAndRange) {
  const std::string tables = config_key_tables();
  EXPECT_NE(tables.find("| `ga.population` | integer | 60 | in 4..1048576 |"), std::string::npos) << tables;
  EXPECT_NE(tables.find("| `ga.generations_per_frame` | integer or auto | 9 |"), std::string::npos);
  EXPECT_NE(tables.find("| `ga.islands` *ext* | integer | 6 | in 1..64 |"), std::string::npos);
  EXPECT_NE(tables.find("| `search.x_mm` | [lo, hi] | [-400, 400] | lo < hi |"), std::string::npos);
  EXPECT_NE(tables.find("| `device` *ext* | text | \"\" | any |"), std::string::npos);
  for (const config::KeyRow& r : all_key_rows())
    EXPECT_NE(tables.find("| `" + r.name + "`"), std::string::npos) << r.name;
}

// The binary, on a rendered calibration and marker: exit 2, one line naming the file and the key.
class ConfigCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    seq_ = new ScratchDir("config-cli");
    const auto r = test::run_dualeye("render --scenario pool --frames 1 --out '" + seq_->path().string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete seq_; }
  static test::CommandResult track(const std::string& config) {
    const ScratchDir& s = *seq_;
    return test::run_dualeye("track --calib '" + s / "calib.yml" + "' --marker '" + s / "marker.yml" + "' --left '" +
                             s / "left/%04d.png" + "' --right '" + s / "right/%04d.png" + "' --config '" + config +
                             "' --out '" + s / "p.csv" + "'");
  }
  static ScratchDir* seq_;
};
ScratchDir* ConfigCli::seq_ = nullptr;

TEST_F(ConfigCli, BadValuesAreExit2NamingFileAndKey) {
  const ScratchDir dir("config-cli-bad");
  for (const auto& [yaml, named] : std::vector<std::pair<std::string, std::string>>{
           {"ga: {selection_rate: 2}\n", "bad.yml: ga.selection_rate: must be in (0, 1), got 2"},
           {"ga: {population: many}\n", "bad.yml: ga.population: expected an integer, got 'many'"},
           {"ga: {populaton: 80}\n", "bad.yml: ga.populaton: unknown key"},
           {"search: {x_mm: [1, 1]}\n", "bad.yml: search.x_mm: must be [lo, hi] with lo < hi, got [1, 1]"},
           {"backend: warp-drive\n", "bad.yml: backend: must be auto, cpu, reference, simd or vulkan"},
           {"preset: paper\n", "bad.yml: preset: must be defaults or papers, got 'paper'"}}) {
    test::write_text(dir / "bad.yml", yaml);
    test::expect_failure(track(dir / "bad.yml"), 2, named);
  }
}

// Reproducers from outside the project (tests/data/repro/README.md): each once hung `track` or exhausted its
// memory; now each is refused before any thread or population is made.
TEST_F(ConfigCli, ReproducersAreRefusedAtOnce) {
  for (const auto& [file, named] : std::vector<std::pair<std::string, std::string>>{
           {"config-cpu_threads-100000.yml", "cpu_threads: must be in 0..256, got 100000"},
           {"config-islands-1e9.yml", "ga.islands: must be in 1..64, got 1000000000"},
           {"config-leader-1e9.yml", "ga.leader_generations: must be in 0..1000, got 1000000000"},
           {"config-population-1e9.yml", "ga.population: must be in 4..1048576, got 1000000000"}}) {
    const auto start = std::chrono::steady_clock::now();
    const test::CommandResult r = track((test::tests_dir() / "data" / "repro" / file).string());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    test::expect_failure(r, 2, file + ": " + named);
    EXPECT_LT(seconds, 10) << file;
  }
}

}  // namespace
}  // namespace dualeye
