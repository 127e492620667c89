// The key tables of the engine's config structs, in the order docs/config.md lists them. Each is built once and
// lives for the program.
#pragma once

#include <span>

#include "dualeye/config.hpp"
#include "dualeye/control.hpp"
#include "dualeye/docking.hpp"
#include "engine/model/config_key.hpp"

namespace dualeye::config {

std::span<const Key<TrackerConfig>> tracker_keys();  // engine/model/config.cpp
std::span<const Key<ControlParams>> control_keys();  // engine/control/control_params.cpp
std::span<const Key<DockingParams>> docking_keys();  // engine/docking/docking_params.cpp

// Limits no real use comes near, so that an absurd value is refused instead of hanging or exhausting memory.
inline constexpr int kMaxPopulation = 1 << 20;   // genes of one population (islands or wide)
inline constexpr int kMaxGenes = 1 << 20;        // islands x population
inline constexpr int kMaxIslands = 64;
inline constexpr int kMaxGenerations = 10000;    // generations_per_frame
inline constexpr int kMaxExtraRounds = 1000;     // leader_generations, polish_rounds
inline constexpr int kMaxCoarseLevel = 16;     // ga.coarse_level: a 640-pixel row is then 40 coarse pixels
inline constexpr int kMaxRefineIterations = 10000;
inline constexpr int kMaxCpuThreads = 256;
inline constexpr double kMaxFrameBudgetMs = 60000;

}  // namespace dualeye::config
