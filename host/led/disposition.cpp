#include "host/led/disposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dualeye::led {
namespace {

int sign_beyond(double difference, double tolerance) {
  if (difference > tolerance) return 1;
  if (difference < -tolerance) return -1;
  return 0;
}

int sign_of(double difference) { return (difference > 0) - (difference < 0); }

// Light b at candidate cb against light a at candidate ca.
bool holds(const Relation& r, const LedCandidate& ca, const LedCandidate& cb) {
  const cv::Point2d d = cb.blob.centre_px - ca.blob.centre_px;
  return (r.right == 0 || sign_of(d.x) == r.right) && (r.below == 0 || sign_of(d.y) == r.below);
}

class Search {
 public:
  Search(const LedMarker& marker, const Relations& relations, const std::vector<LedCandidate>& candidates,
         int min_lights, long max_visits, const std::function<void(const Assignment&)>& visit)
      : marker_(marker), relations_(relations), candidates_(candidates), min_lights_(min_lights),
        max_visits_(max_visits), visit_(visit), assignment_(marker.leds.size(), -1),
        used_(candidates.size(), false) {}

  long run() {
    descend(0, 0);
    return visits_;
  }

 private:
  void descend(std::size_t led, int assigned) {
    if (visits_ >= max_visits_) return;
    const int left = static_cast<int>(marker_.leds.size() - led);
    if (assigned + left < min_lights_) return;
    if (led == marker_.leds.size()) {
      if (!identified_pairs(marker_, assignment_).empty()) {
        ++visits_;
        visit_(assignment_);
      }
      return;
    }
    for (std::size_t c = 0; c < candidates_.size(); ++c) {
      if (used_[c] || candidates_[c].colour != marker_.leds[led].colour || !fits(led, c)) continue;
      used_[c] = true;
      assignment_[led] = static_cast<int>(c);
      descend(led + 1, assigned + 1);
      assignment_[led] = -1;
      used_[c] = false;
    }
    descend(led + 1, assigned);  // the light not found
  }

  bool fits(std::size_t led, std::size_t candidate) const {
    for (std::size_t other = 0; other < led; ++other) {
      const int c = assignment_[other];
      if (c >= 0 && !holds(relations_[other][led], candidates_[c], candidates_[candidate])) return false;
    }
    return true;
  }

  const LedMarker& marker_;
  const Relations& relations_;
  const std::vector<LedCandidate>& candidates_;
  int min_lights_;
  long max_visits_;
  const std::function<void(const Assignment&)>& visit_;
  Assignment assignment_;
  std::vector<bool> used_;
  long visits_ = 0;
};

// How unequally the identified pairs are scaled from the marker to the image: the coefficient of variation of
// their px per mm. The marker's own lights agree within the cosine of its tilt; a candidate that is not the light
// it stands for (a white spot where three halos overlap, between the lights; a reflection; a distractor) stretches
// or shrinks its pairs against the others.
double scale_spread(const LedMarker& marker, const std::vector<LedCandidate>& candidates,
                    const Assignment& assignment) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const int p : identified_pairs(marker, assignment)) {
    const auto [i, j] = marker.pairs[p];
    const double scale =
        cv::norm(candidates[assignment[i]].blob.centre_px - candidates[assignment[j]].blob.centre_px) /
        marker.pair_length_mm(p);
    sum += scale;
    sum2 += scale * scale;
    ++n;
  }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
}

}  // namespace

Relations disposition_relations(const LedMarker& marker, double tolerance_mm, double min_angle_deg) {
  const double min_slope = std::tan(min_angle_deg * std::numbers::pi / 180);
  // Along one axis, a difference beyond the tolerance and steep enough against the other axis's difference.
  const auto relation = [&](double along, double across) {
    return std::abs(along) >= min_slope * std::abs(across) ? sign_beyond(along, tolerance_mm) : 0;
  };
  const std::size_t n = marker.leds.size();
  Relations relations(n, std::vector<Relation>(n));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const Eigen::Vector3d d = marker.leds[b].position_mm - marker.leds[a].position_mm;
      relations[a][b] = {relation(d.x(), d.y()), relation(d.y(), d.x())};
    }
  return relations;
}

int assigned_lights(const Assignment& assignment) {
  int n = 0;
  for (const int c : assignment) n += c >= 0 ? 1 : 0;
  return n;
}

std::vector<int> identified_pairs(const LedMarker& marker, const Assignment& assignment) {
  std::vector<int> pairs;
  for (std::size_t p = 0; p < marker.pairs.size(); ++p)
    if (assignment[marker.pairs[p].first] >= 0 && assignment[marker.pairs[p].second] >= 0)
      pairs.push_back(static_cast<int>(p));
  return pairs;
}

bool consistent(const Relations& relations, const std::vector<LedCandidate>& candidates, const Assignment& a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      if (a[i] >= 0 && a[j] >= 0 && !holds(relations[i][j], candidates[a[i]], candidates[a[j]])) return false;
  return true;
}

long for_each_assignment(const LedMarker& marker, const Relations& relations,
                         const std::vector<LedCandidate>& candidates, int min_lights, long max_visits,
                         const std::function<void(const Assignment&)>& visit) {
  return Search(marker, relations, candidates, min_lights, max_visits, visit).run();
}

Assignment identify(const LedMarker& marker, const Relations& relations, const std::vector<LedCandidate>& candidates,
                    long max_visits) {
  Assignment best;
  int best_lights = 0;
  double best_spread = std::numeric_limits<double>::infinity();
  for_each_assignment(marker, relations, candidates, kMinPaperLights, max_visits, [&](const Assignment& a) {
    const int lights = assigned_lights(a);
    if (lights < best_lights) return;
    const double s = scale_spread(marker, candidates, a);
    if (lights > best_lights || s < best_spread) {
      best = a;
      best_lights = lights;
      best_spread = s;
    }
  });
  if (best.empty()) best.assign(marker.leds.size(), -1);
  return best;
}

cv::Point2d image_centroid(const std::vector<LedCandidate>& candidates, const Assignment& assignment) {
  cv::Point2d sum(0, 0);
  int n = 0;
  for (const int c : assignment)
    if (c >= 0) {
      sum += candidates[c].blob.centre_px;
      ++n;
    }
  return n > 0 ? sum / n : sum;
}

}  // namespace dualeye::led
