// The exact test fitness (dualeye::analytic_fitness): f = 1 - min(L1 distance to the target, 16383) / 8192.
// The scaling is a multiplication by 2^-13 and every value is a multiple of it in [-1, 1], so the float
// result is exact on any device and equal to the CPU twin's.
#version 450

layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Genes { uint genes[]; };
layout(std430, binding = 1) writeonly buffer Fitness { float fitness[]; };
layout(push_constant) uniform AnalyticPush {
  uint first;
  uint count;
  uint target[3];
} pc;

void main() {
  uint k = gl_GlobalInvocationID.x;
  if (k >= pc.count) return;
  uint i = pc.first + k;
  int distance = 0;
  for (uint f = 0u; f < 6u; ++f) {
    uint shift = (f & 1u) * 16u;
    int mine = int((genes[3u * i + (f >> 1)] >> shift) & 0xffffu), goal = int((pc.target[f >> 1] >> shift) & 0xffffu);
    distance += abs(mine - goal);
  }
  precise float scaled = float(min(distance, 16383)) * (1.0 / 8192.0);
  fitness[i] = 1.0 - scaled;
}
