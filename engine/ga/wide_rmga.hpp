// Wide RM-GA: the RM-GA for large populations (tens of thousands of genes), specified exactly so that it runs
// the same on the CPU (this twin) and on the device (engine/vulkan/device_evolution.hpp, shaders/evolve_*.comp),
// bit for bit given the same fitness values. Linear-time selection replaces the sort; every random number comes
// from the counter-based RNG (engine/ga/counter_rng.hpp), so no state but the population crosses frames.
//
// Integers (wide_layout, computed once on the host for both twins):
//   N = population, L = 6 * bits, E = clamp(lround(selection_rate * N), 2, N - 1) elites,
//   R = lround(reseed_fraction * (N - E)) genes redrawn when the marker was lost,
//   mutation threshold M = min(2^32 - 1, floor(mutation_rate * 2^32)).
// Genes: six bits-bit fields; bit i of the L-bit string is bit (bits - 1 - i % bits) of field i / bits
//   (field-major, MSB first: GeneCodec::bit). Fitness: float.
// RNG: key(g) = stream_key(seed, frame, g), frame = the number of evolve_frame calls before this one,
//   draw(key, gene index, slot).
// Uniform gene at index i: field f = draw(key(0), i, f) >> (32 - bits).
// Fitness bin of f: f' = f clamped to [-1, 1] (NaN -> -1); bin = clamp(floor(f' * 2048) + 2048, 0, 4095).
//   f' * 2048 is a power-of-two scaling, exact in IEEE float on CPU and GPU alike (for normal f'; a GPU may
//   flush a denormal to zero, which only the bin of a negative denormal would notice).
// Selection of E elites from N (fitness f_i, bin b_i): t = the largest bin with #{b_i >= t} >= E; the elites
//   are every i with b_i > t, and the first E - #{b_i > t} indices with b_i == t. They keep their index order:
//   elite i goes to slot #{elites with index < i}. This is exactly the first E of a stable sort by bin
//   descending (tests/test_wide_rmga.cpp checks that), found by a histogram and prefix sums.
// Breeding the child in slot j (E <= j < N), generation g >= 1, key = key(g), e = the elites in slot order:
//   a = e[draw(key, j, 0) % E], b = e[draw(key, j, 1) % E]; c0 = draw(key, j, 2) % (L + 1),
//   c1 = draw(key, j, 3) % (L + 1); lo = min(c0, c1), hi = max(c0, c1); bit i of the child is bit i of b for
//   lo <= i < hi, else of a (two-point crossover); then bit i is flipped where draw(key, j, 4 + i) < M.
// A frame, G generations:
//   1. cold start (first frame, or after reset): every gene i < N drawn uniformly; else, if the previous frame's
//      best fitness was under detect_threshold (compared in double), genes N - R .. N - 1 drawn uniformly.
//   2. every gene scored on the new images.
//   3. G times: select; the new population is the E elites in slots 0..E-1 (with their fitness) and the
//      children bred from them in slots E..N-1; score the children.
//   4. best = argmax fitness, ties to the lowest index.
// Off the shared spec, on the CPU alone (rescore_best): the fitness above may be a cheap coarse one
// (ga.coarse_level), and the frame then ends with the `count` genes best on it scored again on the exact one;
// best = the argmax of those, ties to the lowest index. Also the CPU's alone (replace_tail): between frames the
// last genes may be replaced by genes of the caller's (the wide search's pivot moves of its best). Selection and
// breeding are the spec's either way.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "dualeye/config.hpp"
#include "dualeye/gene.hpp"
#include "engine/fitness/backend.hpp"
#include "engine/parallel/worker_pool.hpp"

namespace dualeye {

// Scores genes[i] into fitness[i]; both spans have the same length.
using GeneFitness = std::function<void(std::span<const Gene> genes, std::span<float> fitness)>;

namespace wide {

inline constexpr int kBins = 4096;

// The integers of the spec, shared by the CPU twin and the device. Throws std::invalid_argument for a
// population under 4, rates outside their ranges or bits outside 2..16.
struct Layout {
  std::uint32_t population = 0;
  std::uint32_t elites = 0;
  std::uint32_t reseed = 0;
  std::uint32_t bits = 0;
  std::uint32_t mutation_threshold = 0;
  std::uint32_t seed = 0;
};
Layout layout(const GaParams& params);

std::uint32_t fitness_bin(float fitness);
// The elite indices in index order.
std::vector<std::uint32_t> select_elites(std::span<const float> fitness, std::uint32_t elites);
Gene uniform_gene(const Layout& layout, std::uint32_t key, std::uint32_t index);
Gene breed(const Layout& layout, std::uint32_t key, std::uint32_t child, std::span<const Gene> elites);

}  // namespace wide

struct WideFrameStats {
  int generations = 0;
  long evaluations = 0;
  bool reseeded = false;  // cold start or a redraw after a lost marker
};

class WideRmGa {
 public:
  explicit WideRmGa(const GaParams& params);

  WideFrameStats evolve_frame(const GeneFitness& fitness, int generations, double detect_threshold);
  void reset();  // the next frame is a cold start
  // Breeding splits over `pool` (each child depends only on its slot and the elites, so the population is the
  // same); null: on the calling thread. The pool must outlive its use here.
  void set_pool(WorkerPool* pool) { pool_ = pool; }
  // Whether the next frame starts lost: a cold start, or the last frame's best under detect_threshold (compared
  // in double), the frames on which step 1 redraws genes.
  bool lost(double detect_threshold) const {
    return cold_ || static_cast<double>(fitness_[best_]) < detect_threshold;
  }
  // After evolve_frame: the min(count, N) genes that select_elites would keep get `exact`'s fitness in place,
  // and best() becomes the best of them (so the next frame's detect_threshold test reads an exact value too).
  // Returns the evaluations spent.
  long rescore_best(const GeneFitness& exact, std::uint32_t count);
  // After a frame: the last k slots but best()'s get `genes` (k of them, k < N - E, so no elite goes), their
  // fitness unknown (NaN) until the next frame scores every gene; best() stays. Throws std::invalid_argument
  // for k >= N - E or before the first frame.
  void replace_tail(std::span<const Gene> genes);

  const wide::Layout& layout() const { return layout_; }
  std::span<const Gene> population() const { return genes_; }
  std::span<const float> fitness() const { return fitness_; }
  std::uint32_t best_index() const { return best_; }
  const Gene& best() const { return genes_[best_]; }
  float best_fitness() const { return fitness_[best_]; }

 private:
  void select_and_breed(std::uint32_t generation);

  wide::Layout layout_;
  WorkerPool* pool_ = nullptr;
  std::uint32_t frame_ = 0;
  bool cold_ = true;
  std::uint32_t best_ = 0;
  std::vector<Gene> genes_, next_genes_;
  std::vector<float> fitness_, next_fitness_;
};

// The exact test fitness of the twin tests: f = 1 - min(sum_i |field_i - target_i|, 16383) / 8192. Every
// value is a multiple of 2^-13 in [-1, 1], exact in float, and one bin is 4 units of L1 distance, so
// selection sees the slope all the way to the target. shaders/fitness_analytic.comp computes the same.
GeneFitness analytic_fitness(const Gene& target);

// Scores genes through a FitnessBackend: decoded by the codec (split over `pool` when there is one), evaluated
// in double, rounded to float. The backend and the pool must outlive the returned callable.
GeneFitness backend_fitness(FitnessBackend& backend, const GeneCodec& codec, WorkerPool* pool = nullptr);

}  // namespace dualeye
