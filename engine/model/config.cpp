#include "dualeye/config.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/model/shown.hpp"

namespace dualeye {
namespace {

// Each rule is written so that NaN fails it.
void require(bool ok, std::string_view key, std::string_view rule, double got) {
  if (!ok) throw std::invalid_argument(std::string(key) + ": must be " + std::string(rule) + ", got " + shown(got));
}

void require_range(std::string_view key, const std::array<double, 2>& range) {
  if (!(range[0] < range[1]))
    throw std::invalid_argument(std::string(key) + ": must be [lo, hi] with lo < hi, got [" + shown(range[0]) + ", " +
                                shown(range[1]) + "]");
}

}  // namespace

void validate(const TrackerConfig& config) {
  const SearchBox& box = config.search;
  require_range("search.x_mm", box.x_mm);
  require_range("search.y_mm", box.y_mm);
  require_range("search.z_mm", box.z_mm);
  // |eps| <= sqrt(3) e_max must stay <= 1 for the quaternion's w to be real.
  const double e_max_limit = 1.0 / std::sqrt(3.0);
  require(box.e_max > 0 && box.e_max <= e_max_limit, "search.e_max", "in (0, " + shown(e_max_limit) + "]", box.e_max);

  const GaParams& ga = config.ga;
  if (ga.search != "islands" && ga.search != "wide")
    throw std::invalid_argument("ga.search: must be islands or wide, got '" + ga.search + "'");
  require(ga.population >= 4, "ga.population", ">= 4", ga.population);
  require(ga.generations_per_frame >= 0, "ga.generations_per_frame", ">= 0 (0 or auto: fit the frame budget)",
          ga.generations_per_frame);
  require(ga.selection_rate > 0 && ga.selection_rate < 1, "ga.selection_rate", "in (0, 1)", ga.selection_rate);
  require(ga.mutation_rate >= 0 && ga.mutation_rate <= 1, "ga.mutation_rate", "in [0, 1]", ga.mutation_rate);
  require(ga.bits >= 2 && ga.bits <= 16, "ga.bits", "in 2..16", ga.bits);
  require(ga.frame_budget_ms > 0, "ga.frame_budget_ms", "> 0", ga.frame_budget_ms);
  require(ga.islands >= 1, "ga.islands", ">= 1", ga.islands);
  require(ga.island_restart_frames >= 1, "ga.island_restart_frames", ">= 1", ga.island_restart_frames);
  require(ga.leader_generations >= 0, "ga.leader_generations", ">= 0", ga.leader_generations);
  require(ga.polish_rounds >= 0, "ga.polish_rounds", ">= 0", ga.polish_rounds);
  require(ga.pivot_rate >= 0 && ga.pivot_rate <= 1, "ga.pivot_rate", "in [0, 1]", ga.pivot_rate);
  require(ga.pivot_max_deg > 0 && ga.pivot_max_deg <= 180, "ga.pivot_max_deg", "in (0, 180]", ga.pivot_max_deg);
  require(ga.reseed_fraction >= 0 && ga.reseed_fraction <= 1, "ga.reseed_fraction", "in [0, 1]", ga.reseed_fraction);

  const FitnessParams& fitness = config.fitness;
  require(fitness.detect_threshold >= 0 && fitness.detect_threshold <= 1, "fitness.detect_threshold", "in [0, 1]",
          fitness.detect_threshold);
  require(fitness.ring_scale > 1, "fitness.ring_scale", "> 1", fitness.ring_scale);
  const AdaptationParams& a = config.adaptation;
  require(a.smoothing > 0 && a.smoothing <= 1, "adaptation.smoothing", "in (0, 1]", a.smoothing);
  require(a.hue_margin_deg >= 0 && a.hue_margin_deg <= 90, "adaptation.hue_margin_deg", "in [0, 90]",
          a.hue_margin_deg);
  require(a.max_hue_shift_deg >= 0 && a.max_hue_shift_deg <= 90, "adaptation.max_hue_shift_deg", "in [0, 90]",
          a.max_hue_shift_deg);
  require(a.sat_floor >= 0 && a.sat_floor <= 1, "adaptation.sat_floor", "in [0, 1]", a.sat_floor);
  require(a.val_floor >= 0 && a.val_floor <= 1, "adaptation.val_floor", "in [0, 1]", a.val_floor);
  require(a.min_fitness >= 0 && a.min_fitness <= 1, "adaptation.min_fitness", "in [0, 1]", a.min_fitness);
  require(a.reset_frames >= 1, "adaptation.reset_frames", ">= 1", a.reset_frames);

  const RefineParams& r = config.refine;
  require(r.max_iterations >= 0, "refine.max_iterations", ">= 0", r.max_iterations);
  require(r.step_mm > 0, "refine.step_mm", "> 0", r.step_mm);
  require(r.step_deg > 0, "refine.step_deg", "> 0", r.step_deg);
  require(r.hidden_score >= 0 && r.hidden_score <= 1, "refine.hidden_score", "in [0, 1]", r.hidden_score);

  const FilterParams& f = config.filter;
  require(f.alpha > 0 && f.alpha <= 1, "filter.alpha", "in (0, 1]", f.alpha);
  const double beta_limit = std::min(2.0, 4 - 2 * f.alpha);
  require(f.beta >= 0 && f.beta < beta_limit, "filter.beta", "in [0, " + shown(beta_limit) + ")", f.beta);
  require(f.rotation_alpha > 0 && f.rotation_alpha <= 1, "filter.rotation_alpha", "in (0, 1]", f.rotation_alpha);
  require(f.gate_mm > 0, "filter.gate_mm", "> 0", f.gate_mm);
  require(f.gate_deg > 0, "filter.gate_deg", "> 0", f.gate_deg);
  require(config.cpu_threads >= 0, "cpu_threads", ">= 0", config.cpu_threads);
}

}  // namespace dualeye
