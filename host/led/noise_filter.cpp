#include "host/led/noise_filter.hpp"

#include <algorithm>
#include <utility>

namespace dualeye::led {

bool NoiseFilter::near_history(const cv::Point2d& p) const {
  const double limit = max_jump_px_ * max_jump_px_;
  for (const auto& frame : history_)
    for (const cv::Point2d& q : frame) {
      const cv::Point2d d = p - q;
      if (d.dot(d) <= limit) return true;
    }
  return false;
}

void NoiseFilter::apply(std::vector<Blob>& blobs) {
  const bool empty = std::all_of(history_.begin(), history_.end(), [](const auto& f) { return f.empty(); });
  std::vector<cv::Point2d> seen = std::move(spare_);
  seen.clear();
  for (const Blob& b : blobs) seen.push_back(b.centre_px);
  if (!empty)
    blobs.erase(std::remove_if(blobs.begin(), blobs.end(), [&](const Blob& b) { return !near_history(b.centre_px); }),
                blobs.end());
  history_.push_back(std::move(seen));
  if (history_.size() > frames_) {
    spare_ = std::move(history_.front());
    history_.pop_front();
  }
}

}  // namespace dualeye::led
