// Fitness computed into a scratch buffer at 0..count-1 placed at first..first+count-1 of the population's
// (the fitness kernel writes from 0; the children sit at elites..population-1).
#version 450

layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Scratch { float scratch[]; };
layout(std430, binding = 1) writeonly buffer Fitness { float fitness[]; };
layout(push_constant) uniform PlacePush {
  uint first;
  uint count;
} pc;

void main() {
  uint k = gl_GlobalInvocationID.x;
  if (k < pc.count) fitness[pc.first + k] = scratch[k];
}
