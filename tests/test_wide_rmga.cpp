// The wide RM-GA's CPU twin against independent truths: a stable sort for selection, binomial bounds for the
// operators, a known optimum for the analytic fitness, the renderer's pose for the image fitness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "engine/fitness/reference_backend.hpp"
#include "engine/ga/counter_rng.hpp"
#include "engine/ga/wide_rmga.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye {
namespace {

// The bin written independently, in double: exact for every float input.
std::uint32_t bin_in_double(float f) {
  const double clamped = std::isnan(f) ? -1.0 : std::clamp(static_cast<double>(f), -1.0, 1.0);
  return static_cast<std::uint32_t>(std::clamp(std::floor(clamped * 2048) + 2048, 0.0, 4095.0));
}

GaParams params_for(int population, unsigned seed = 7) {
  GaParams p;
  p.population = population;
  p.seed = seed;
  return p;
}

int l1(const Gene& a, const Gene& b) {
  int d = 0;
  for (int f = 0; f < 6; ++f) d += std::abs(a.field[f] - b.field[f]);
  return d;
}

TEST(WideRmGa, FitnessBinsAtHandPickedValues) {
  EXPECT_EQ(wide::fitness_bin(-1.0f), 0u);
  EXPECT_EQ(wide::fitness_bin(-7.0f), 0u);
  EXPECT_EQ(wide::fitness_bin(std::nanf("")), 0u);
  EXPECT_EQ(wide::fitness_bin(0.0f), 2048u);
  EXPECT_EQ(wide::fitness_bin(-0.0005f), 2046u);  // -1.024 floors to -2
  EXPECT_EQ(wide::fitness_bin(1.0f / 2048), 2049u);
  EXPECT_EQ(wide::fitness_bin(std::nextafter(1.0f / 2048, 0.0f)), 2048u);
  EXPECT_EQ(wide::fitness_bin(0.5f), 3072u);
  EXPECT_EQ(wide::fitness_bin(0.99999f), 4095u);
  EXPECT_EQ(wide::fitness_bin(1.0f), 4095u);
  EXPECT_EQ(wide::fitness_bin(3.0f), 4095u);
}

TEST(WideRmGa, HistogramSelectionIsTheHeadOfAStableSortByBin) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const std::uint32_t n = 1000 + 97 * trial;
    // Coarse values make many genes share a bin, so the tie rule (lowest index first) is exercised.
    std::uniform_int_distribution<int> coarse(-40, 40);
    std::uniform_real_distribution<float> fine(-1.2f, 1.2f);
    std::vector<float> fitness(n);
    for (float& f : fitness) f = trial % 2 ? fine(rng) : coarse(rng) / 41.0f;
    const std::uint32_t elites = static_cast<std::uint32_t>(std::lround(0.6 * n));

    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return bin_in_double(fitness[a]) > bin_in_double(fitness[b]); });
    order.resize(elites);
    std::sort(order.begin(), order.end());
    EXPECT_EQ(wide::select_elites(fitness, elites), order) << "trial " << trial;
  }
}

