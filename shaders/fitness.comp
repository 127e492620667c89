#version 450
// Fitness of a population: one invocation per pose projects and counts its circles one after the other and
// averages their scores as ReferenceBackend::evaluate_detail does (over spheres, then over the two cameras).
// Neighbouring invocations so work on the same camera's sphere at the same moment: the same class table, nearby
// rows of it and nearly equal loop lengths. (A subgroup per circle with a lane per row, summed by a subgroup
// reduction, measured twice as slow on lavapipe, and one invocation per circle 4 % slower: docs/performance.md.)
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 64) in;

#include "fitness_common.glsl"

// Per pose: quaternion x y z w, translation x y z (mm), T_cam_marker of the left camera.
layout(std430, binding = 2) readonly buffer Poses { float poses[]; };
layout(std430, binding = 3) writeonly buffer Fitness { float fitness[]; };
// Per (pose, camera, sphere), in the kTrace pipeline: visible, cx, cy, r (float bits), inside_class, ring_class,
// area lo, area hi, bounds signature.
layout(std430, binding = 4) writeonly buffer Trace { uint trace_words[]; };

layout(push_constant) uniform Push {
  uint count;      // poses in the buffers
  uint base_pose;  // first pose of this dispatch (dispatches are split at the group-count limit)
};

const uint kTraceWords = 9;

// A pose as read from Poses, once per invocation (lavapipe loads a buffer at a varying index lane by lane).
struct Pose {
  vec4 q;
  vec3 t;
};

Pose load_pose(uint pose) {
  const uint o = pose * 7u;
  return Pose(vec4(poses[o], poses[o + 1], poses[o + 2], poses[o + 3]), vec3(poses[o + 4], poses[o + 5], poses[o + 6]));
}

vec3 marker_point_in_camera(Pose T, vec3 p) {
  // Hamilton rotation of p by the unit quaternion q: p + 2 w (v x p) + 2 v x (v x p).
  const vec3 uv = cross(T.q.xyz, p);
  return p + 2.0 * (T.q.w * uv + cross(T.q.xyz, uv)) + T.t;
}

vec3 right_from_left(vec3 X) {
  return vec3(R_right_left[0] * X.x + R_right_left[1] * X.y + R_right_left[2] * X.z,
              R_right_left[3] * X.x + R_right_left[4] * X.y + R_right_left[5] * X.z,
              R_right_left[6] * X.x + R_right_left[7] * X.y + R_right_left[8] * X.z) +
         vec3(t_right_left[0], t_right_left[1], t_right_left[2]);
}

// The score of one circle (disk_counts.cpp sphere_score), and its trace with kTrace.
float circle_score(uint pose, Pose T, int cam, int sphere) {
  const SphereParams sp = spheres[sphere];
  vec3 C = marker_point_in_camera(T, vec3(sp.x, sp.y, sp.z));
  if (cam == 1) C = right_from_left(C);
  vec3 circle;
  const bool visible = project_sphere(cameras[cam], C, sp.radius, circle);
  Counts c = Counts(0, 0, 0u, 0u, 0u);
  float score = 0;
  if (visible) {
    c = count_disk(cam, sp.class_index, circle);
    score = sphere_score(c);
  }
  if (kTrace) {
    const uint o = ((pose * 2u + uint(cam)) * uint(num_spheres) + uint(sphere)) * kTraceWords;
    trace_words[o] = visible ? 1u : 0u;
    trace_words[o + 1] = floatBitsToUint(circle.x);
    trace_words[o + 2] = floatBitsToUint(circle.y);
    trace_words[o + 3] = floatBitsToUint(circle.z);
    trace_words[o + 4] = uint(c.inside_class);
    trace_words[o + 5] = uint(c.ring_class);
    trace_words[o + 6] = c.area_lo;
    trace_words[o + 7] = c.area_hi;
    trace_words[o + 8] = c.signature;
  }
  return score;
}

// The mean score of the camera's spheres. Called with a constant camera, so that its parameters are read at a
// constant index: lavapipe loads those once for all lanes, a varying index lane by lane. Built with
// DUALEYE_SPHERES (2, 3 or 4: the marker's sphere count, engine/vulkan/fitness_kernel.cpp picks the build), the
// circles are scored one after the other with no loop around them, which lavapipe runs ≈ 1.3 times as fast
// (docs/performance.md); the loop serves any other count. Either way in the reference's order.
float camera_fitness(uint pose, Pose T, const int cam) {
  float sum = 0;
#ifdef DUALEYE_SPHERES
  sum += circle_score(pose, T, cam, 0);
  sum += circle_score(pose, T, cam, 1);
#if DUALEYE_SPHERES > 2
  sum += circle_score(pose, T, cam, 2);
#endif
#if DUALEYE_SPHERES > 3
  sum += circle_score(pose, T, cam, 3);
#endif
#else
  for (int s = 0; s < num_spheres; ++s) sum += circle_score(pose, T, cam, s);
#endif
  return sum / float(num_spheres);
}

void main() {
  const uint pose = base_pose + gl_GlobalInvocationID.x;
  if (pose >= count) return;
  const Pose T = load_pose(pose);
  fitness[pose] = (camera_fitness(pose, T, 0) + camera_fitness(pose, T, 1)) / 2.0;
}
