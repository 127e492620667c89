#include "host/servo/generation_governor.hpp"

#include <algorithm>
#include <cmath>

namespace dualeye::servo {

GenerationGovernor::GenerationGovernor(int most, int least, double period_s)
    : most_(std::max(most, 1)), least_(std::clamp(least, 1, std::max(most, 1))), period_s_(period_s),
      generations_(most_) {}

int GenerationGovernor::after_frame(double frame_s) {
  if (frame_s > period_s_) {
    ++overruns_;
    calm_ = 0;
    // The frame time is mostly the GA's, which is about proportional to the generations.
    const int scaled = static_cast<int>(std::floor(generations_ * kHeadroom * period_s_ / frame_s));
    generations_ = std::clamp(std::min(scaled, generations_ - 1), least_, most_);
  } else if (frame_s < kCalm * period_s_) {
    if (++calm_ >= kCalmFrames) {
      calm_ = 0;
      generations_ = std::min(generations_ + 1, most_);
    }
  } else {
    calm_ = 0;
  }
  return generations_;
}

}  // namespace dualeye::servo
