// A pose's uncertainty from the spread of the GA's elites: the genes that survived selection agree to within
// what the images can tell apart, so their scatter is a per-frame measure of how well the pose is pinned down.
#pragma once

#include <span>

#include "dualeye/pose.hpp"
#include "dualeye/tracker.hpp"

namespace dualeye {

// `elites`: T_cam_marker of the elite genes (left camera frame, mm), any order; `best`: the reported pose.
// Position: per-axis standard deviation of the elites' translations about their mean. Rotation: RMS of each
// elite's rotation angle from best's (its spread about the pose reported, not about a mean rotation, which
// has no closed form). Fewer than two elites: zero spread.
PoseUncertainty elite_spread(std::span<const Transform> elites, const Transform& best);

}  // namespace dualeye
