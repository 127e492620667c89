// `dualeye render --led`: the LED conditions' sequences (host/sim/led_sequences.hpp) on disk, one folder per
// condition with its frames and their truth.
#pragma once

#include <cstdint>
#include <string>

namespace dualeye::cli {

// `conditions`: LED condition names separated by commas, or "all". Writes OUT/<condition>/frame_%04d.png and
// OUT/<condition>/truth.csv for each; `frames` below 1: each condition's own length. Throws UsageError for an
// unknown or empty name, InputError for a folder or file that cannot be written.
int run_render_led(const std::string& conditions, const std::string& out, int frames, std::uint64_t seed);

}  // namespace dualeye::cli
