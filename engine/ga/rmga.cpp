#include "engine/ga/rmga.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "engine/ga/elite_count.hpp"
#include "engine/ga/pivot_move.hpp"


namespace dualeye {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::uint16_t to_gray(std::uint16_t v) { return static_cast<std::uint16_t>(v ^ (v >> 1)); }

std::uint16_t from_gray(std::uint16_t g) {
  std::uint16_t v = g;
  for (std::uint16_t shift = g >> 1; shift; shift >>= 1) v ^= shift;
  return v;
}

}  // namespace

RmGa::RmGa(const GeneCodec& codec, const GaParams& params, std::vector<Eigen::Vector3d> pivots_marker_mm)
    : codec_(codec),
      params_(params),
      elites_(dualeye::elite_count(params)),
      rng_(params.seed),
      pivots_marker_mm_(std::move(pivots_marker_mm)) {}

void RmGa::reset() {
  genes_.clear();
  fitness_.clear();
}

Gene RmGa::random_gene() {
  std::uniform_int_distribution<int> field(0, codec_.max_field());
  Gene gene;
  for (auto& f : gene.field) f = static_cast<std::uint16_t>(field(rng_));
  return gene;
}

// An elite, with linearly decreasing probability by rank (density 2(1-u) on [0,1)): the papers' ranking
// selection.
int RmGa::pick_parent() {
  const double u = 1.0 - std::sqrt(1.0 - std::uniform_real_distribution<double>(0.0, 1.0)(rng_));
  return std::min(elites_ - 1, static_cast<int>(u * elites_));
}

// Two-point crossover over the whole 6*bits string, then per-bit mutation. The operators act on the Gray code
// of each field: neighbouring values then differ in one bit, so a single flip can take the last step to a
// peak (plain binary needs all bits at once to go from 0111 to 1000, and the search stalls there). The gene
// itself keeps the contract's plain unsigned fields.
Gene RmGa::offspring() {
  if (!pivots_marker_mm_.empty() && std::bernoulli_distribution(params_.pivot_rate)(rng_))
    return pivot_move(genes_[pick_parent()]);
  const Gene& a = genes_[pick_parent()];
  const Gene& b = genes_[pick_parent()];

  const int total = codec_.total_bits(), bits = codec_.bits();
  std::uniform_int_distribution<int> cut(0, total);
  int lo = cut(rng_), hi = cut(rng_);
  if (lo > hi) std::swap(lo, hi);

  Gene child;  // in Gray code until the end
  for (int f = 0; f < 6; ++f) {
    // Bits of field f whose global index lies in [lo, hi) come from b; bit j of the field (MSB first) has
    // global index f*bits + j.
    const int first = std::clamp(lo - f * bits, 0, bits), last = std::clamp(hi - f * bits, 0, bits);
    std::uint32_t from_b = 0;
    for (int j = first; j < last; ++j) from_b |= 1u << (bits - 1 - j);
    child.field[f] = static_cast<std::uint16_t>((to_gray(a.field[f]) & ~from_b) | (to_gray(b.field[f]) & from_b));
  }
  if (params_.mutation_rate > 0) {
    // Geometric skips between mutated bits: one draw per mutation instead of one per bit.
    std::geometric_distribution<int> gap(params_.mutation_rate);
    for (int i = gap(rng_); i < total; i += 1 + gap(rng_)) codec_.flip(child, i);
  }
  for (auto& f : child.field) f = from_gray(f);
  return child;
}

Gene RmGa::pivot_move(const Gene& parent) {
  return dualeye::pivot_move(codec_, parent, pivots_marker_mm_, params_.pivot_max_deg, rng_);
}

void RmGa::score(FitnessBackend& backend, std::size_t first) {
  const std::size_t n = genes_.size() - first;
  poses_.resize(n);
  for (std::size_t i = 0; i < n; ++i) poses_[i] = codec_.decode(genes_[first + i]);
  backend.evaluate(poses_, std::span<double>(fitness_).subspan(first, n));
}

