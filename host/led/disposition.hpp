// Paper 004, section II.I, the geometric disposition check: which candidate lights are the marker's. The paper
// writes its constraints for its own five lights ("Blue at the left of the Red light, Green lights above the
// Red and Blue lights, etc."); here they are derived from the marker file for any marker: for every two
// lights, whether one is to the right of the other (their marker x differ by more than the tolerance) and
// whether one is below the other (y, likewise). The marker frame lies as the image does for a marker facing
// the camera (x right, y down), so an assignment of candidates to lights is the marker when every relation
// between two assigned lights holds in the image with the same sign. A reflection in the water surface is
// mirrored top to bottom: its above/below relations are reversed and it cannot pass.
#pragma once

#include <functional>
#include <vector>

#include "engine/model/led_marker.hpp"
#include "host/led/led_candidate.hpp"

namespace dualeye::led {

// How light b lies from light a, in the marker: +1 right of (below) a, -1 left of (above), 0 no relation.
struct Relation {
  int right = 0, below = 0;
};

// relations[a][b] for every two lights; relations[b][a] is its negation. A relation along one axis needs the
// lights' difference along it beyond tolerance_mm and their line at least min_angle_deg from the other axis:
// the image turns and shears a line between two lights (the marker's roll; perspective, when the marker is yawed
// and off the optical axis, scales its near side up), so two lights nearly level (A and C of the default
// marker, 30 mm apart in y over 200 in x, 8.5 degrees) swap above/below in the image where lights on a steeper
// line keep theirs.
using Relations = std::vector<std::vector<Relation>>;
Relations disposition_relations(const LedMarker& marker, double tolerance_mm, double min_angle_deg);

// candidate_of_led[i]: the index in the candidates of light i, or -1 when the light is not found.
using Assignment = std::vector<int>;

int assigned_lights(const Assignment& assignment);
// The marker's pairs with both lights assigned (indices into marker.pairs).
std::vector<int> identified_pairs(const LedMarker& marker, const Assignment& assignment);

// Whether every relation between two assigned lights holds between their candidates' image positions.
bool consistent(const Relations& relations, const std::vector<LedCandidate>& candidates, const Assignment& a);

// Calls `visit` with every assignment of candidates to lights of their colour (a candidate to one light at
// most) that is consistent, assigns at least min_lights lights and holds at least one of the marker's pairs.
// The search checks each light against those assigned before it, so an inconsistent branch is cut where it
// starts; it stops after max_visits assignments. Returns the number visited.
long for_each_assignment(const LedMarker& marker, const Relations& relations,
                         const std::vector<LedCandidate>& candidates, int min_lights, long max_visits,
                         const std::function<void(const Assignment&)>& visit);

// The paper's choice among the assignments: the most lights, then the one whose identified pairs are scaled most
// alike from the marker to the image (the least coefficient of variation of their px per mm: eq 2's distances
// agree), with at least 3 lights and one pair. A white spot where the halos of three lights overlap (high
// exposure at 3-4 m), a reflection or a distractor standing for a light stretches its pairs against the others.
// Empty (no light assigned) when there is none.
inline constexpr int kMinPaperLights = 3;
Assignment identify(const LedMarker& marker, const Relations& relations, const std::vector<LedCandidate>& candidates,
                    long max_visits);

// The identified candidates' mean image position, px.
cv::Point2d image_centroid(const std::vector<LedCandidate>& candidates, const Assignment& assignment);

}  // namespace dualeye::led
