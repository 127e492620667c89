// `dualeye bench` through the binary: the table and the JSON the contract names (docs/performance.md), rows
// that really ran and agreed with the reference, and bad options refused with exit 2 naming them.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include <yaml-cpp/yaml.h>  // JSON is YAML, so the JSON file is read back with the parser the config uses

#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::run_dualeye;
using test::ScratchDir;

TEST(CliBench, TableAndJsonForEveryBackendAndPopulation) {
  ScratchDir dir("cli-bench");
  const std::string json = dir / "bench.json";
  const auto r = run_dualeye("bench --backends reference,simd,vulkan --populations 60,300 --min-time 0.05 --json " +
                             json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("evals/33ms"), std::string::npos) << r.out;

  const YAML::Node root = YAML::LoadFile(json);
  EXPECT_NE(root["machine"].as<std::string>().find("hardware threads"), std::string::npos);
  const YAML::Node results = root["results"];
  ASSERT_EQ(results.size(), 6u) << r.out;
  std::set<std::pair<std::string, int>> seen;
  for (const YAML::Node& row : results) {
    const std::string backend = row["backend"].as<std::string>();
    const int population = row["population"].as<int>();
    seen.insert({backend, population});
    EXPECT_GT(row["evals_per_s"].as<double>(), 1000) << backend << " " << population;
    EXPECT_NEAR(row["evals_per_33ms"].as<double>(), row["evals_per_s"].as<double>() * 0.033, 1.0);
    EXPECT_TRUE(row["agrees_with_reference"].as<bool>()) << backend << " " << population;
    EXPECT_LE(row["max_abs_diff"].as<double>(), row["tolerance"].as<double>());
  }
  // CI has lavapipe, so the vulkan rows ran on Vulkan, not on the simd fall-back.
  const std::set<std::pair<std::string, int>> expected = {{"reference", 60}, {"reference", 300}, {"simd", 60},
                                                          {"simd", 300},      {"vulkan", 60},     {"vulkan", 300}};
  EXPECT_EQ(seen, expected);
}

TEST(CliBench, BadOptionsAreUsageErrors) {
  auto r = run_dualeye("bench --backends reference,cuda");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dualeye: --backends: unknown backend 'cuda'\n");
  r = run_dualeye("bench --populations 60,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dualeye: --populations: 0 is not a population in 1..1048576\n");
}

TEST(CliBench, UnwritableJsonNamesTheFile) {
  const auto r = run_dualeye("bench --backends reference --populations 8 --min-time 0.01 --json /nonexistent/b.json");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "dualeye: /nonexistent/b.json: cannot create\n");
}

}  // namespace
}  // namespace dualeye
