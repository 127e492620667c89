// Shared by the fitness kernels: the rig/marker/frame layout, the projection of a sphere through the lens model
// and its disk/ring counts. The maths follows engine/geometry/sphere_projection.cpp, camera_model.cpp and
// engine/fitness/disk_counts.cpp step for step, in float; engine/vulkan/fitness_kernel.cpp writes the layout.
// Every struct holds only 4-byte scalars, so std430 packs it exactly as the C++ mirror.

struct CameraParams {
  float fx, fy, cx, cy;
  float k[14];     // OpenCV's distortion vector, zero-padded
  float tilt[9];   // the tilt projection, row-major
  float max_radius;  // normalised radius past which the lens model is not trusted
};

// Constant per backend, so the compiler folds them: the marker's sphere count, the ring's scale and whether the
// kernel writes the trace (the row signature cost 0.7 of 7.4 us an evaluation on lavapipe as a run-time flag:
// both sides of a branch run there).
layout(constant_id = 0) const int num_spheres = 1;
layout(constant_id = 1) const float ring_scale = 1.5;
layout(constant_id = 2) const bool kTrace = false;
// Lens-model terms some camera of the rig uses (OpenCV's rational k4..k6, thin prism s1..s4, tilt): the others
// are exact no-ops for the rig, and leaving them out saves two divisions per vertex.
layout(constant_id = 3) const bool kRational = true;
layout(constant_id = 4) const bool kThinPrism = true;
layout(constant_id = 5) const bool kTilted = true;
// The frames' sizes and the classes per camera in the tables (the highest class a sphere uses, plus one), constant
// per backend too: they fold into the row loop's index arithmetic (within noise of buffer reads on lavapipe).
layout(constant_id = 6) const int kLeftWidth = 1;
layout(constant_id = 7) const int kLeftHeight = 1;
layout(constant_id = 8) const int kRightWidth = 1;
layout(constant_id = 9) const int kRightHeight = 1;
layout(constant_id = 10) const int kTableClasses = 1;

ivec2 image_size(int cam) { return cam == 0 ? ivec2(kLeftWidth, kLeftHeight) : ivec2(kRightWidth, kRightHeight); }

// A camera's class tables (engine/fitness/class_tables.hpp): the row prefix sums, class after class and row after
// row, width + 1 entries a row; then the column sums, height + 1 rows of width entries a class; then the 2-D sums
// modulo 2^16, height + 1 rows of width + 1 entries a class. The left camera's tables, then the right's.
uint rows_size(ivec2 size) { return uint(kTableClasses * size.y) * uint(size.x + 1); }
uint columns_size(ivec2 size) { return uint(kTableClasses * (size.y + 1)) * uint(size.x); }
uint camera_base(int cam) {
  const ivec2 left = image_size(0);
  return cam == 0 ? 0u : rows_size(left) + columns_size(left) + uint(kTableClasses * (left.y + 1)) * uint(left.x + 1);
}

// The first row-table entry of a camera's class.
uint class_table(int cam, int class_index) {
  const ivec2 size = image_size(cam);
  return camera_base(cam) + uint(class_index * size.y) * uint(size.x + 1);
}
// The first column-table and 2-D-table entries of a camera's class.
uint class_columns(int cam, int class_index) {
  const ivec2 size = image_size(cam);
  return camera_base(cam) + rows_size(size) + uint(class_index * (size.y + 1)) * uint(size.x);
}
uint class_squares(int cam, int class_index) {
  const ivec2 size = image_size(cam);
  return camera_base(cam) + rows_size(size) + columns_size(size) + uint(class_index * (size.y + 1)) * uint(size.x + 1);
}

struct SphereParams {
  float x, y, z, radius;  // centre in the marker frame, mm
  int class_index;
};

layout(std430, binding = 0) readonly buffer Params {
  CameraParams cameras[2];
  float R_right_left[9];  // row-major
  float t_right_left[3];
  SphereParams spheres[];
};

