// Shared by the fitness kernels: the rig/marker/frame layout, the projection of a sphere through the lens model
// and its disk/ring counts. The maths follows engine/geometry/sphere_projection.cpp, camera_model.cpp and
// engine/fitness/disk_counts.cpp step for step, in float; engine/vulkan/fitness_kernel.cpp writes the layout.
// Every struct holds only 4-byte scalars, so std430 packs it exactly as the C++ mirror.

struct CameraParams {
  float fx, fy, cx, cy;
  float k[14];     // OpenCV's distortion vector, zero-padded
  float tilt[9];   // the tilt projection, row-major
  float max_radius;  // normalised radius past which the lens model is not trusted
  int width, height;
  uint table_offset;  // first 16-bit entry of this camera's prefix tables
};

struct SphereParams {
  float x, y, z, radius;  // centre in the marker frame, mm
  int class_index;
};

layout(std430, binding = 0) readonly buffer Params {
  CameraParams cameras[2];
  float R_right_left[9];  // row-major
  float t_right_left[3];
  float ring_scale;
  int num_spheres;
  int table_classes;  // classes per camera in the tables (the highest class a sphere uses, plus one)
  SphereParams spheres[];
};

// Per camera, class, row: width + 1 prefix counts as 16-bit texels (a count never exceeds the width, which the
// host keeps below 2^16): half the memory of the int32 tables, and a texel fetch, which lavapipe gathers as a
// vector where it would load a storage buffer lane by lane.
layout(binding = 1) uniform usamplerBuffer tables;

uint prefix_at(uint entry) { return texelFetch(tables, int(entry)).r; }

const uint kFnvOffset = 2166136261u;
const uint kFnvPrime = 16777619u;
const float kMaxCoordinatePx = 1e7;

uint fnv1a(uint hash, int value) {
  uint v = uint(value);
  for (int byte = 0; byte < 4; ++byte, v >>= 8) hash = (hash ^ (v & 0xffu)) * kFnvPrime;
  return hash;
}

// camera_model.cpp distort_to_pixel.
vec2 distort_to_pixel(CameraParams c, vec2 xy) {
  const float x = xy.x, y = xy.y;
  const float r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const float a1 = 2 * x * y, a2 = r2 + 2 * x * x, a3 = r2 + 2 * y * y;
  const float cdist = 1 + c.k[0] * r2 + c.k[1] * r4 + c.k[4] * r6;
  const float icdist2 = 1. / (1 + c.k[5] * r2 + c.k[6] * r4 + c.k[7] * r6);
  const float xd0 = x * cdist * icdist2 + c.k[2] * a1 + c.k[3] * a2 + c.k[8] * r2 + c.k[9] * r4;
  const float yd0 = y * cdist * icdist2 + c.k[2] * a3 + c.k[3] * a1 + c.k[10] * r2 + c.k[11] * r4;
  const vec3 tilted = vec3(c.tilt[0] * xd0 + c.tilt[1] * yd0 + c.tilt[2],
                           c.tilt[3] * xd0 + c.tilt[4] * yd0 + c.tilt[5],
                           c.tilt[6] * xd0 + c.tilt[7] * yd0 + c.tilt[8]);
  const float inv_proj = tilted.z != 0 ? 1. / tilted.z : 1;
  return vec2(c.fx * inv_proj * tilted.x + c.cx, c.fy * inv_proj * tilted.y + c.cy);
}

// sphere_projection.cpp project_sphere: the silhouette ellipse's four vertices through the lens model, their
// centroid and the geometric mean of the half spans. False when the reference calls the sphere unseen.
bool project_sphere(CameraParams cam, vec3 C, float r, out vec3 circle) {
  circle = vec3(0);
  const float k = dot(C, C) - r * r;
  const float D = C.z * C.z - r * r;
  if (!(k > 0) || !(C.z > 0) || !(D > 0)) return false;
  const float s = length(C.xy);
  const vec2 center = C.xy * (C.z / D);
  const vec2 major = s > 0 ? C.xy / s : vec2(1, 0);
  const vec2 minor = vec2(-major.y, major.x);
  const float semi_major = r * sqrt(k) / D, semi_minor = r / sqrt(D);
  const vec2 vertices[4] = vec2[4](center + semi_major * major, center - semi_major * major,
                                   center + semi_minor * minor, center - semi_minor * minor);
  vec2 pixels[4];
  for (int i = 0; i < 4; ++i) {
    if (!(length(vertices[i]) <= cam.max_radius)) return false;
    pixels[i] = distort_to_pixel(cam, vertices[i]);
  }
  const vec2 mid = 0.25 * (pixels[0] + pixels[1] + pixels[2] + pixels[3]);
  const float half_major = 0.5 * length(pixels[0] - pixels[1]);
  const float half_minor = 0.5 * length(pixels[2] - pixels[3]);
  circle = vec3(mid, sqrt(half_major * half_minor));
  return true;
}

