// An imagery corpus that host/sim does not make: the same kinds of underwater scenes (pool, glossy, dim, turbid,
// defocus) written as POV-Ray scene text and rendered by Debian's `povray` 3.7, with a camera and a marker of their
// own, so that what was tuned on the simulator is measured on another renderer, camera and marker, with truth.
//
// Frames: POV-Ray's world is the left camera's OpenCV frame itself (x right, y down, z forward, mm). POV-Ray
// traces pixel (u, v) of a W x H image along direction + ((u + 0.5) / W - 0.5) right + (0.5 - (v + 0.5) / H) up,
// so right = (W / fx) x_cam, up = -(H / fy) y_cam, direction = z_cam is OpenCV's pinhole with the principal point
// at ((W - 1) / 2, (H - 1) / 2) exactly; tests/test_povray measures it on rendered silhouettes. The right camera is
// placed in that world at T_right_left's inverse. Sensor noise is added after reading the images back.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::sim {

// The corpus' own rig and marker, unlike default_scene()'s: 720x540, f 820/821.5 px, pinhole without distortion
// (POV-Ray has no lens model), principal point at the image centre, 120 mm baseline with 0.3 deg toe-in; three
// 34 mm spheres in another layout than default_marker(), the built-in hue classes.
struct PovSetup {
  StereoRig rig;
  Marker marker;
};
PovSetup povray_setup();

struct PovCondition {
  std::string name, description;
  std::function<Transform(double time_s)> T_cam_marker;  // the truth at each frame time (left camera frame, mm)
  // render's default length, and the frame rate: 5 fps, so that a short sequence spans the sway (15 frames, 3 s)
  // rather than repeating one pose, at the cost of a few mm of motion between frames.
  int frames = 15;
  double fps = 5;
  // Scene text, in the world above (the left camera frame, mm): the light sources, the spheres' finish (their
  // pigment is their hue class's paint), what is seen behind them, and an optional participating medium (the
  // contents of an `interior { }`, filling a box from 100 mm in front of the cameras to 2.5 m).
  std::string lights, finish, background, medium;
  // Focal blur when aperture_mm > 0: the lens' aperture, the samples per pixel (min, max), and the focal plane
  // focus_offset_mm behind the marker's origin (negative: in front), per camera.
  double aperture_mm = 0;
  int blur_samples_min = 0, blur_samples_max = 0;
  double focus_offset_mm = 0;
  // POV-Ray's adaptive anti-aliasing (Sampling_Method 2, no jitter); threshold <= 0 turns it off. POV-Ray
  // ignores it under focal blur, whose samples anti-alias.
  double antialias_threshold = 0.1;
  int antialias_depth = 2;
  std::string file_gamma = "sRGB";  // POV-Ray's File_Gamma: "sRGB" as a camera encodes, or "1.0" (linear)
  double noise_sigma = 2.5;         // Gaussian sensor noise added after reading back, grey levels
};

// pov-pool, pov-glossy, pov-dim, pov-turbid, pov-defocus (docs/povray-corpus.md).
const std::vector<PovCondition>& povray_conditions();
// Throws std::invalid_argument listing the known names when `name` is not one of them.
const PovCondition& find_povray_condition(const std::string& name);
// The tracker config's refine.pixel_encoding for the condition's frames: "srgb" or "linear" (its File_Gamma).
std::string pixel_encoding(const PovCondition& c);

// The SDL text for one camera (0 left, 1 right) of the setup, the marker at T_cam_marker (left camera frame, mm).
std::string povray_scene_text(const PovCondition& c, const PovSetup& s, const Transform& T_cam_marker, int camera);

// Renders both cameras with `povray` (or the executable the environment variable DUALEYE_POVRAY names) in work_dir,
// reads the PNGs back as 8-bit BGR and adds the condition's sensor noise from `seed`. The PNGs stay in work_dir
// as a cache keyed by a hash of the scene text and the render options, each beside its scene text and options,
// which a hit must match in full: a rerun renders nothing and changed text never gets an old image. Throws
// InputError naming povray when it cannot run or fails (with the last line it printed), or work_dir cannot be
// written.
StereoFrame render_povray(const PovCondition& c, const PovSetup& s, const Transform& T_cam_marker, std::uint64_t seed,
                          const std::string& work_dir);

// Frames 0 .. frames-1 of the condition, 1/fps apart, each handed to `sink` in order; frame f's noise comes from
// frame_seed(seed, f), as render_sequence's.
void render_povray_sequence(const PovCondition& c, const PovSetup& s, int frames, std::uint64_t seed,
                            const std::string& work_dir, const std::function<void(const SequenceFrame&)>& sink);

}  // namespace dualeye::sim
