// Search choice by name (`ga.search`). Above the core because the wide search scores on the Vulkan device when
// the backend does (engine/tracker/wide_search.hpp); the core's GAs see only the PoseSearch interface.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dualeye/config.hpp"
#include "dualeye/gene.hpp"
#include "engine/fitness/backend.hpp"
#include "engine/ga/pose_search.hpp"
#include "engine/tracker/wide_search.hpp"

namespace dualeye {

// islands: IslandSearch. wide: WideSearch, on the device when `backend` scores on Vulkan; the backend must
// outlive the search; `coarse` is what wide's ga.coarse_level scores with (copied). Throws
// std::invalid_argument for an unknown params.search.
std::unique_ptr<PoseSearch> make_pose_search(const GeneCodec& codec, const GaParams& params,
                                             const std::vector<Eigen::Vector3d>& pivots_marker_mm,
                                             FitnessBackend& backend, const WideCpuSetup& coarse);

}  // namespace dualeye
