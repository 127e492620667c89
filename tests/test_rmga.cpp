// RM-GA behaviour on fitness functions whose optimum is known analytically.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/ga/rmga.hpp"

namespace dualeye {
namespace {

// A smooth single peak at `target`: 1 there, falling with distance and rotation angle, and exactly 0 beyond
// 250 mm, as the image fitness is when no projected sphere overlaps its sphere.
class PeakBackend final : public FitnessBackend {
 public:
  explicit PeakBackend(const Transform& target) : target_(target) {}
  const char* name() const override { return "peak"; }
  void set_frame(const SegmentedImage&, const SegmentedImage&) override {}
  void evaluate(std::span<const Transform> poses, std::span<double> fitness) override {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const double d_mm = (poses[i].translation_mm - target_.translation_mm).norm();
      const double a_rad = poses[i].rotation.angularDistance(target_.rotation);
      fitness[i] = d_mm > 250 ? 0.0 : std::exp(-d_mm * d_mm / (2 * 80.0 * 80.0)) * std::exp(-a_rad * a_rad / (2 * 0.3 * 0.3));
    }
    calls += poses.size();
  }
  Transform target_;
  long calls = 0;
};

Transform pose(double x, double y, double z, double yaw_deg) {
  Transform T;
  T.translation_mm = {x, y, z};
  T.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitY()));
  return T;
}

TEST(RmGa, ConvergesOnAKnownPeakFromAColdStart) {
  const GeneCodec codec(SearchBox{}, 12);
  RmGa ga(codec, GaParams{});
  PeakBackend backend(pose(55, -30, 640, 12));
  for (int frame = 0; frame < 120; ++frame) ga.evolve_frame(backend, 0.6);
  const Transform best = codec.decode(ga.best());
  EXPECT_LT((best.translation_mm - backend.target_.translation_mm).norm(), 3.0);
  EXPECT_LT(best.rotation.angularDistance(backend.target_.rotation) * 180 / M_PI, 1.5);
}

TEST(RmGa, ElitesSurviveSoTheBestNeverGetsWorseOnAStaticScene) {
  const GeneCodec codec(SearchBox{}, 12);
  RmGa ga(codec, GaParams{});
  PeakBackend backend(pose(-100, 40, 800, -20));
  double previous = -1;
  for (int frame = 0; frame < 30; ++frame) {
    const EvolveStats stats = ga.evolve_frame(backend, 0.0);
    EXPECT_GE(ga.best_fitness(), previous);
    previous = ga.best_fitness();
    // Per frame: every gene re-scored once, then only the children of each generation.
    EXPECT_EQ(stats.evaluations, 60 + 9 * (60 - 36));
    EXPECT_EQ(stats.generations, 9);
  }
  EXPECT_EQ(ga.elite_count(), 36);
  for (std::size_t i = 1; i < ga.fitness().size(); ++i) EXPECT_GE(ga.fitness()[i - 1], ga.fitness()[i]);
}

TEST(RmGa, SameSeedSameRunOtherSeedOtherRun) {
  const GeneCodec codec(SearchBox{}, 12);
  auto run = [&](unsigned seed) {
    GaParams params;
    params.seed = seed;
    RmGa ga(codec, params);
    PeakBackend backend(pose(0, 0, 600, 0));
    for (int frame = 0; frame < 5; ++frame) ga.evolve_frame(backend, 0.6);
    return std::vector<Gene>(ga.population().begin(), ga.population().end());
  };
  EXPECT_EQ(run(4), run(4));
  EXPECT_NE(run(4), run(5));
}

TEST(RmGa, FindsTheMarkerAgainAfterItJumps) {
  const GeneCodec codec(SearchBox{}, 12);
  RmGa ga(codec, GaParams{});
  PeakBackend backend(pose(-250, -120, 400, 0));
  for (int frame = 0; frame < 80; ++frame) ga.evolve_frame(backend, 0.6);
  ASSERT_GT(ga.best_fitness(), 0.9);
  // The whole population now sits far from the new place: only the redrawn genes can find it.
  backend.target_ = pose(250, 120, 1000, 10);
  bool reseeded = false;
  for (int frame = 0; frame < 150; ++frame) reseeded |= ga.evolve_frame(backend, 0.6).reseeded;
  EXPECT_TRUE(reseeded);
  const Transform best = codec.decode(ga.best());
  EXPECT_LT((best.translation_mm - backend.target_.translation_mm).norm(), 5.0);
}

