// Genes first .. first+count-1 decoded to poses for the fitness kernel (engine/vulkan/fitness_kernel.hpp:
// quaternion x y z w, then translation in mm, 7 floats), in float, as GeneCodec::decode does in double.
#version 450

layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Genes { uint genes[]; };
layout(std430, binding = 1) writeonly buffer Poses { float poses[]; };
layout(push_constant) uniform DecodePush {
  uint first;
  uint count;
  float steps;  // 2^bits - 1
  float e_max;
  float lo[3];  // x, y, z box, mm
  float hi[3];
} pc;

void main() {
  uint k = gl_GlobalInvocationID.x;
  if (k >= pc.count) return;
  uint i = pc.first + k;
  float u[6];
  for (uint f = 0u; f < 6u; ++f) u[f] = float((genes[3u * i + (f >> 1)] >> ((f & 1u) * 16u)) & 0xffffu) / pc.steps;
  vec3 eps = vec3(-pc.e_max) + 2.0 * pc.e_max * vec3(u[3], u[4], u[5]);
  vec4 q = normalize(vec4(eps, sqrt(max(0.0, 1.0 - dot(eps, eps)))));
  for (uint c = 0u; c < 4u; ++c) poses[7u * k + c] = q[c];
  for (uint c = 0u; c < 3u; ++c) poses[7u * k + 4u + c] = pc.lo[c] + (pc.hi[c] - pc.lo[c]) * u[c];
}