// The class tables as 16-bit texels (a row's count never exceeds the width, which the host keeps below 2^16): half
// the memory of int32 tables. Read from a storage texel buffer where the device has r16ui storage (lavapipe compiles
// imageLoad inline, where it calls a sampling function for each texelFetch), else from a uniform texel buffer (the
// fitness_sampled build, with DUALEYE_SAMPLED_TABLES); a storage buffer would cost lavapipe a loop with a branch
// per lane.
#ifdef DUALEYE_SAMPLED_TABLES
layout(binding = 1) uniform usamplerBuffer tables;
uint prefix_at(uint entry) { return texelFetch(tables, int(entry)).r; }
#else
layout(binding = 1, r16ui) uniform readonly uimageBuffer tables;
uint prefix_at(uint entry) { return imageLoad(tables, int(entry)).r; }
#endif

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
  const float icdist2 = kRational ? 1. / (1 + c.k[5] * r2 + c.k[6] * r4 + c.k[7] * r6) : 1.;
  const vec2 prism = kThinPrism ? vec2(c.k[8] * r2 + c.k[9] * r4, c.k[10] * r2 + c.k[11] * r4) : vec2(0);
  const float xd0 = x * cdist * icdist2 + c.k[2] * a1 + c.k[3] * a2 + prism.x;
  const float yd0 = y * cdist * icdist2 + c.k[2] * a3 + c.k[3] * a1 + prism.y;
  if (!kTilted) return vec2(c.fx * xd0 + c.cx, c.fy * yd0 + c.cy);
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
  // The vertices one by one, no local arrays: lavapipe keeps an indexed array in per-lane scratch memory.
  const vec2 v0 = center + semi_major * major, v1 = center - semi_major * major;
  const vec2 v2 = center + semi_minor * minor, v3 = center - semi_minor * minor;
  if (!all(lessThanEqual(vec4(length(v0), length(v1), length(v2), length(v3)), vec4(cam.max_radius)))) return false;
  const vec2 p0 = distort_to_pixel(cam, v0), p1 = distort_to_pixel(cam, v1);
  const vec2 p2 = distort_to_pixel(cam, v2), p3 = distort_to_pixel(cam, v3);
  const vec2 mid = 0.25 * (p0 + p1 + p2 + p3);
  const float half_major = 0.5 * length(p0 - p1);
  const float half_minor = 0.5 * length(p2 - p3);
  circle = vec3(mid, sqrt(half_major * half_minor));
  return true;
}

// disk_counts.cpp row_span: the columns of a row with (col - cx)^2 + dy2 <= r2, ends settled by the predicate.
// The float sqrt puts each end within a column of the predicate's, so one step either way settles it; written
// without branches, as lavapipe runs both sides of every divergent branch. An empty row is (0, -1).
ivec2 row_span(float cx, float dy2, float r2) {
  const float w = sqrt(max(r2 - dy2, 0.0));
  const int lo = int(ceil(cx - w)), hi = int(floor(cx + w));
#define DUALEYE_INSIDE(col) ((float(col) - cx) * (float(col) - cx) + dy2 <= r2)
  const int first = DUALEYE_INSIDE(lo - 1) ? lo - 1 : (DUALEYE_INSIDE(lo) ? lo : lo + 1);
  const int last = DUALEYE_INSIDE(hi + 1) ? hi + 1 : (DUALEYE_INSIDE(hi) ? hi : hi - 1);
#undef DUALEYE_INSIDE
  return dy2 > r2 ? ivec2(0, -1) : ivec2(first, last);
}

struct Counts {
  int inside_class, ring_class;
  uint area_lo, area_hi;  // the unclipped disk's lattice points, 64-bit (a huge disk overflows 32)
  uint signature;         // disk_counts.hpp bounds_signature of the spans counted
};

// One row of disk_counts.cpp count_disk (+ bounds_signature with kTrace) into c. A span [lo, hi] clipped to a row
// of `width` columns is [a, b) with b == a when empty: its class count is table[b] - table[a] whether empty or
// not, and rows outside the image get width 0, so no lookup is skipped. with_disk: false for a row the disk
// cannot reach, whose disk span is empty. g: cx, cy, r^2, the outer radius^2.
void count_row(ivec2 size, uint class_base, vec4 g, int row, bool with_disk, inout Counts c) {
  const float dy = float(row) - g.y, dy2 = dy * dy;
  const ivec2 disk = with_disk ? row_span(g.x, dy2, g.z) : ivec2(0, -1), outer = row_span(g.x, dy2, g.w);
  uint carry;
  c.area_lo = uaddCarry(c.area_lo, uint(max(0, disk.y - disk.x + 1)), carry);
  c.area_hi += carry;
  const bool in_image = row >= 0 && row < size.y;
  const int width = in_image ? size.x : 0;
  const int a = clamp(disk.x, 0, width), b = clamp(disk.y + 1, a, width);
  const int oa = clamp(outer.x, 0, width), ob = clamp(outer.y + 1, oa, width);
  const uint row_entry = class_base + uint(clamp(row, 0, size.y - 1)) * uint(size.x + 1);
  const int inside = with_disk ? int(prefix_at(row_entry + uint(b))) - int(prefix_at(row_entry + uint(a))) : 0;
  c.inside_class += inside;
  c.ring_class += int(prefix_at(row_entry + uint(ob))) - int(prefix_at(row_entry + uint(oa))) - inside;
  if (kTrace && oa < ob) {
    const bool disk_empty = a == b;
    c.signature = fnv1a(c.signature, row);
    c.signature = fnv1a(c.signature, disk_empty ? 0 : a);
    c.signature = fnv1a(c.signature, disk_empty ? -1 : b - 1);
    c.signature = fnv1a(c.signature, oa);
    c.signature = fnv1a(c.signature, ob - 1);
  }
}