TEST(RmGa, AutoGenerationsStayWithinTheBudget) {
  const GeneCodec codec(SearchBox{}, 12);
  GaParams params;
  params.generations_per_frame = 0;
  params.frame_budget_ms = 5;
  RmGa ga(codec, params);
  PeakBackend backend(pose(0, 0, 600, 0));
  const EvolveStats stats = ga.evolve_frame(backend, 0.6);
  EXPECT_GE(stats.generations, 1);
  EXPECT_EQ(stats.evaluations, 60 + stats.generations * 24L);
  EXPECT_EQ(backend.calls, stats.evaluations);
}

TEST(RmGa, RejectsUnusableParameters) {
  const GeneCodec codec(SearchBox{}, 12);
  GaParams tiny;
  tiny.population = 3;
  EXPECT_THROW(RmGa(codec, tiny), std::invalid_argument);
  GaParams keep_all;
  keep_all.selection_rate = 1.0;
  EXPECT_THROW(RmGa(codec, keep_all), std::invalid_argument);
}

}  // namespace
}  // namespace dualeye

namespace dualeye {
namespace {

TEST(RmGa, PolishClimbsTheLastMillimetresAlongSingleFields) {
  const GeneCodec codec(SearchBox{}, 12);
  GaParams params;
  params.generations_per_frame = 1;
  RmGa ga(codec, params);
  PeakBackend backend(pose(10, 5, 700, 3));
  for (int frame = 0; frame < 40; ++frame) ga.evolve_frame(backend, 0.6);
  ASSERT_GT(ga.best_fitness(), 0.5);
  const double before = ga.best_fitness();
  const double before_mm = (codec.decode(ga.best()).translation_mm - backend.target_.translation_mm).norm();
  ASSERT_GT(before_mm, 1.0) << "the GA alone must not have got there yet, or this proves nothing";
  const long evaluations = ga.polish(backend, 50);
  EXPECT_GT(evaluations, 0);
  EXPECT_GE(ga.best_fitness(), before);
  // A smooth peak: coordinate moves alone reach it to within a few field steps (0.2 mm in x, y, z).
  const Transform best = codec.decode(ga.best());
  EXPECT_LT((best.translation_mm - backend.target_.translation_mm).norm(), 1.0);
  EXPECT_LT(best.rotation.angularDistance(backend.target_.rotation) * 180 / M_PI, 0.5);
  for (std::size_t i = 1; i < ga.fitness().size(); ++i) EXPECT_GE(ga.fitness()[i - 1], ga.fitness()[i]);
}

}  // namespace
}  // namespace dualeye

namespace dualeye {
namespace {

TEST(RmGa, PivotChildrenKeepOneOfTheirParentsSpheresInPlace) {
  const GeneCodec codec(SearchBox{}, 12);
  const std::vector<Eigen::Vector3d> spheres = {{-60, 0, 0}, {0, -60, -20}, {60, 0, 0}};
  GaParams params;
  params.pivot_rate = 1.0;  // every child a pivot move
  params.generations_per_frame = 1;
  RmGa ga(codec, params, spheres);
  PeakBackend backend(pose(0, 0, 600, 0));
  ga.evolve_frame(backend, 0.0);
  // After the frame's single generation the children are somewhere in the ranking; each must have a sphere
  // centre (camera frame) where some gene of the population, its parent among them, has the same sphere.
  const auto genes = ga.population();
  int children_checked = 0;
  for (const Gene& child : genes) {
    const Transform Tc = codec.decode(child);
    bool pivoted = false;
    for (const Gene& other : genes) {
      if (other == child) continue;
      const Transform To = codec.decode(other);
      for (const Eigen::Vector3d& c : spheres) pivoted |= (Tc.apply(c) - To.apply(c)).norm() < 0.5;
    }
    children_checked += pivoted ? 1 : 0;
  }
  // The 24 children at least (the 36 elites were uniform draws and share no sphere by chance).
  EXPECT_GE(children_checked, 24);
  EXPECT_LE(children_checked, 48);
}

}  // namespace
}  // namespace dualeye
