#include "host/sim/led_sequences.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "host/sim/scenarios.hpp"
#include "host/sim/sway.hpp"

namespace dualeye::sim {
namespace {

constexpr double kLightsOffFromS = 6, kLightsOffToS = 8;
constexpr double kPanFromS = 15, kPanTurnS = 1, kPanHoldS = 1.6, kPanDeg = 75;
// The marker's centre this far above the camera's axis on average: toward the surface (its mirror images come into
// view at longer ranges) and clear of the distractors in the lower half of the view.
constexpr double kAboveAxisMm = -300;

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

double camera_pan_deg(double t) {
  const double turn_back = kPanFromS + kPanTurnS + kPanHoldS;
  return kPanDeg * (smoothstep((t - kPanFromS) / kPanTurnS) - smoothstep((t - turn_back) / kPanTurnS));
}

LedCondition condition(std::string name, std::string description, double depth_offset_mm) {
  LedCondition c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.scene = default_led_scene();
  c.view = [depth_offset_mm](double t) { return led_path_view(t, depth_offset_mm); };
  return c;
}

// The surface 800 mm above the camera, the marker 300 mm above the camera's axis on average: its top lights come
// within 260 mm of the surface, and from about 1.9 m on their mirror images are in the view.
void add_surface(LedScene& scene) {
  scene.surface.present = true;
  scene.surface.height_mm = 800;
}

// Five sun shafts; a white lamp (60 mm, 6 m away) and a red light like the marker's own but larger (25 mm, another
// vehicle's, 3.5 m away), both in the lower half of the view where the marker's path never goes: below every
// green light and without a blue partner at a pair's length, so its colour passes and only the geometry rejects it.
void add_distractors(LedScene& scene) {
  scene.sun.count = 5;
  scene.distractors = {
      {"white-lamp", {2200, 1200, 6000}, 60, {1, 1, 1}, 1500},
      {"red-light",
       {-1400, 900, 3500},
       25,
       scene.look.response_bgr[static_cast<int>(led::LedColour::red)],
       scene.look.radiance[static_cast<int>(led::LedColour::red)]},
  };
}

LedCondition pool() {
  return condition("led-pool", "LED marker in clear pool water in daylight, 1-4 m, no surface or other lights", 100);
}

LedCondition surface() {
  LedCondition c = condition("led-surface",
                             "marker near the water surface: its lights' mirror images above it (total reflection, "
                             "rippled)",
                             kAboveAxisMm);
  add_surface(c.scene);
  return c;
}

LedCondition distractors() {
  LedCondition c =
      condition("led-distractors", "sun rays, a white lamp and a red light besides the marker", kAboveAxisMm);
  add_distractors(c.scene);
  return c;
}

LedCondition exposure(std::string name, std::string description, double gain) {
  LedCondition c = condition(std::move(name), std::move(description), kAboveAxisMm);
  add_surface(c.scene);
  add_distractors(c.scene);
  c.scene.sensor.gain = gain;
  return c;
}

std::string known_names() {
  std::string names;
  for (const LedCondition& c : led_conditions()) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

}  // namespace

LedView led_path_view(double time_s, double depth_offset_mm) {
  const Sway path{{0, depth_offset_mm, 2500}, {350, 150, 1500}, {10.3, 7.7, 24}, {30, 4, 3}, {11, 6.1, 5.3}};
  LedView view;
  view.time_s = time_s;
  view.camera_pan_deg = camera_pan_deg(time_s);
  view.T_cam_marker = T_cam_world(view.camera_pan_deg) * path(time_s);
  view.lights_on = time_s < kLightsOffFromS || time_s >= kLightsOffToS;
  return view;
}

const std::vector<LedCondition>& led_conditions() {
  static const std::vector<LedCondition> conditions = {
      pool(), surface(), distractors(),
      exposure("led-low-exposure",
               "surface reflections, sun rays and other lights, exposure 0.5 (a stop down): faint halos", 0.5),
      exposure("led-high-exposure",
               "surface reflections, sun rays and other lights, exposure 2 (a stop up): blooming cores, bright water",
               2.0)};
  return conditions;
}

const LedCondition& find_led_condition(const std::string& name) {
  for (const LedCondition& c : led_conditions())
    if (c.name == name) return c;
  throw std::invalid_argument("unknown LED condition '" + name + "' (known: " + known_names() + ")");
}

LedSequence::LedSequence(const LedCondition& condition, int frames)
    : condition_(condition), frames_(frames > 0 ? frames : condition.frames), renderer_(condition.scene) {}

LedFrame LedSequence::frame(int k) const {
  if (k < 0 || k >= frames_)
    throw std::out_of_range("LED sequence " + condition_.name + ": no frame " + std::to_string(k) + " of " +
                            std::to_string(frames_));
  LedFrame f;
  f.index = k;
  f.view = condition_.view(k / condition_.fps);
  f.truth = led_truth(condition_.scene, f.view);
  return f;
}

std::vector<LedFrame> LedSequence::truth() const {
  std::vector<LedFrame> frames;
  for (int k = 0; k < frames_; ++k) frames.push_back(frame(k));
  return frames;
}

cv::Mat LedSequence::render(int k, std::uint64_t seed) const {
  return renderer_.render(frame(k).view, frame_seed(seed, k));
}

}  // namespace dualeye::sim
