// The pivot move (engine/ga/rmga.hpp says why the GAs need it): the parent's marker turned about a random sphere
// centre by a random rotation, or about the axis through two sphere centres by a random angle in
// [-max_deg, max_deg]; the pivot spheres keep their place in the camera frame. Shared by the islands' children
// and the wide search's CPU-side pivots of its best gene.
#pragma once

#include <random>
#include <span>

#include <Eigen/Core>

#include "dualeye/gene.hpp"

namespace dualeye {

// pivots_marker_mm: the sphere centres in the marker frame, not empty.
Gene pivot_move(const GeneCodec& codec, const Gene& parent, std::span<const Eigen::Vector3d> pivots_marker_mm,
                double max_deg, std::mt19937_64& rng);

}  // namespace dualeye
