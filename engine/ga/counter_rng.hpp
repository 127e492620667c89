// The counter-based RNG of the wide RM-GA (engine/ga/wide_rmga.hpp): every random number is a pure function
// of (seed, frame, generation, gene index, slot), so the CPU twin and the compute shaders draw the same
// numbers in any order and on any number of threads. shaders/counter_rng.glsl is the same code in GLSL; the
// two must stay identical (tests/test_device_evolution.cpp compares whole runs bit for bit).
#pragma once

#include <cstdint>

namespace dualeye::wide {

// lowbias32, Chris Wellons' integer hash (github.com/skeeto/hash-prospector, 2018): a bijection on uint32
// with low avalanche bias: five 32-bit operations, no tables, the same in C++ and GLSL.
constexpr std::uint32_t lowbias32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Two words into one. The golden-ratio offset keeps lowbias32's fixed point at zero from making
// mix(0, 0) == 0, so counters that start at zero still draw well.
constexpr std::uint32_t mix(std::uint32_t a, std::uint32_t b) { return lowbias32(a ^ lowbias32(b + 0x9e3779b9u)); }

constexpr std::uint32_t stream_key(std::uint32_t seed, std::uint32_t frame, std::uint32_t generation) {
  return mix(mix(seed, frame), generation);
}

// mix(key, gene) is the gene's stream; callers drawing many slots for one gene may keep it.
constexpr std::uint32_t gene_stream(std::uint32_t key, std::uint32_t gene) { return mix(key, gene); }
constexpr std::uint32_t draw_from(std::uint32_t stream, std::uint32_t slot) { return mix(stream, slot); }
constexpr std::uint32_t draw(std::uint32_t key, std::uint32_t gene, std::uint32_t slot) {
  return draw_from(gene_stream(key, gene), slot);
}

}  // namespace dualeye::wide
