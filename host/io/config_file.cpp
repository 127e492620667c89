#include "host/io/config_file.hpp"

#include <stdexcept>
#include <utility>

#include "dualeye/camera.hpp"
#include "host/io/errors.hpp"
#include "host/io/dock_config.hpp"
#include "host/io/yaml_field.hpp"
#include "host/io/yaml_set.hpp"

namespace dualeye {
namespace {

void read_search(const YamlField& field, SearchBox& box) {
  field.allow_only({"x_mm", "y_mm", "z_mm", "e_max"});
  set(field["x_mm"], box.x_mm);
  set(field["y_mm"], box.y_mm);
  set(field["z_mm"], box.z_mm);
  set(field["e_max"], box.e_max);
}

void read_ga(const YamlField& field, GaParams& ga) {
  field.allow_only({"search", "population", "generations_per_frame", "selection_rate", "mutation_rate", "bits",
                    "seed", "frame_budget_ms", "reseed_fraction", "islands", "island_restart_frames",
                    "leader_generations", "polish_rounds", "pivot_rate", "pivot_max_deg"});
  set(field["search"], ga.search);
  set(field["population"], ga.population);
  if (field["generations_per_frame"].is_text("auto"))
    ga.generations_per_frame = 0;
  else
    set(field["generations_per_frame"], ga.generations_per_frame);
  set(field["selection_rate"], ga.selection_rate);
  set(field["mutation_rate"], ga.mutation_rate);
  set(field["bits"], ga.bits);
  set(field["seed"], ga.seed);
  set(field["frame_budget_ms"], ga.frame_budget_ms);
  set(field["reseed_fraction"], ga.reseed_fraction);
  set(field["islands"], ga.islands);
  set(field["island_restart_frames"], ga.island_restart_frames);
  set(field["leader_generations"], ga.leader_generations);
  set(field["polish_rounds"], ga.polish_rounds);
  set(field["pivot_rate"], ga.pivot_rate);
  set(field["pivot_max_deg"], ga.pivot_max_deg);
}

void read_fitness(const YamlField& field, FitnessParams& fitness) {
  field.allow_only({"detect_threshold", "ring_scale"});
  set(field["detect_threshold"], fitness.detect_threshold);
  set(field["ring_scale"], fitness.ring_scale);
}

void read_adaptation(const YamlField& field, AdaptationParams& a) {
  field.allow_only({"enabled", "smoothing", "hue_margin_deg", "max_hue_shift_deg", "sat_floor", "val_floor",
                    "min_fitness", "reset_frames"});
  set(field["enabled"], a.enabled);
  set(field["smoothing"], a.smoothing);
  set(field["hue_margin_deg"], a.hue_margin_deg);
  set(field["max_hue_shift_deg"], a.max_hue_shift_deg);
  set(field["sat_floor"], a.sat_floor);
  set(field["val_floor"], a.val_floor);
  set(field["min_fitness"], a.min_fitness);
  set(field["reset_frames"], a.reset_frames);
}

void read_refine(const YamlField& field, RefineParams& r) {
  field.allow_only({"enabled", "max_iterations", "step_mm", "step_deg", "hold_hidden_rotation", "hidden_score"});
  set(field["enabled"], r.enabled);
  set(field["max_iterations"], r.max_iterations);
  set(field["step_mm"], r.step_mm);
  set(field["step_deg"], r.step_deg);
  set(field["hold_hidden_rotation"], r.hold_hidden_rotation);
  set(field["hidden_score"], r.hidden_score);
}

void read_filter(const YamlField& field, FilterParams& f) {
  field.allow_only({"enabled", "alpha", "beta", "rotation_alpha", "gate_mm", "gate_deg"});
  set(field["enabled"], f.enabled);
  set(field["alpha"], f.alpha);
  set(field["beta"], f.beta);
  set(field["rotation_alpha"], f.rotation_alpha);
  set(field["gate_mm"], f.gate_mm);
  set(field["gate_deg"], f.gate_deg);
}

// rpy_deg is the camera's attitude relative to the contract's default forward-looking mount (Z-Y-X in H), so
// that the contract's example `rpy_deg: [0, 0, 0]` is the default rather than a camera looking straight down.
std::optional<Transform> read_rig(const YamlField& rig) {
  rig.allow_only({"T_H_cam"});
  const YamlField field = rig["T_H_cam"];
  if (!field.present()) return std::nullopt;
  field.allow_only({"translation_mm", "rpy_deg"});
  Transform T_H_cam = default_T_H_cam();
  if (field["translation_mm"].present()) {
    const auto t = field["translation_mm"].numbers<3>();
    T_H_cam.translation_mm = {t[0], t[1], t[2]};
  }
  if (field["rpy_deg"].present()) {
    const auto rpy = field["rpy_deg"].numbers<3>();
    const Eigen::Quaterniond mount = from_rpy_deg({.roll_deg = rpy[0], .pitch_deg = rpy[1], .yaw_deg = rpy[2]});
    T_H_cam.rotation = canonical(mount * T_H_cam.rotation);
  }
  return T_H_cam;
}

}  // namespace

ConfigFile load_config(const std::string& path) {
  const YamlField root = YamlField::load_file(path);
  root.allow_only({"search", "ga", "fitness", "adaptation", "refine", "filter", "backend", "device", "cpu_threads", "rig", "control", "docking",
                   "vehicle"});
  ConfigFile config;
  read_search(root["search"], config.tracker.search);
  read_ga(root["ga"], config.tracker.ga);
  read_fitness(root["fitness"], config.tracker.fitness);
  read_adaptation(root["adaptation"], config.tracker.adaptation);
  read_refine(root["refine"], config.tracker.refine);
  read_filter(root["filter"], config.tracker.filter);
  set(root["backend"], config.tracker.backend);
  set(root["device"], config.tracker.device);
  set(root["cpu_threads"], config.tracker.cpu_threads);
  config.T_H_cam = read_rig(root["rig"]);
  read_dock_sections(root, config.dock);
  try {
    validate(config.tracker);
    validate(config.dock.control);
    validate(config.dock.docking);
  } catch (const std::invalid_argument& e) {
    throw UsageError(path + ": " + e.what());
  }
  return config;
}

}  // namespace dualeye