// A line of the parts walk (a row, or a column with x and y swapped): the columns [first, end) where the float
// predicate (col - along)^2 + d2 <= R2 holds, end <= first when none does. One predicate per end where row_span
// takes two: with reach <= kMaxPartsReach and |along| < 2^16 the predicate's threshold on |col - along| lies within
// 0.13 of w (R2 < 2^15: the sum's rounding, 2^-9, and the sqrt's, taken at the tangent, where they weigh most), so
// ceil(along - 0.5 - w) is the first column or the one before it, and floor(along + 0.5 + w) the last or the one
// after: each end is settled by testing that column. A line beyond R2 has w = 0 and fails both tests: empty.
// a: along, along - 0.5, along + 0.5.
ivec2 parts_span(vec3 a, float d2, float R2) {
  const float w = sqrt(max(R2 - d2, 0.0));
  const int lo = int(ceil(a.y - w)), hi = int(floor(a.z + w));
  const float dlo = float(lo) - a.x, dhi = float(hi) - a.x;
  return ivec2(dlo * dlo + d2 <= R2 ? lo : lo + 1, dhi * dhi + d2 <= R2 ? hi + 1 : hi);
}

// The parts are used from this radius up (below it the core rectangle may hold no lattice point) to an outer reach
// of kMaxPartsReach (the core's area stays under 2^16, so its count is exact from the 16-bit 2-D sums), as
// engine/fitness/simd/disk_parts-inl.h.
const float kMinPartsRadius = 2;
const float kMaxPartsReach = 180;

// The class pixels of one disk (squared radius R2, reach its radius) counted in five parts, as the simd backend's
// disk_parts-inl.h: a core rectangle inside the disk (four lookups in the 2-D sums), the caps of rows above and
// below it (row sums, each row's full span) and the lenses of columns left and right of it (column sums, each
// column's span, row_span with x and y swapped, cut to the core's rows). The parts partition the plane, so each
// pixel is decided by one predicate, and the lines taken are about 1.2 radii where the row walk takes 2. The
// caller keeps the disk inside the image. with_area: add the disk's lattice points to area.
int count_parts(ivec2 size, uvec3 bases, float cx, float cy, float R2, float reach, bool with_area, inout int area) {
  // A lattice point within a of the centre on both axes is inside the disk by at least 2.8e-3 reach in R2, far
  // beyond the float predicate's rounding (at 180 px and a centre 2000 px out, 0.05).
  const float a = reach * 0.70710678 - 1e-3;
  const int r0 = int(ceil(cy - a)), r1 = int(floor(cy + a)), c0 = int(ceil(cx - a)), c1 = int(floor(cx + a));
  // A line further than reach (1 + 1e-5) from the centre is empty: fl(d * d) exceeds R2 there by far more than
  // the float rounding of d, d * d and R2 (a few 2^-24 relative).
  const float bound = reach * (1 + 1e-5);
  const int steps = max(max(r0 - int(ceil(cy - bound)), int(floor(cy + bound)) - r1),
                        max(c0 - int(ceil(cx - bound)), int(floor(cx + bound)) - c1));
  const uint row_stride = uint(size.x + 1), column_stride = uint(size.x);
  int inside = 0, lattice = 0;
  const vec3 along_x = vec3(cx, cx - 0.5, cx + 0.5), along_y = vec3(cy, cy - 0.5, cy + 0.5);
  for (int i = 0; i < steps; ++i) {
    // Lines past a part's last are further out, beyond the disk: their spans are empty and their lookups cancel.
    // The four parts' steps differ by at most one (each is bound - a rounded), so such a line stays in the line
    // of slack the caller leaves around the image.
    const int row_a = r0 - 1 - i, row_b = r1 + 1 + i, col_a = c0 - 1 - i, col_b = c1 + 1 + i;
    const float ya = float(row_a) - cy, yb = float(row_b) - cy, xa = float(col_a) - cx, xb = float(col_b) - cx;
    const ivec2 cap_a = parts_span(along_x, ya * ya, R2), cap_b = parts_span(along_x, yb * yb, R2);
    const ivec2 lens_a = parts_span(along_y, xa * xa, R2), lens_b = parts_span(along_y, xb * xb, R2);
    // An empty cap has end <= first.
    const int ea_cap = max(cap_a.y, cap_a.x), eb_cap = max(cap_b.y, cap_b.x);
    const uint cap_a_row = bases.x + uint(row_a) * row_stride, cap_b_row = bases.x + uint(row_b) * row_stride;
    inside += int(prefix_at(cap_a_row + uint(ea_cap))) - int(prefix_at(cap_a_row + uint(cap_a.x)));
    inside += int(prefix_at(cap_b_row + uint(eb_cap))) - int(prefix_at(cap_b_row + uint(cap_b.x)));
    const int la = clamp(lens_a.x, r0, r1 + 1), ea = clamp(lens_a.y, la, r1 + 1);
    const int lb = clamp(lens_b.x, r0, r1 + 1), eb = clamp(lens_b.y, lb, r1 + 1);
    inside += int(prefix_at(bases.y + uint(ea) * column_stride + uint(col_a))) -
              int(prefix_at(bases.y + uint(la) * column_stride + uint(col_a)));
    inside += int(prefix_at(bases.y + uint(eb) * column_stride + uint(col_b))) -
              int(prefix_at(bases.y + uint(lb) * column_stride + uint(col_b)));
    lattice += ea_cap - cap_a.x + eb_cap - cap_b.x + ea - la + eb - lb;
  }
  const uint top = bases.z + uint(r0) * row_stride, bottom = bases.z + uint(r1 + 1) * row_stride;
  const uint core = prefix_at(bottom + uint(c1 + 1)) - prefix_at(top + uint(c1 + 1)) - prefix_at(bottom + uint(c0)) +
                    prefix_at(top + uint(c0));
  if (with_area) area += lattice + (r1 + 1 - r0) * (c1 + 1 - c0);
  return inside + int(core & 0xffffu);
}

