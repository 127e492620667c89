// Tracker parameters, the in-memory form of the contract's config file (every key optional).
#pragma once

#include <string>

#include "dualeye/gene.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

struct GaParams {
  // islands: the RM-GA islands below, on any backend. wide: one large population of the exact wide RM-GA,
  // kept on the Vulkan device when the backend scores there (docs/tracking.md, "Wide search").
  std::string search = "islands";
  int population = 60;
  // 0 means `auto`: islands run as many as fit frame_budget_ms; wide a fixed 10 on the device, on a CPU 2 (10 on
  // a frame that starts lost).
  int generations_per_frame = 9;
  double selection_rate = 0.6;    // top fraction kept unchanged (elites) and used as parents
  double mutation_rate = 0.01;    // per bit, for the offspring
  int bits = 12;
  unsigned seed = 1;
  double frame_budget_ms = 25.0;  // for `auto`: evolution time per frame (33 ms frame less capture, I/O)
  // When the best fitness is under the detection threshold, this fraction of the non-elite genes is redrawn
  // uniformly over the whole search box each frame, so a lost marker is found again.
  double reseed_fraction = 0.5;
  // Independent populations of `population` genes each; the best one gives the pose, the others explore so a
  // false peak of the fitness is left for the true one (docs/tracking.md has the measurements). 1: the papers'.
  int islands = 6;
  // Share of the children made by a pivot move (the marker turned about one or two of its spheres, see
  // engine/ga/rmga.hpp) instead of crossover and mutation; 0: the papers' operators only.
  double pivot_rate = 0.3;
  double pivot_max_deg = 45;
  int island_restart_frames = 8;  // an exploring island that has not taken the lead by then starts again
  // A leading island never detected since it started, and under detection this many frames in a row, starts
  // again too: the lead it holds is a false peak it climbed on the first, hardest frames (0: never).
  int leader_restart_frames = 4;
  int leader_generations = 18;    // extra generations per frame for the island whose best gene is the pose
  int polish_rounds = 8;          // pattern-search rounds on the leader's best gene per frame (0: none)
  // wide on a CPU backend: the generations score on the frame at 1/coarse_level of its resolution (1: the full
  // image), then the fine_genes best of them are scored again on the full image and the best of those is the
  // pose (docs/tracking.md, "Wide search").
  int coarse_level = 4;
  int fine_genes = 256;
};

struct FitnessParams {
  double detect_threshold = 0.6;
  double ring_scale = 1.5;  // outer radius of the negative ring, as a multiple of the projected radius
  // dualeye: each sphere's (inner - ring) class pixels over its own projected area, averaged over the spheres
  // (1 a perfect match at any distance). papers: paper 003's eqs 1-3, the spheres' (inner - ring) class pixels
  // summed and divided by one constant per camera, the spheres' area seen head-on at papers_reference_mm, so a
  // perfect match scores (papers_reference_mm / distance)^2 and more than 1 closer in (docs/tracking.md).
  std::string definition = "dualeye";
  double papers_reference_mm = 600;  // the papers' regulated distance x_d
};

// Lighting adaptation (docs/tracking.md, "Lighting adaptation"): each frame the pixels inside the projected best
// model are sampled per camera and sphere, and that camera's class ranges for the next frame move towards what
// the spheres look like, within bounds, smoothed; after a run of lost frames they go back to the marker's.
struct AdaptationParams {
  bool enabled = true;
  double smoothing = 0.5;         // fraction of the way the ranges move towards the measured ones per frame, (0, 1]
  double hue_margin_deg = 10;     // the measured hue spread (5th..95th percentile) is widened by this each side
  double max_hue_shift_deg = 30;  // an adapted hue bound stays within this outside the marker's own, degrees
  double sat_floor = 0.12;        // an adapted sat_min never goes below this, 0..1
  double val_floor = 0.04;        // an adapted val_min never goes below this, 0..1
  double min_fitness = 0.35;      // adapt only from frames whose best fitness reaches this (the model is on it)
  int reset_frames = 15;          // this many frames in a row under fitness.detect_threshold: back to the marker's
};

// Sub-pixel refinement of the GA's best gene on a smooth version of the fitness (fractional coverage of the
// pixels at disk edges), and the occlusion hold: when a sphere is hidden the rotation about the line through the
// visible ones is unobservable, so it is kept from the last frame with every sphere seen.
struct RefineParams {
  bool enabled = true;
  int max_iterations = 60;     // local-search iterations on the smooth fitness per frame
  double step_mm = 1.0;        // initial translation step, mm
  double step_deg = 0.5;       // initial rotation step, degrees
  bool hold_hidden_rotation = true;
  double hidden_score = 0.3;   // a sphere scoring under this in both images counts as hidden
  // Each camera's silhouette scale (the apparent size of every sphere in it) searched beside the pose, within
  // 1 +- max_scale_change: blur, compression, dark limbs and highlights then cannot slide the pose in depth,
  // which comes from the disks' positions in both views instead. 0: the marker's own sizes, as before.
  double max_scale_change = 0.2;
  // Each sphere's edge pixels counted by the share of them it covers, unmixed from their colour between the
  // sphere's and the water's (engine/refine/edge_coverage.hpp), rather than whole by the hue classes.
  bool unmix_edges = true;
  // The frames' transfer function, for the unmixing, which blends light linearly: "linear" (raw sensor values,
  // host/sim's renderer) or "srgb" (what most cameras, video and POV-Ray's PNGs deliver; decoded first).
  std::string pixel_encoding = "linear";
};

// Temporal filter on the reported pose (engine/filter/pose_filter.hpp has the equations). Off by default: the
// docking loop wants the raw measurement; the filtered pose goes to the filt_* output columns.
struct FilterParams {
  bool enabled = false;
  double alpha = 0.5;           // position gain on the innovation, (0, 1]
  double beta = 0.1;            // velocity gain, (0, 2): beta < 4 - 2 alpha keeps the filter stable
  double rotation_alpha = 0.5;  // slerp fraction towards each new rotation, (0, 1]
  double gate_mm = 20;          // innovation beyond this restarts the filter at the measurement, mm
  double gate_deg = 15;         // rotation jump beyond this restarts it, degrees
};

struct TrackerConfig {
  SearchBox search;
  GaParams ga;
  FitnessParams fitness;
  AdaptationParams adaptation;
  RefineParams refine;
  FilterParams filter;
  std::string backend = "auto";  // auto | cpu | reference | simd | vulkan (docs/performance.md)
  // Vulkan device: an index ("1") or part of its name ("h100"); empty: the first discrete GPU, else the first.
  std::string device;
  int cpu_threads = 0;  // threads for simd's large populations and the frame's stages; 0: one per hardware thread
};

// Throws std::invalid_argument naming the key when a value is out of range
// ("ga.selection_rate: must be in (0, 1), got 2"); docs/config.md lists every key's range.
void validate(const TrackerConfig& config);

// The papers' tracker, the config file's `preset: papers`: one population (islands 1) of 60 genes, 9
// generations per frame, selection 0.6, mutation 0.01, crossover and mutation only (no leader generations,
// polish or pivot moves), the GA's best gene reported as it is (refine off) and the marker's fixed hue classes
// (adaptation off). Every other key is the default's.
TrackerConfig papers_tracker_config();

}  // namespace dualeye
