#include "host/live/pairing.hpp"

#include <cmath>
#include <utility>

namespace dualeye::live {

void Pairing::add(Camera camera, LiveFrame frame) {
  std::optional<LiveFrame>& own = slot(camera);
  if (own) ++overwritten_;
  own = std::move(frame);
  std::optional<LiveFrame>& left = slot(Camera::left);
  std::optional<LiveFrame>& right = slot(Camera::right);
  if (!left || !right) return;
  const double gap = left->time_s - right->time_s;
  if (std::abs(gap) <= tolerance_s_) {
    if (ready_) overwritten_ += 2;
    ready_ = FramePair{std::move(*left), std::move(*right)};
    left.reset();
    right.reset();
  } else {
    ++unpaired_;
    (gap < 0 ? left : right).reset();
  }
}

std::optional<FramePair> Pairing::take() { return std::exchange(ready_, std::nullopt); }

}  // namespace dualeye::live