TEST(WideRmGa, UniformGenesCoverTheFieldRange) {
  const wide::Layout layout = wide::layout(params_for(64));
  double sum = 0;
  std::uint16_t lo = 0xffff, hi = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    for (std::uint16_t v : wide::uniform_gene(layout, 99, i).field) {
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  EXPECT_LT(hi, 4096);
  EXPECT_LT(lo, 8);
  EXPECT_GT(hi, 4088);
  // Mean of 6n draws, uniform on 0..4095: sd of the mean = 4096 / sqrt(12 * 6n).
  EXPECT_NEAR(sum / (6.0 * n), 2047.5, 5 * 4096 / std::sqrt(12.0 * 6 * n));
}

// Parents all zeros and all ones: a child's ones are then exactly the bits it took from the ones parent.
TEST(WideRmGa, CrossoverTakesOneContiguousSegmentFromTheSecondParent) {
  GaParams p = params_for(64);
  p.mutation_rate = 0;
  const wide::Layout layout = wide::layout(p);
  Gene ones;
  ones.field.fill(4095);
  const std::vector<Gene> elites = {Gene{}, ones};
  const int length = 72, children = 20000;
  double segment_sum = 0;
  int segments = 0;
  for (int j = 0; j < children; ++j) {
    const Gene child = wide::breed(layout, 1234, j, elites);
    std::vector<bool> bit(length);
    for (int i = 0; i < length; ++i) bit[i] = (child.field[i / 12] >> (11 - i % 12)) & 1;
    // Either the ones form one run (a = zeros, b = ones) or the zeros do (a = ones, b = zeros).
    auto runs = [&](bool value) {
      int count = 0;
      for (int i = 0; i < length; ++i) count += bit[i] == value && (i == 0 || bit[i - 1] != value);
      return count;
    };
    ASSERT_TRUE(runs(true) <= 1 || runs(false) <= 1) << "child " << j;
    if (runs(true) == 1 && runs(false) == 2) {  // a = zeros, b = ones, a segment strictly inside
      segment_sum += std::count(bit.begin(), bit.end(), true);
      ++segments;
    }
  }
  // Cuts uniform on 0..L, conditioned on 0 < lo < hi < L: every such pair equally likely; its mean length, enumerated.
  double expected = 0, cases = 0;
  for (int lo = 1; lo < length; ++lo)
    for (int hi = lo + 1; hi < length; ++hi) expected += hi - lo, cases += 1;
  expected /= cases;
  // P(a = zeros, b = ones) = 1/4, times P(0 < lo < hi < L) = (L - 1)(L - 2) / (L + 1)^2.
  const double share = 0.25 * (length - 1) * (length - 2) / ((length + 1.0) * (length + 1));
  EXPECT_NEAR(segments, share * children, 5 * std::sqrt(children * share * (1 - share)));
  EXPECT_NEAR(segment_sum / segments, expected, 1.0);
}

TEST(WideRmGa, MutationFlipsEachBitAtTheConfiguredRate) {
  GaParams p = params_for(64);
  p.mutation_rate = 0.01;
  const wide::Layout layout = wide::layout(p);
  Gene parent;
  parent.field = {100, 2000, 3000, 17, 4095, 1};
  const std::vector<Gene> elites = {parent, parent};
  const int length = 72, children = 40000;
  std::vector<int> flips(length);
  for (int j = 0; j < children; ++j) {
    const Gene child = wide::breed(layout, 77, j, elites);
    for (int i = 0; i < length; ++i) flips[i] += ((child.field[i / 12] ^ parent.field[i / 12]) >> (11 - i % 12)) & 1;
  }
  const double trials = static_cast<double>(children) * length;
  const double total = std::accumulate(flips.begin(), flips.end(), 0.0);
  EXPECT_NEAR(total, 0.01 * trials, 5 * std::sqrt(trials * 0.01 * 0.99));
  for (int i = 0; i < length; ++i) EXPECT_NEAR(flips[i], 0.01 * children, 5 * std::sqrt(children * 0.01 * 0.99)) << i;
}

TEST(WideRmGa, ConvergesOnTheAnalyticFitnessAndTheBestBinNeverDrops) {
  const Gene target{{1234, 3001, 77, 2048, 4000, 513}};
  const GeneFitness fitness = analytic_fitness(target);
  WideRmGa ga(params_for(4096));
  std::uint32_t best_bin = 0;
  for (int frame = 0; frame < 12; ++frame) {
    const WideFrameStats stats = ga.evolve_frame(fitness, 10, 0.0);
    EXPECT_EQ(stats.evaluations, 4096 + 10 * (4096 - 2458));
    EXPECT_EQ(stats.reseeded, frame == 0);
    EXPECT_GE(wide::fitness_bin(ga.best_fitness()), best_bin);
    best_bin = wide::fitness_bin(ga.best_fitness());
  }
  EXPECT_LE(l1(ga.best(), target), 4) << "best fitness " << ga.best_fitness();
  EXPECT_EQ(ga.best_fitness(), 1.0f - l1(ga.best(), target) / 8192.0f);
}

TEST(WideRmGa, ElitesKeepTheirIndexOrderAndTheirFitness) {
  const Gene target{{100, 200, 300, 400, 500, 600}};
  const GeneFitness fitness = analytic_fitness(target);
  WideRmGa ga(params_for(512));
  ga.evolve_frame(fitness, 0, 0.0);
  const std::vector<Gene> before(ga.population().begin(), ga.population().end());
  const std::vector<std::uint32_t> chosen = wide::select_elites(ga.fitness(), ga.layout().elites);
  ga.evolve_frame(fitness, 1, 0.0);
  for (std::size_t s = 0; s < chosen.size(); ++s) ASSERT_EQ(ga.population()[s], before[chosen[s]]) << s;
  std::vector<float> rescored(ga.population().size());
  fitness(ga.population(), rescored);
  EXPECT_TRUE(std::equal(rescored.begin(), rescored.end(), ga.fitness().begin()));
}

// Evolved on one fitness (the coarse level's stand-in), then rescored on another: exactly the genes that
// select_elites keeps get the second fitness, the others keep the first, and the best is the best of the rescored.
TEST(WideRmGa, RescoreBestRescoresTheHeadAndPicksItsBest) {
  const GeneFitness coarse = analytic_fitness(Gene{{100, 200, 300, 400, 500, 600}});
  const GeneFitness exact = analytic_fitness(Gene{{900, 800, 700, 600, 500, 400}});
  WideRmGa ga(params_for(512));
  ga.evolve_frame(coarse, 2, 0.0);
  const std::vector<float> before(ga.fitness().begin(), ga.fitness().end());
  const std::vector<std::uint32_t> head = wide::select_elites(before, 50);
  EXPECT_EQ(ga.rescore_best(exact, 50), 50);
  std::vector<float> want(ga.population().size());
  exact(ga.population(), want);
  std::uint32_t best = head.front();
  for (std::uint32_t i = 0, h = 0; i < 512; ++i) {
    const bool rescored = h < head.size() && head[h] == i;
    ASSERT_EQ(ga.fitness()[i], rescored ? want[i] : before[i]) << i;
    if (rescored && want[i] > want[best]) best = i;
    h += rescored;
  }
  EXPECT_EQ(ga.best_index(), best);
  EXPECT_EQ(ga.best_fitness(), want[best]);
  EXPECT_EQ(ga.rescore_best(exact, 100000), 512);  // more than the population: all of it
  EXPECT_THROW(ga.rescore_best(exact, 0), std::invalid_argument);
}

// The tail replaced between frames: the last slots but the best's take the given genes in order from the end, no
// elite moves, and the next frame scores them with the rest.
TEST(WideRmGa, ReplaceTailKeepsTheElitesAndTheBest) {
  const GeneFitness fitness = analytic_fitness(Gene{{7, 7, 7, 7, 7, 7}});
  WideRmGa ga(params_for(100));
  EXPECT_THROW(ga.replace_tail(std::vector<Gene>(1)), std::invalid_argument);  // before the first frame
  ga.evolve_frame(fitness, 2, 0.0);
  const std::vector<Gene> before(ga.population().begin(), ga.population().end());
  const std::uint32_t best = ga.best_index(), elites = ga.layout().elites;  // 60
  std::vector<Gene> injected(39);
  for (std::size_t i = 0; i < injected.size(); ++i) injected[i] = Gene{{static_cast<std::uint16_t>(i), 0, 0, 0, 0, 0}};
  EXPECT_THROW(ga.replace_tail(std::vector<Gene>(40)), std::invalid_argument);  // 40 children, one is kept
  ga.replace_tail(injected);
  EXPECT_EQ(ga.best_index(), best);
  std::uint32_t slot = 100;
  for (std::uint32_t i = 0; i < 100; ++i) {
    if (i < elites || i == best) {
      ASSERT_EQ(ga.population()[i], before[i]) << i;
    }
  }
  for (const Gene& g : injected) {
    if (--slot == best) --slot;
    ASSERT_EQ(ga.population()[slot], g) << slot;
    EXPECT_TRUE(std::isnan(ga.fitness()[slot]));
  }
  ga.evolve_frame(fitness, 0, 0.0);
  std::vector<float> scored(100);
  fitness(ga.population(), scored);
  EXPECT_TRUE(std::equal(scored.begin(), scored.end(), ga.fitness().begin()));
}

TEST(WideRmGa, ALostMarkerRedrawsTheTailOfThePopulationOnly) {
  const GeneFitness fitness = analytic_fitness(Gene{{1, 2, 3, 4, 5, 6}});
  WideRmGa ga(params_for(1000));
  ga.evolve_frame(fitness, 3, 0.0);
  const std::vector<Gene> before(ga.population().begin(), ga.population().end());
  const std::uint32_t redrawn = ga.layout().reseed;
  EXPECT_EQ(redrawn, 200u);  // half of the 400 non-elites
  EXPECT_TRUE(ga.evolve_frame(fitness, 0, 2.0).reseeded);  // no fitness reaches 2: lost
  int changed_tail = 0;
  for (std::uint32_t i = 0; i < 1000; ++i) {
    if (i < 1000 - redrawn) ASSERT_EQ(ga.population()[i], before[i]) << i;
    else changed_tail += ga.population()[i] != before[i];
  }
  EXPECT_GT(changed_tail, 190);
  EXPECT_FALSE(ga.evolve_frame(fitness, 0, -2.0).reseeded);
}

TEST(WideRmGa, SameSeedSameRunOtherSeedOtherRun) {
  const GeneFitness fitness = analytic_fitness(Gene{{10, 20, 30, 40, 50, 60}});
  auto run = [&](unsigned seed) {
    WideRmGa ga(params_for(256, seed));
    for (int frame = 0; frame < 3; ++frame) ga.evolve_frame(fitness, 4, 0.5);
    return std::vector<Gene>(ga.population().begin(), ga.population().end());
  };
  EXPECT_EQ(run(4), run(4));
  EXPECT_NE(run(4), run(5));
}

// Breeding and decoding split over a pool of threads change nothing: the same population and the same scores as
// on the calling thread, frame after frame (the device twin is held to the serial one in test_device_evolution).
TEST(WideRmGa, APoolOfThreadsBreedsAndScoresTheSamePopulation) {
  const perf::BenchFrame& f = perf::bench_frame();
  ReferenceBackend backend(f.scene.rig, f.scene.marker, FitnessParams{});
  backend.set_frame(f.left, f.right);
  const GeneCodec codec(SearchBox{}, 12);
  WorkerPool pool(3);
  auto run = [&](WorkerPool* with) {
    WideRmGa ga(params_for(3000));
    ga.set_pool(with);
    const GeneFitness fitness = backend_fitness(backend, codec, with);
    for (int frame = 0; frame < 2; ++frame) ga.evolve_frame(fitness, 2, FitnessParams{}.detect_threshold);
    return std::pair(std::vector<Gene>(ga.population().begin(), ga.population().end()),
                     std::vector<float>(ga.fitness().begin(), ga.fitness().end()));
  };
  const auto serial = run(nullptr), split = run(&pool);
  EXPECT_EQ(serial.first, split.first);
  EXPECT_EQ(serial.second, split.second);
}

TEST(WideRmGa, RejectsUnusableParameters) {
  EXPECT_THROW(WideRmGa(params_for(3)), std::invalid_argument);
  GaParams p = params_for(100);
  p.mutation_rate = 1.5;
  EXPECT_THROW(WideRmGa{p}, std::invalid_argument);
  p = params_for(100);
  p.reseed_fraction = -0.1;
  EXPECT_THROW(WideRmGa{p}, std::invalid_argument);
}

TEST(WideRmGa, FindsTheRenderedMarkerThroughTheReferenceBackend) {
  const perf::BenchFrame& f = perf::bench_frame();
  const sim::Scene& scene = f.scene;
  const Transform& truth = f.T_cam_marker_truth;
  ReferenceBackend backend(scene.rig, scene.marker, FitnessParams{});
  backend.set_frame(f.left, f.right);
  const GeneCodec codec(SearchBox{}, 12);
  WideRmGa ga(params_for(4096));
  const GeneFitness fitness = backend_fitness(backend, codec);
  for (int f = 0; f < 6; ++f) ga.evolve_frame(fitness, 10, FitnessParams{}.detect_threshold);
  const Transform best = codec.decode(ga.best());
  const double error_mm = (best.translation_mm - truth.translation_mm).norm();
  std::printf("best fitness %.4f, error %.2f mm, %.2f deg\n", ga.best_fitness(), error_mm,
              best.rotation.angularDistance(truth.rotation) * 180 / M_PI);
  EXPECT_LT(error_mm, 5.0);
}

}  // namespace
}  // namespace dualeye