// disk_counts.cpp row_span: the columns of a row with (col - cx)^2 + dy^2 <= r2, ends settled by the predicate.
ivec2 row_span(float cx, float dy, float r2) {
  const float dy2 = dy * dy;
  if (dy2 > r2) return ivec2(0, -1);
  const float w = sqrt(r2 - dy2);
  ivec2 s = ivec2(int(ceil(cx - w)), int(floor(cx + w)));
#define DUALEYE_INSIDE(col) ((float(col) - cx) * (float(col) - cx) + dy2 <= r2)
  while (DUALEYE_INSIDE(s.x - 1)) --s.x;
  while (s.x <= s.y && !DUALEYE_INSIDE(s.x)) ++s.x;
  while (DUALEYE_INSIDE(s.y + 1)) ++s.y;
  while (s.y >= s.x && !DUALEYE_INSIDE(s.y)) --s.y;
#undef DUALEYE_INSIDE
  return s;
}

struct Counts {
  int inside_class, ring_class;
  uint area_lo, area_hi;  // the unclipped disk's lattice points, 64-bit (a huge disk overflows 32)
  uint signature;         // disk_counts.hpp bounds_signature of the spans counted
};

// Class pixels of a clipped span; 0 when it is empty.
int span_count(uint row_entry, ivec2 clipped) {
  if (clipped.x > clipped.y) return 0;
  return int(prefix_at(row_entry + uint(clipped.y + 1))) - int(prefix_at(row_entry + uint(clipped.x)));
}

// disk_counts.cpp count_disk (+ bounds_signature when `sign`): one pass over the rows the ring can touch.
Counts count_disk(CameraParams cam, int class_index, vec3 circle, bool sign) {
  Counts c = Counts(0, 0, 0u, 0u, kFnvOffset);
  const float cx = circle.x, cy = circle.y, r = circle.z;
  const float r_outer = max(r, abs(ring_scale) * r);
  if (!(r >= 0) || !(abs(cx) + r_outer < kMaxCoordinatePx) || !(abs(cy) + r_outer < kMaxCoordinatePx)) return c;
  const float r2 = r * r, r_outer2 = (ring_scale * r) * (ring_scale * r);
  const bool has_ring = r_outer2 > r2;
  const float reach = has_ring ? sqrt(r_outer2) : r;
  const int first = int(floor(cy - reach)) - 1, last = int(ceil(cy + reach)) + 1;
  const uint class_base = cam.table_offset + uint(class_index * cam.height) * uint(cam.width + 1);
  for (int row = first; row <= last; ++row) {
    const float dy = float(row) - cy;
    const ivec2 disk = row_span(cx, dy, r2);
    uint carry;
    c.area_lo = uaddCarry(c.area_lo, uint(max(0, disk.y - disk.x + 1)), carry);
    c.area_hi += carry;
    if (row < 0 || row >= cam.height) continue;
    const ivec2 outer = has_ring ? row_span(cx, dy, r_outer2) : disk;
    const ivec2 disk_clip = ivec2(max(disk.x, 0), min(disk.y, cam.width - 1));
    const ivec2 outer_clip = ivec2(max(outer.x, 0), min(outer.y, cam.width - 1));
    const uint row_entry = class_base + uint(row) * uint(cam.width + 1);
    const int inside = span_count(row_entry, disk_clip);
    c.inside_class += inside;
    if (outer != disk) c.ring_class += span_count(row_entry, outer_clip) - inside;
    if (sign && outer_clip.x <= outer_clip.y) {
      const bool disk_empty = disk_clip.x > disk_clip.y;
      c.signature = fnv1a(c.signature, row);
      c.signature = fnv1a(c.signature, disk_empty ? 0 : disk_clip.x);
      c.signature = fnv1a(c.signature, disk_empty ? -1 : disk_clip.y);
      c.signature = fnv1a(c.signature, outer_clip.x);
      c.signature = fnv1a(c.signature, outer_clip.y);
    }
  }
  return c;
}

// disk_counts.cpp sphere_score.
float sphere_score(Counts c) {
  const float area = float(c.area_hi) * 4294967296.0 + float(c.area_lo);
  return area == 0 ? 0.0 : float(c.inside_class - c.ring_class) / area;
}
