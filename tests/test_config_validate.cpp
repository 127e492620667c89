// validate(TrackerConfig): the defaults pass, and each out-of-range value is rejected with its key first.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dualeye/config.hpp"
#include "support/expect_error.hpp"

namespace dualeye {
namespace {

using test::error_of;

TEST(Validate, AcceptsTheDefaultsAndRejectsEachRangeByName) {
  const TrackerConfig defaults;  // named: GCC 12 warns on a temporary inside EXPECT_NO_THROW's try block
  EXPECT_NO_THROW(validate(defaults));
  const std::vector<std::pair<std::string, void (*)(TrackerConfig&)>> cases = {
      {"cpu_threads", [](TrackerConfig& c) { c.cpu_threads = -1; }},
      {"ga.mutation_rate", [](TrackerConfig& c) { c.ga.mutation_rate = -0.1; }},
      {"ga.generations_per_frame", [](TrackerConfig& c) { c.ga.generations_per_frame = -1; }},
      {"ga.frame_budget_ms", [](TrackerConfig& c) { c.ga.frame_budget_ms = 0; }},
      {"ga.reseed_fraction", [](TrackerConfig& c) { c.ga.reseed_fraction = 1.5; }},
      {"fitness.detect_threshold", [](TrackerConfig& c) { c.fitness.detect_threshold = 1.1; }},
      {"search.x_mm",
       [](TrackerConfig& c) {
         c.search.x_mm = {5, 5};
       }},
      {"ga.selection_rate", [](TrackerConfig& c) { c.ga.selection_rate = std::nan(""); }},
  };
  for (const auto& [key, spoil] : cases) {
    TrackerConfig config;
    spoil(config);
    const std::string message = error_of<std::invalid_argument>([&] { validate(config); });
    EXPECT_EQ(message.rfind(key + ": ", 0), 0u) << message;
  }
}

}  // namespace
}  // namespace dualeye
