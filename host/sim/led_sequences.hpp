// Named LED conditions for `dualeye render --led` and the LED pipeline's tests: a scene and a 25 fps sequence of
// views (the marker's path at 1-4 m with yaw up to 30 deg, stretches without the marker), each frame with its
// truth. docs/led-scenes.md describes each condition and what it tests.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "host/sim/led_renderer.hpp"
#include "host/sim/led_scene.hpp"
#include "host/sim/led_truth.hpp"

namespace dualeye::sim {

struct LedCondition {
  std::string name;
  std::string description;  // one line, for `dualeye render --list`
  LedScene scene;
  int frames = 600;  // render's default length: the whole path, 24 s
  double fps = 25;   // the paper's stream
  std::function<LedView(double time_s)> view;
};

// led-pool, led-surface, led-distractors, led-low-exposure, led-high-exposure.
const std::vector<LedCondition>& led_conditions();
// Throws std::invalid_argument listing the known names when `name` is not one of them.
const LedCondition& find_led_condition(const std::string& name);

// The path every condition's marker follows, in the world frame (the camera frame at zero pan), with the marker's
// centre `depth_offset_mm` below the camera's axis on average (negative: above, toward the surface):
// range 2.5 m -> 4 -> 2.5 -> 1 -> 2.5 m over 24 s, lateral +-350 mm, vertical +-150 mm, yaw +-30 deg, pitch +-4,
// roll +-3 (slow sinusoids, host/sim/sway.hpp); its lights off from 6 s to 8 s; the camera panned 75 deg away (the
// marker out of view) from 15 s to 18.6 s, turning for 1 s each way.
LedView led_path_view(double time_s, double depth_offset_mm);

struct LedFrame {
  int index = 0;
  LedView view;  // view.time_s is the frame's time
  LedTruth truth;
};

class LedSequence {
 public:
  // Precomputes the camera's rays (a fraction of a second). `frames`: how many; below 1, the condition's own.
  explicit LedSequence(const LedCondition& condition, int frames = 0);
  int frames() const { return frames_; }
  const LedCondition& condition() const { return condition_; }
  // Frame k's view and truth, k in [0, frames()); throws std::out_of_range otherwise.
  LedFrame frame(int k) const;
  // Every frame's, in order.
  std::vector<LedFrame> truth() const;
  // Frame k rendered; its noise from frame_seed(seed, k) alone, so the same seed gives the same frame whichever
  // frames are rendered around it.
  cv::Mat render(int k, std::uint64_t seed) const;

 private:
  LedCondition condition_;
  int frames_;
  LedRenderer renderer_;
};

}  // namespace dualeye::sim
