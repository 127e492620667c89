// The wide RM-GA's counter-based RNG: engine/ga/counter_rng.hpp in GLSL, operation for operation (uint
// arithmetic wraps modulo 2^32 in both). lowbias32: Chris Wellons, github.com/skeeto/hash-prospector.
#ifndef DUALEYE_COUNTER_RNG_GLSL
#define DUALEYE_COUNTER_RNG_GLSL

uint lowbias32(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

uint rng_mix(uint a, uint b) { return lowbias32(a ^ lowbias32(b + 0x9e3779b9u)); }
uint stream_key(uint seed, uint frame, uint generation) { return rng_mix(rng_mix(seed, frame), generation); }
uint gene_stream(uint key, uint gene) { return rng_mix(key, gene); }
uint draw_from(uint stream, uint slot) { return rng_mix(stream, slot); }

#endif
