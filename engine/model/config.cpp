// The tracker's key table and validate(TrackerConfig): each key's own range from the table, then the rule
// that ties two keys together.
#include "dualeye/config.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/fitness/backend.hpp"
#include "engine/fitness/fitness_definition.hpp"
#include "engine/model/config_keys.hpp"

namespace dualeye {
namespace config {
namespace {

constexpr auto search = &TrackerConfig::search;
constexpr auto ga = &TrackerConfig::ga;
constexpr auto fitness = &TrackerConfig::fitness;
constexpr auto adaptation = &TrackerConfig::adaptation;
constexpr auto refine = &TrackerConfig::refine;
constexpr auto filter = &TrackerConfig::filter;
using S = SearchBox;
using G = GaParams;
using F = FitnessParams;
using A = AdaptationParams;
using R = RefineParams;
using P = FilterParams;

const Rule contract{.contract = true};
const Rule fraction = {.bounds = closed(0, 1)};
const Rule gain = {.bounds = open_closed(0, 1)};
const Rule positive = {.bounds = above(0)};
const Rule flag{};

using Keys = std::vector<Key<TrackerConfig>>;

// The search: the box genes are decoded into, and the GA that evolves them.
Keys search_keys() {
  // |eps| <= sqrt(3) e_max must stay <= 1 for the quaternion's w to be real.
  const double e_max_limit = 1.0 / std::sqrt(3.0);
  return {
      key<search, &S::x_mm>("search.x_mm", contract, "search box in the left camera frame, mm"),
      key<search, &S::y_mm>("search.y_mm", contract, "search box in the left camera frame, mm"),
      key<search, &S::z_mm>("search.z_mm", contract, "search box in the left camera frame (depth), mm"),
      key<search, &S::e_max>("search.e_max", {.bounds = open_closed(0, e_max_limit), .contract = true},
                             "largest |quaternion vector part| per component"),
      key<ga, &G::search>("ga.search", {.words = {"islands", "wide"}},
                          "islands; wide: one large population (on the Vulkan device when there is one)"),
      key<ga, &G::population>("ga.population", {.bounds = closed(4, kMaxPopulation), .contract = true},
                              "genes per island (wide: of the one population)"),
      key<ga, &G::generations_per_frame>(
          "ga.generations_per_frame",
          {.bounds = closed(0, kMaxGenerations), .zero_word = "auto", .contract = true},
          "auto (0): islands as many as fit frame_budget_ms; wide 10 on the device, on a CPU 2 (10 while lost)"),
      key<ga, &G::selection_rate>("ga.selection_rate", {.bounds = open(0, 1), .contract = true},
                                  "top share kept unchanged (elites), the parents"),
      key<ga, &G::mutation_rate>("ga.mutation_rate", {.bounds = closed(0, 1), .contract = true},
                                 "per bit of a child"),
      key<ga, &G::bits>("ga.bits", {.bounds = closed(2, 16), .contract = true}, "per field of the gene; 6 fields"),
      key<ga, &G::seed>("ga.seed", {.bounds = closed(0, std::numeric_limits<unsigned>::max()), .contract = true},
                        "random seed of the GA"),
      key<ga, &G::frame_budget_ms>("ga.frame_budget_ms", {.bounds = open_closed(0, kMaxFrameBudgetMs)},
                                   "evolution time per frame of auto, ms"),
      key<ga, &G::reseed_fraction>("ga.reseed_fraction", fraction,
                                   "share of non-elites redrawn per frame while the fitness is under detection"),
      key<ga, &G::islands>("ga.islands", {.bounds = closed(1, kMaxIslands)},
                           "independent populations; 1: the papers' single population"),
      key<ga, &G::island_restart_frames>("ga.island_restart_frames", {.bounds = at_least(1)},
                                         "an exploring island not in the lead by then starts again, frames"),
      key<ga, &G::leader_restart_frames>("ga.leader_restart_frames", {.bounds = at_least(0)},
                                         "a leader never detected starts again after this many frames under "
                                         "detection; 0: never"),
      key<ga, &G::leader_generations>("ga.leader_generations", {.bounds = closed(0, kMaxExtraRounds)},
                                      "extra generations per frame for the island that gives the pose"),
      key<ga, &G::polish_rounds>("ga.polish_rounds", {.bounds = closed(0, kMaxExtraRounds)},
                                 "pattern-search rounds on the leader's best gene per frame"),
      key<ga, &G::coarse_level>("ga.coarse_level", {.bounds = closed(1, kMaxCoarseLevel)},
                                 "wide on a CPU backend: generations scored at 1/this resolution (1: full)"),
      key<ga, &G::fine_genes>("ga.fine_genes", {.bounds = closed(1, kMaxPopulation)},
                               "wide with coarse_level > 1: best genes rescored on the full image per frame"),
      key<ga, &G::pivot_rate>("ga.pivot_rate", fraction,
                              "share of children made by a pivot move (wide on a CPU: of the children's slots, "
                              "pivots of the best per frame; 0: the papers' operators only)"),
      key<ga, &G::pivot_max_deg>("ga.pivot_max_deg", {.bounds = open_closed(0, 180)},
                                 "largest turn of a pivot move, degrees"),
  };
}

// What an image is scored with, and how its classes follow the lighting.
Keys image_keys() {
  return {
      key<fitness, &F::detect_threshold>("fitness.detect_threshold", {.bounds = closed(0, 1), .contract = true},
                                         "best fitness at or above this: detected"),
      // Each evaluation counts the ring's rows: a ring 4 radii out already covers 16 disks' area.
      key<fitness, &F::ring_scale>("fitness.ring_scale", {.bounds = open_closed(1, 4)},
                                   "outer radius of the negative ring / projected radius"),
      key<fitness, &F::definition>("fitness.definition", {.words = fitness_definitions()},
                                   "dualeye: per-sphere area normalised; papers: paper 003's eqs 1-3"),
      key<fitness, &F::papers_reference_mm>("fitness.papers_reference_mm", {.bounds = open_closed(50, 10000)},
                                            "papers: the distance whose head-on sphere area normalises, mm"),
      key<adaptation, &A::enabled>("adaptation.enabled", flag, "lighting adaptation of each camera's hue classes"),
      key<adaptation, &A::smoothing>("adaptation.smoothing", gain,
                                     "share of the way towards the sampled ranges per frame"),
      key<adaptation, &A::hue_margin_deg>("adaptation.hue_margin_deg", {.bounds = closed(0, 90)},
                                          "the sampled 5th..95th percentile hue widened by this each side, degrees"),
      key<adaptation, &A::max_hue_shift_deg>("adaptation.max_hue_shift_deg", {.bounds = closed(0, 90)},
                                             "an adapted hue bound stays within this outside the marker's, degrees"),
      key<adaptation, &A::sat_floor>("adaptation.sat_floor", fraction,
                                     "adapted sat_min never goes below this (nor above the marker's)"),
      key<adaptation, &A::val_floor>("adaptation.val_floor", fraction,
                                     "adapted val_min never goes below this (nor above the marker's)"),
      key<adaptation, &A::min_fitness>("adaptation.min_fitness", fraction,
                                       "learn only from frames whose best fitness reaches this"),
      key<adaptation, &A::reset_frames>("adaptation.reset_frames", {.bounds = at_least(1)},
                                        "this many frames in a row undetected: back to the marker's classes"),
  };
}

// What happens to the GA's best gene: the refinement and the filter.
Keys pose_keys() {
  return {
      key<refine, &R::enabled>("refine.enabled", flag, "sub-pixel refinement of the best gene"),
      key<refine, &R::max_iterations>("refine.max_iterations", {.bounds = closed(0, kMaxRefineIterations)},
                                      "pattern-search sweeps over the 6 dof on the smooth fitness"),
      key<refine, &R::step_mm>("refine.step_mm", positive, "initial translation step, mm"),
      key<refine, &R::step_deg>("refine.step_deg", positive, "initial rotation step, degrees"),
      key<refine, &R::hold_hidden_rotation>("refine.hold_hidden_rotation", flag,
                                            "one sphere hidden: keep the angle about the visible pair's axis"),
      key<refine, &R::hidden_score>("refine.hidden_score", fraction,
                                    "a sphere scoring under this in both images counts as hidden"),
      key<refine, &R::max_scale_change>("refine.max_scale_change", {.bounds = closed(0, 0.5)},
                                        "each camera's silhouette scale is searched within 1 +- this (0: fixed)"),
      key<refine, &R::unmix_edges>("refine.unmix_edges", flag,
                                   "edge pixels count by the share the sphere covers, unmixed from their colour"),
      key<refine, &R::pixel_encoding>("refine.pixel_encoding", {.words = {"linear", "srgb"}},
                                      "the frames' transfer function (srgb: decoded to linear light before unmixing)"),
      key<filter, &P::enabled>("filter.enabled", flag, "temporal filter; its pose goes to the filt_* columns only"),
      key<filter, &P::alpha>("filter.alpha", gain, "position gain on the innovation"),
      // Stable for beta < 4 - 2 alpha, which is >= 2 for every alpha in (0, 1].
      key<filter, &P::beta>("filter.beta", {.bounds = closed_open(0, 2)}, "velocity gain"),
      key<filter, &P::rotation_alpha>("filter.rotation_alpha", gain, "slerp share towards each new rotation"),
      key<filter, &P::gate_mm>("filter.gate_mm", positive, "a jump beyond this restarts the filter, mm"),
      key<filter, &P::gate_deg>("filter.gate_deg", positive, "a turn beyond this restarts the filter, degrees"),
  };
}

// Where the fitness runs.
Keys machine_keys() {
  return {
      key<&TrackerConfig::backend>("backend", {.words = backend_names(), .contract = true},
                                   "fitness backend (docs/performance.md)"),
      key<&TrackerConfig::device>("device", {},
                                  "Vulkan device: an index or part of its name; \"\": first discrete GPU, else first"),
      key<&TrackerConfig::cpu_threads>(
          "cpu_threads", {.bounds = closed(0, kMaxCpuThreads)},
          "threads for simd's large populations and the frame's stages; 0: one per hardware thread"),
  };
}

Keys make_tracker_keys() {
  Keys keys;
  for (Keys (*section)() : {search_keys, image_keys, pose_keys, machine_keys})
    for (Key<TrackerConfig>& k : section()) keys.push_back(std::move(k));
  return keys;
}

}  // namespace

std::span<const Key<TrackerConfig>> tracker_keys() {
  static const std::vector<Key<TrackerConfig>> keys = make_tracker_keys();
  return keys;
}

}  // namespace config

void validate(const TrackerConfig& c) {
  config::check_all(config::tracker_keys(), c);
  // The Vulkan shaders score dualeye's definition only; auto picks simd for the papers' (make_backend).
  if (c.fitness.definition == "papers" && c.backend == "vulkan")
    config::refuse("fitness.definition", "dualeye with backend vulkan (papers runs on reference, cpu, simd, auto)",
                   "'papers'");
  const GaParams& ga = c.ga;
  // Islands hold population genes each; wide ignores islands.
  if (ga.search == "islands" && static_cast<long long>(ga.islands) * ga.population > config::kMaxGenes)
    config::refuse("ga.population", "<= " + std::to_string(config::kMaxGenes / ga.islands) + " with ga.islands " +
                                        std::to_string(ga.islands) + " (" + std::to_string(config::kMaxGenes) +
                                        " genes in all)",
                   std::to_string(ga.population));
}

}  // namespace dualeye
