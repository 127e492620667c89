#include "engine/ga/wide_rmga.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/ga/counter_rng.hpp"
#include "engine/ga/elite_count.hpp"
#include "engine/model/shown.hpp"

namespace dualeye {
namespace {

// Below this many genes breeding or decoding stays on the calling thread. A child takes about 0.2 us to breed
// (bench_evolution's analytic twin frame), so from a thousand the work is well above the workers' wake-up.
constexpr std::size_t kParallelMinGenes = 1024;

}  // namespace

namespace wide {

Layout layout(const GaParams& params) {
  const int elites = elite_count(params);
  if (!(params.reseed_fraction >= 0 && params.reseed_fraction <= 1))
    throw std::invalid_argument("ga.reseed_fraction: must be in [0, 1], got " + shown(params.reseed_fraction));
  if (params.bits < 2 || params.bits > 16)
    throw std::invalid_argument("ga.bits: must be in 2..16, got " + std::to_string(params.bits));
  const long n = params.population;
  Layout l;
  l.population = static_cast<std::uint32_t>(n);
  l.elites = static_cast<std::uint32_t>(elites);
  l.reseed = static_cast<std::uint32_t>(std::lround(params.reseed_fraction * (n - l.elites)));
  l.bits = static_cast<std::uint32_t>(params.bits);
  l.mutation_threshold =
      static_cast<std::uint32_t>(std::min(4294967295.0, std::floor(params.mutation_rate * 4294967296.0)));
  l.seed = params.seed;
  return l;
}

std::uint32_t fitness_bin(float fitness) {
  const float f = fitness >= -1.0f ? std::min(fitness, 1.0f) : -1.0f;  // NaN fails the comparison: -1
  const long bin = static_cast<long>(std::floor(f * 2048.0f)) + 2048;
  return static_cast<std::uint32_t>(std::clamp(bin, 0L, static_cast<long>(kBins - 1)));
}

std::vector<std::uint32_t> select_elites(std::span<const float> fitness, std::uint32_t elites) {
  std::vector<std::uint32_t> bins(fitness.size());
  std::array<std::uint32_t, kBins> histogram{};
  for (std::size_t i = 0; i < fitness.size(); ++i) ++histogram[bins[i] = fitness_bin(fitness[i])];
  std::uint32_t threshold = kBins - 1, above = 0;  // above: genes with a bin over `threshold`
  while (above + histogram[threshold] < elites) above += histogram[threshold--];
  std::uint32_t ties_left = elites - above;
  std::vector<std::uint32_t> chosen;
  chosen.reserve(elites);
  for (std::uint32_t i = 0; i < bins.size(); ++i) {
    if (bins[i] > threshold) {
      chosen.push_back(i);
    } else if (bins[i] == threshold && ties_left > 0) {
      chosen.push_back(i);
      --ties_left;
    }
  }
  return chosen;
}

Gene uniform_gene(const Layout& layout, std::uint32_t key, std::uint32_t index) {
  const std::uint32_t stream = gene_stream(key, index);
  Gene gene;
  for (std::uint32_t f = 0; f < 6; ++f) gene.field[f] = static_cast<std::uint16_t>(draw_from(stream, f) >> (32 - layout.bits));
  return gene;
}

Gene breed(const Layout& layout, std::uint32_t key, std::uint32_t child, std::span<const Gene> elites) {
  const std::uint32_t stream = gene_stream(key, child);
  const std::uint32_t e = static_cast<std::uint32_t>(elites.size()), bits = layout.bits, length = 6 * bits;
  const Gene& a = elites[draw_from(stream, 0) % e];
  const Gene& b = elites[draw_from(stream, 1) % e];
  const std::uint32_t c0 = draw_from(stream, 2) % (length + 1), c1 = draw_from(stream, 3) % (length + 1);
  const std::uint32_t lo = std::min(c0, c1), hi = std::max(c0, c1);
  Gene out;
  for (std::uint32_t f = 0; f < 6; ++f) {
    // The bits of field f in [lo, hi) come from b: bit j of the field (MSB first) is string bit f * bits + j.
    std::uint32_t from_b = 0, flips = 0;
    for (std::uint32_t j = 0; j < bits; ++j) {
      const std::uint32_t i = f * bits + j, mask = 1u << (bits - 1 - j);
      if (i >= lo && i < hi) from_b |= mask;
      if (draw_from(stream, 4 + i) < layout.mutation_threshold) flips |= mask;
    }
    out.field[f] = static_cast<std::uint16_t>(((a.field[f] & ~from_b) | (b.field[f] & from_b)) ^ flips);
  }
  return out;
}

}  // namespace wide

WideRmGa::WideRmGa(const GaParams& params) : layout_(wide::layout(params)) {}

void WideRmGa::reset() { cold_ = true; }

WideFrameStats WideRmGa::evolve_frame(const GeneFitness& score, int generations, double detect_threshold) {
  if (generations < 0) throw std::invalid_argument("generations: must be >= 0, got " + std::to_string(generations));
  const std::uint32_t n = layout_.population, elites = layout_.elites;
  WideFrameStats stats;
  stats.generations = generations;
  if (cold_) {
    genes_.resize(n);
    fitness_.resize(n);
    next_genes_.resize(n);
    next_fitness_.resize(n);
  }
  const std::uint32_t redraw_from = cold_ ? 0 : lost(detect_threshold) ? n - layout_.reseed : n;
  stats.reseeded = redraw_from < n;
  const std::uint32_t key = wide::stream_key(layout_.seed, frame_, 0);
  for (std::uint32_t i = redraw_from; i < n; ++i) genes_[i] = wide::uniform_gene(layout_, key, i);
  cold_ = false;

  score(genes_, fitness_);
  stats.evaluations = n;
  for (int g = 1; g <= generations; ++g) {
    select_and_breed(static_cast<std::uint32_t>(g));
    score(std::span<const Gene>(genes_).subspan(elites), std::span<float>(fitness_).subspan(elites));
    stats.evaluations += n - elites;
  }
  best_ = static_cast<std::uint32_t>(std::max_element(fitness_.begin(), fitness_.end()) - fitness_.begin());
  ++frame_;
  return stats;
}

long WideRmGa::rescore_best(const GeneFitness& exact, std::uint32_t count) {
  if (count == 0) throw std::invalid_argument("rescore_best: count must be >= 1");
  const std::vector<std::uint32_t> chosen =
      wide::select_elites(fitness_, std::min(count, layout_.population));
  std::vector<Gene> genes(chosen.size());
  std::vector<float> values(chosen.size());
  for (std::size_t i = 0; i < chosen.size(); ++i) genes[i] = genes_[chosen[i]];
  exact(genes, values);
  // chosen is in index order, so the first maximum is the lowest index among equals.
  const std::size_t top = static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
  for (std::size_t i = 0; i < chosen.size(); ++i) fitness_[chosen[i]] = values[i];
  best_ = chosen[top];
  return static_cast<long>(chosen.size());
}

void WideRmGa::replace_tail(std::span<const Gene> genes) {
  const std::uint32_t n = layout_.population;
  if (cold_ || genes.size() >= n - layout_.elites)
    throw std::invalid_argument("replace_tail: " + std::to_string(genes.size()) + " genes for a tail of " +
                                std::to_string(cold_ ? 0 : n - layout_.elites - 1));
  std::uint32_t slot = n;
  for (const Gene& g : genes) {
    if (--slot == best_) --slot;
    genes_[slot] = g;
    fitness_[slot] = std::numeric_limits<float>::quiet_NaN();
  }
}

void WideRmGa::select_and_breed(std::uint32_t generation) {
  const std::vector<std::uint32_t> chosen = wide::select_elites(fitness_, layout_.elites);
  for (std::size_t s = 0; s < chosen.size(); ++s) {
    next_genes_[s] = genes_[chosen[s]];
    next_fitness_[s] = fitness_[chosen[s]];
  }
  const std::span<const Gene> elites(next_genes_.data(), chosen.size());
  const std::uint32_t key = wide::stream_key(layout_.seed, frame_, generation);
  const std::size_t children = layout_.population - layout_.elites;
  run_ranges(pool_, children, kParallelMinGenes, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t j = begin; j < end; ++j) {
      const auto slot = static_cast<std::uint32_t>(layout_.elites + j);
      next_genes_[slot] = wide::breed(layout_, key, slot, elites);
    }
  });
  genes_.swap(next_genes_);
  fitness_.swap(next_fitness_);
}

GeneFitness analytic_fitness(const Gene& target) {
  return [target](std::span<const Gene> genes, std::span<float> fitness) {
    for (std::size_t i = 0; i < genes.size(); ++i) {
      int distance = 0;
      for (int f = 0; f < 6; ++f) distance += std::abs(genes[i].field[f] - target.field[f]);
      fitness[i] = 1.0f - static_cast<float>(std::min(distance, 16383)) / 8192.0f;
    }
  };
}

GeneFitness backend_fitness(FitnessBackend& backend, const GeneCodec& codec, WorkerPool* pool) {
  return [&backend, codec, pool, poses = std::vector<Transform>(), values = std::vector<double>()](
             std::span<const Gene> genes, std::span<float> fitness) mutable {
    poses.resize(genes.size());
    values.resize(genes.size());
    run_ranges(pool, genes.size(), kParallelMinGenes, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) poses[i] = codec.decode(genes[i]);
    });
    backend.evaluate(poses, values);
    std::transform(values.begin(), values.end(), fitness.begin(), [](double v) { return static_cast<float>(v); });
  };
}

}  // namespace dualeye
