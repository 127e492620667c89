#include "engine/ga/island_search.hpp"

#include <stdexcept>
#include <string>

namespace dualeye {
namespace {

// Two best genes this close sit on the same peak of the fitness.
constexpr double kSamePeakMm = 10.0;
constexpr double kSamePeakRad = 5.0 * 3.14159265358979323846 / 180.0;

GaParams island_params(GaParams params, int i, int count) {
  // Distinct, repeatable random streams per island; `auto` shares the frame budget among them.
  params.seed = params.seed + 7919u * static_cast<unsigned>(i);
  params.frame_budget_ms /= count;
  return params;
}

}  // namespace

IslandSearch::IslandSearch(const GeneCodec& codec, const GaParams& params,
                           const std::vector<Eigen::Vector3d>& pivots_marker_mm)
    : codec_(codec), restart_frames_(params.island_restart_frames),
      leader_restart_frames_(params.leader_restart_frames), leader_generations_(params.leader_generations),
      polish_rounds_(params.polish_rounds) {
  if (params.islands < 1)
    throw std::invalid_argument("ga.islands: must be >= 1, got " + std::to_string(params.islands));
  for (int i = 0; i < params.islands; ++i)
    islands_.emplace_back(codec, island_params(params, i, params.islands), pivots_marker_mm);
  age_.resize(islands_.size());
  seen_.resize(islands_.size());
  reset();
}

void IslandSearch::reset() {
  for (int i = 0; i < island_count(); ++i) restart(i);
  leader_ = 0;
  frames_under_ = 0;
}

void IslandSearch::restart(int i) {
  islands_[i].reset();
  age_[i] = 0;
  seen_[i] = false;
}

void IslandSearch::set_generations(int per_frame, int leader) {
  for (RmGa& island : islands_) island.set_generations_per_frame(per_frame);
  leader_generations_ = leader;
}

EvolveStats IslandSearch::evolve_frame(FitnessBackend& backend, double detect_threshold) {
  // Restarted here rather than at the end of the last frame, whose pose (the leader's best) was still to be read.
  if (island_count() > 1 && leader_restart_frames_ > 0 && frames_under_ >= leader_restart_frames_ && !seen_[leader_]) {
    restart(leader_);
    frames_under_ = 0;
  }
  EvolveStats total;
  for (RmGa& island : islands_) {
    const EvolveStats stats = island.evolve_frame(backend, detect_threshold);
    total.generations = std::max(total.generations, stats.generations);
    total.evaluations += stats.evaluations;
    total.reseeded |= stats.reseeded;
  }
  for (int i = 0; i < island_count(); ++i)
    if (islands_[i].best_fitness() > islands_[leader_].best_fitness()) leader_ = i;
  // The leader's pose is the output: polishing it buys more accuracy than the same evaluations spent exploring.
  total.evaluations += islands_[leader_].refine(backend, leader_generations_);
  total.evaluations += islands_[leader_].polish(backend, polish_rounds_);
  total.generations += leader_generations_;
  frames_under_ = islands_[leader_].best_fitness() < detect_threshold ? frames_under_ + 1 : 0;
  if (frames_under_ == 0) seen_[leader_] = true;
  restart_explorers();
  return total;
}

bool IslandSearch::on_leaders_peak(int i) const {
  const Transform a = codec_.decode(islands_[i].best()), b = codec_.decode(best());
  return (a.translation_mm - b.translation_mm).norm() < kSamePeakMm &&
         a.rotation.angularDistance(b.rotation) < kSamePeakRad;
}

void IslandSearch::restart_explorers() {
  for (int i = 0; i < island_count(); ++i) {
    ++age_[i];
    if (i == leader_) continue;
    // A second island on the leader's peak adds nothing; one that trails for long is stuck on a lower peak.
    if (on_leaders_peak(i) || age_[i] > restart_frames_) restart(i);
  }
}

}  // namespace dualeye
