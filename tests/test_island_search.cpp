// The island search on a fitness with a known false peak: a broad one of height 0.85 that a single population
// falls into, and a narrow true one of height 1; lowered or scaled, for the leader's restart when it was never
// detected, and its hold on the pose when it was.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/ga/island_search.hpp"

namespace dualeye {
namespace {

class TwoPeaks final : public FitnessBackend {
 public:
  const char* name() const override { return "two-peaks"; }
  void set_frame(const SegmentedImage&, const SegmentedImage&) override {}
  void evaluate(std::span<const Transform> poses, std::span<double> fitness) override {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const Eigen::Vector3d& t = poses[i].translation_mm;
      fitness[i] = gain * std::max(false_height * bump(t, false_peak, 150), bump(t, true_peak, true_radius_mm));
    }
  }
  static double bump(const Eigen::Vector3d& t, const Eigen::Vector3d& centre, double radius_mm) {
    const double d = (t - centre).norm();
    return d > radius_mm ? 0.0 : std::exp(-d * d / (2 * radius_mm * radius_mm / 9));
  }
  Eigen::Vector3d false_peak{0, 0, 700}, true_peak{-300, 150, 350};
  double false_height = 0.85, true_radius_mm = 100;
  double gain = 1;  // all of the fitness: < 1 stands for a dimmed or partly hidden marker
};

constexpr unsigned kSeeds = 5;

// The search's best gene after 80 frames on TwoPeaks from a cold start, with `islands` populations.
struct Outcome {
  Eigen::Vector3d t_mm;
  double fitness;
};
Outcome search_two_peaks(unsigned seed, int islands) {
  const GeneCodec codec(SearchBox{}, 12);
  GaParams params;
  params.seed = seed;
  params.islands = islands;
  IslandSearch search(codec, params, {});
  TwoPeaks backend;
  for (int frame = 0; frame < 80; ++frame) search.evolve_frame(backend, 0.6);
  return {codec.decode(search.best()).translation_mm, search.best_fitness()};
}

// The islands' reason to exist: on the same seeds one population (the other defaults kept) stays on the false peak.
TEST(IslandSearch, ASinglePopulationStaysOnTheFalsePeak) {
  const TwoPeaks peaks;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    const Outcome one = search_two_peaks(seed, 1);
    EXPECT_LT((one.t_mm - peaks.false_peak).norm(), 20.0) << "seed " << seed;
    EXPECT_LT(one.fitness, 0.86) << "seed " << seed;
  }
}

TEST(IslandSearch, LeavesTheFalsePeakForTheTrueOne) {
  const TwoPeaks peaks;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    const Outcome six = search_two_peaks(seed, GaParams{}.islands);
    EXPECT_LT((six.t_mm - peaks.true_peak).norm(), 5.0) << "seed " << seed;
    EXPECT_GT(six.fitness, 0.99) << "seed " << seed;
  }
}

TEST(IslandSearch, TheLeaderHoldsTheBestGeneOfAllIslands) {
  const GeneCodec codec(SearchBox{}, 12);
  IslandSearch search(codec, GaParams{}, {});
  TwoPeaks backend;
  for (int frame = 0; frame < 10; ++frame) {
    const EvolveStats stats = search.evolve_frame(backend, 0.6);
    for (int i = 0; i < search.island_count(); ++i)
      EXPECT_LE(search.island(i).best_fitness(), search.best_fitness());
    // Six islands of 60, each re-scored and 9 generations of 24 children, plus the leader's 18 generations and
    // at most 8 polish rounds of at most 72 moves.
    EXPECT_GE(stats.evaluations, 6 * (60 + 9 * 24) + 18 * 24);
    EXPECT_LE(stats.evaluations, 6 * (60 + 9 * 24) + 18 * 24 + 8 * 72);
  }
}

TEST(IslandSearch, OneIslandWithoutExtrasIsThePlainGa) {
  const GeneCodec codec(SearchBox{}, 12);
  GaParams params;
  params.islands = 1;
  params.leader_generations = 0;
  params.polish_rounds = 0;
  IslandSearch search(codec, params, {});
  RmGa plain(codec, params);
  TwoPeaks a, b;
  for (int frame = 0; frame < 5; ++frame) {
    search.evolve_frame(a, 0.6);
    plain.evolve_frame(b, 0.6);
    EXPECT_EQ(search.best(), plain.best());
  }
}

// How often the lead passed to another island over `frames` frames of `backend` from a cold start.
int lead_changes(FitnessBackend& backend, const GaParams& params, int frames) {
  IslandSearch search(GeneCodec(SearchBox{}, 12), params, {});
  int changes = 0, last = -1;
  for (int frame = 0; frame < frames; ++frame) {
    search.evolve_frame(backend, 0.6);
    changes += frame > 0 && search.leader() != last;
    last = search.leader();
  }
  return changes;
}

// Nothing reaches detection: the false peak tops out at 0.5, and the true one is too narrow for any island to
// find. Without the rule the island on the false peak's top keeps the lead, as no explorer gets higher; with it
// that island starts again after `leader_restart_frames` frames, and the lead passes to an explorer.
TEST(IslandSearch, ALeaderNeverDetectedStartsAgain) {
  TwoPeaks backend;
  backend.false_height = 0.5;
  backend.true_radius_mm = 1e-3;
  GaParams params;
  EXPECT_EQ(params.leader_restart_frames, 4);
  EXPECT_GE(lead_changes(backend, params, 40), 40 / (4 + 1) - 1);
  params.leader_restart_frames = 0;
  EXPECT_LE(lead_changes(backend, params, 40), 2);  // while the first frames' climb is decided
}

// Detected, then under detection (a sphere hidden, the marker dimmed): the leader keeps its pose, whatever
// leader_restart_frames says, as the pose it holds was right a moment ago.
TEST(IslandSearch, ALeaderOnceDetectedKeepsItsPoseUnderDetection) {
  const GeneCodec codec(SearchBox{}, 12);
  GaParams params;
  params.leader_restart_frames = 1;
  IslandSearch search(codec, params, {});
  TwoPeaks backend;
  for (int frame = 0; frame < 80; ++frame) search.evolve_frame(backend, 0.6);
  ASSERT_GT(search.best_fitness(), 0.99);
  backend.gain = 0.5;
  for (int frame = 0; frame < 20; ++frame) {
    search.evolve_frame(backend, 0.6);
    EXPECT_LT(search.best_fitness(), 0.6);
    EXPECT_LT((codec.decode(search.best()).translation_mm - backend.true_peak).norm(), 5.0) << "frame " << frame;
  }
}

TEST(IslandSearch, RejectsZeroIslands) {
  GaParams params;
  params.islands = 0;
  EXPECT_THROW(IslandSearch(GeneCodec(SearchBox{}, 12), params, {}), std::invalid_argument);
}

}  // namespace
}  // namespace dualeye