// disk_counts.cpp count_disk (+ bounds_signature with kTrace): the rows the ring can touch, or without kTrace the
// disks' parts where they lie inside the image.
Counts count_disk(int cam, int class_index, vec3 circle) {
  Counts c = Counts(0, 0, 0u, 0u, kFnvOffset);
  const float cx = circle.x, cy = circle.y, r = circle.z;
  const float r_outer = max(r, abs(ring_scale) * r);
  if (!(r >= 0) || !(abs(cx) + r_outer < kMaxCoordinatePx) || !(abs(cy) + r_outer < kMaxCoordinatePx)) return c;
  const float r2 = r * r, r_outer2 = (ring_scale * r) * (ring_scale * r);
  const bool has_ring = r_outer2 > r2;
  const float reach = has_ring ? sqrt(r_outer2) : r;
  // Without a ring the outer span is the disk's.
  const vec4 g = vec4(cx, cy, r2, has_ring ? r_outer2 : r2);
  const int first = int(floor(cy - reach)) - 1, last = int(ceil(cy + reach)) + 1;
  const ivec2 size = image_size(cam);
  const uint class_base = class_table(cam, class_index);
  if (kTrace) {  // the signature hashes the rows in order
    for (int row = first; row <= last; ++row) count_row(size, class_base, g, row, true, c);
    return c;
  }
  // Inside the image with a line of slack (as the simd backend's PartsLanes), so no line needs clipping.
  const bool parts = first >= 0 && last < size.y && cx - reach >= 1 && cx + reach + 2 <= size.x &&
                     r >= kMinPartsRadius && reach <= kMaxPartsReach;
  if (parts) {
    const uvec3 bases = uvec3(class_base, class_columns(cam, class_index), class_squares(cam, class_index));
    int area = 0;
    c.inside_class = count_parts(size, bases, cx, cy, r2, r, true, area);
    c.area_lo = uint(area);
    if (has_ring) c.ring_class = count_parts(size, bases, cx, cy, r_outer2, reach, false, area) - c.inside_class;
    return c;
  }
  // Rows further than r + 1 from cy have empty disk spans (dy2 > r2 by far more than float rounding): the
  // ring's rows above and below the disk's are counted without it, a third of the rows at ring_scale 1.5.
  const int disk_first = max(first, int(floor(cy - r)) - 1), disk_last = min(last, int(ceil(cy + r)) + 1);
  for (int row = disk_first; row <= disk_last; ++row) count_row(size, class_base, g, row, true, c);
  const int above = disk_first - first, ring_rows = above + last - disk_last;
  for (int j = 0; j < ring_rows; ++j) {
    count_row(size, class_base, g, j < above ? first + j : disk_last + 1 + j - above, false, c);
  }
  return c;
}

// disk_counts.cpp sphere_score.
float sphere_score(Counts c) {
  const float area = float(c.area_hi) * 4294967296.0 + float(c.area_lo);
  return area == 0 ? 0.0 : float(c.inside_class - c.ring_class) / area;
}
