#include "engine/tracker/make_pose_search.hpp"

#include <stdexcept>

#include "engine/ga/island_search.hpp"
#include "engine/tracker/wide_search.hpp"

namespace dualeye {

std::unique_ptr<PoseSearch> make_pose_search(const GeneCodec& codec, const GaParams& params,
                                             const std::vector<Eigen::Vector3d>& pivots_marker_mm,
                                             FitnessBackend& backend, const WideCpuSetup& coarse) {
  if (params.search == "islands") return std::make_unique<IslandSearch>(codec, params, pivots_marker_mm);
  if (params.search == "wide") return std::make_unique<WideSearch>(codec, params, backend, &coarse);
  throw std::invalid_argument("ga.search: must be islands or wide, got '" + params.search + "'");
}

}  // namespace dualeye
