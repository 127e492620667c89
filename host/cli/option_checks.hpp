// Checks for numeric options that CLI11's own cannot make: its Range and PositiveNumber compare, and every
// comparison with NaN is false, so `--fps nan` passed them and fell back to a default without a word.
#pragma once

#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/model/shown.hpp"

namespace dualeye::cli {

// A finite number in (0, most]: a rate, a duration or a time that sizes a run.
inline CLI::Validator positive_up_to(double most) {
  return CLI::Validator(
      [most](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value)) return "expected a number, got '" + text + "'";
        if (!(std::isfinite(value) && value > 0 && value <= most))
          return "must be a finite number in (0, " + shown(most) + "], got " + text;
        return {};
      },
      "in (0, " + shown(most) + "]");
}

// Counts that size a run (frames, seeds): at least one, and few enough to finish.
inline constexpr long kMaxFrames = 100'000'000;
// An hour of simulated docking: the run keeps a log row per frame, and the frame counter is an int.
inline constexpr double kMaxDockDurationS = 3600;

}  // namespace dualeye::cli