void RmGa::rank() {
  std::vector<std::size_t> order(genes_.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable, so equal fitness keeps the older gene first and runs are repeatable.
  std::stable_sort(order.begin(), order.end(), [&](auto i, auto j) { return fitness_[i] > fitness_[j]; });
  std::vector<Gene> genes(genes_.size());
  std::vector<double> fitness(genes_.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    genes[i] = genes_[order[i]];
    fitness[i] = fitness_[order[i]];
  }
  genes_.swap(genes);
  fitness_.swap(fitness);
}

void RmGa::one_generation(FitnessBackend& backend) {
  for (std::size_t i = elites_; i < genes_.size(); ++i) genes_[i] = offspring();
  score(backend, elites_);
  rank();
}

long RmGa::refine(FitnessBackend& backend, int generations) {
  for (int g = 0; g < generations; ++g) one_generation(backend);
  return static_cast<long>(generations) * (params_.population - elites_);
}

long RmGa::polish(FitnessBackend& backend, int rounds) {
  constexpr int kLargestStep = 32;
  long evaluations = 0;
  std::vector<Gene> candidates;
  std::vector<double> scores;
  for (int round = 0; round < rounds; ++round) {
    candidates.clear();
    for (int f = 0; f < 6; ++f)
      for (int step = 1; step <= kLargestStep; step *= 2)
        for (int sign : {-1, 1}) {
          const int moved = genes_.front().field[f] + sign * step;
          if (moved < 0 || moved > codec_.max_field()) continue;
          Gene g = genes_.front();
          g.field[f] = static_cast<std::uint16_t>(moved);
          candidates.push_back(g);
        }
    poses_.resize(candidates.size());
    scores.resize(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) poses_[i] = codec_.decode(candidates[i]);
    backend.evaluate(poses_, scores);
    evaluations += static_cast<long>(candidates.size());
    const auto best = std::max_element(scores.begin(), scores.end()) - scores.begin();
    if (scores[best] <= fitness_.front()) break;
    // The old best stays as the runner-up; the worst gene makes room.
    genes_.back() = candidates[best];
    fitness_.back() = scores[best];
    rank();
  }
  return evaluations;
}

EvolveStats RmGa::evolve_frame(FitnessBackend& backend, double detect_threshold) {
  const auto start = Clock::now();
  EvolveStats stats;
  const std::size_t n = params_.population;
  if (genes_.size() != n) {
    genes_.resize(n);
    fitness_.assign(n, 0.0);
    for (auto& g : genes_) g = random_gene();
    stats.reseeded = true;
  } else if (best_fitness() < detect_threshold) {
    // Lost: redraw the worst part of the non-elites; the elites stay in case the marker is only dim.
    const std::size_t redraw = static_cast<std::size_t>(std::lround(params_.reseed_fraction * (n - elites_)));
    for (std::size_t i = n - redraw; i < n; ++i) genes_[i] = random_gene();
    stats.reseeded = redraw > 0;
  }
  // The images changed since the survivors were scored.
  score(backend, 0);
  rank();
  stats.evaluations = static_cast<long>(n);

  const long children = static_cast<long>(n) - elites_;
  if (params_.generations_per_frame > 0) {
    refine(backend, params_.generations_per_frame);
    stats.generations = params_.generations_per_frame;
  } else {
    // auto: as many generations as fit the budget, judged by the slowest generation so far.
    double slowest_ms = 0;
    while (true) {
      const double before = ms_since(start);
      if (stats.generations > 0 && before + slowest_ms > params_.frame_budget_ms) break;
      one_generation(backend);
      slowest_ms = std::max(slowest_ms, ms_since(start) - before);
      ++stats.generations;
    }
  }
  stats.evaluations += children * stats.generations;
  return stats;
}

}  // namespace dualeye
