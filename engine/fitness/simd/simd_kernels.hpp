// The plain data the Highway kernels read (no Highway types here), and their dispatching entry points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dualeye/pose.hpp"
#include "engine/fitness/backend.hpp"
#include "engine/fitness/fitness_definition.hpp"

namespace dualeye::simd {

struct KernelCamera {
  double k[14] = {};  // CameraModel's zero-padded OpenCV coefficients
  double tilt[9] = {};  // row-major
  double fx = 0, fy = 0, cx = 0, cy = 0, max_valid_radius = 0;
  int width = 0, height = 0;
  // The frame's 16-bit class tables (kernel_tables.hpp), set per frame: the row prefix sums at `table`, the column
  // and the 2-D prefix sums at these offsets from it (0: not written, so no disk is counted in parts).
  const std::uint16_t* table = nullptr;
  std::uint32_t columns_offset = 0, squares_offset = 0;
};

struct KernelSphere {
  double x = 0, y = 0, z = 0, radius_mm = 0;
  int class_index = 0;
};

struct KernelModel {
  KernelCamera cameras[2];
  double right_left_q[4] = {};  // x, y, z, w of T_right_left
  double right_left_t[3] = {};
  std::vector<KernelSphere> spheres;
  double ring_scale = 1.5;
  FitnessDefinition definition;
};

// fitness[i] of poses[i], i < n; traces, when not null, gets (pose * 2 + camera) * spheres + sphere as
// SphereTrace (bounds_signature left 0).
void evaluate_poses(const KernelModel& model, const Transform* poses, std::size_t n, double* fitness,
                    SphereTrace* traces);
// count_disk of one circle on the camera's table, as evaluate_poses counts it (exposed for the span tests).
DiskCounts count_circle(const KernelCamera& camera, int class_index, const Circle& circle, double ring_scale);
// The instruction set evaluate_poses dispatches to.
const char* dispatched_target();
// The instruction sets compiled in that this machine runs, by name, and a switch of evaluate_poses and
// count_circle to one of them (nullptr: back to Highway's choice, the best), so that tests cover the code of
// every target. Not thread-safe: no evaluation may run while it switches.
std::vector<const char*> runnable_targets();
void dispatch_to_for_test(const char* target);

}  // namespace dualeye::simd
