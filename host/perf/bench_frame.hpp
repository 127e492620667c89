// The frame every throughput number is measured on: the default scene rendered with the marker at 650 mm, both
// images segmented, and populations spread around the truth as a tracking population is. Google Benchmark
// programs (bench/) and `dualeye bench` share it, so their numbers describe the same work.
#pragma once

#include <cstddef>
#include <vector>

#include "dualeye/pose.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scene.hpp"

namespace dualeye::perf {

struct BenchFrame {
  sim::Scene scene;
  Transform T_cam_marker_truth;  // left camera frame, mm
  sim::StereoFrame images;
  SegmentedImage left, right;
};

// Rendered once per process.
const BenchFrame& bench_frame();

// n poses within about 10 mm and 3 degrees (one sigma) of the truth, the first one the truth itself.
std::vector<Transform> population_near(const Transform& T_cam_marker_truth, std::size_t n, unsigned seed = 5);
// n poses anywhere a search or a test can put one: partly or wholly out of the image, behind the camera, too close
// (huge disks) or far (tiny ones), any rotation.
std::vector<Transform> population_anywhere(std::size_t n, unsigned seed);

}  // namespace dualeye::perf
