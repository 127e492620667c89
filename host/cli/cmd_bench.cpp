// `dualeye bench [--json FILE]`: the headline throughput set (host/perf/headline.hpp) as a table, one row as
// each is measured, and optionally as JSON.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "engine/tracker/make_backend.hpp"
#include "engine/model/config_keys.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/option_checks.hpp"
#include "dualeye/errors.hpp"
#include "host/perf/headline.hpp"
#include "host/perf/headline_json.hpp"

namespace dualeye::cli {
namespace {

struct BenchOptions {
  std::string json;
  perf::HeadlineOptions headline;
};

void check(const BenchOptions& o) {
  for (const std::string& name : o.headline.backends) {
    bool known = false;
    for (const std::string& k : backend_names()) known = known || k == name;
    if (!known) throw UsageError("--backends: unknown backend '" + name + "'");
  }
  for (int n : o.headline.populations)
    if (n < 1 || n > config::kMaxPopulation)
      throw UsageError("--populations: " + std::to_string(n) + " is not a population in 1.." +
                       std::to_string(config::kMaxPopulation));
  // Found out now, not after minutes of measuring.
  if (!o.json.empty() && !std::ofstream(o.json)) throw InputError(o.json + ": cannot create");
}

void print_row(const perf::HeadlineRow& r) {
  const std::string backend = r.backend == r.requested ? r.backend : r.requested + "->" + r.backend;
  std::printf("%-16s %10d %14.0f %14.0f %10.1f   %s (max |diff| %.2g)\n", backend.c_str(), r.population,
              r.evals_per_s, r.evals_per_s * perf::kFrameS, r.evals_per_s * perf::kFrameS / perf::kPapersEvalsPerFrame,
              r.agrees_with_reference ? "yes" : "NO", r.max_abs_diff);
  std::fflush(stdout);
}

}  // namespace

Runner add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "fitness throughput per backend and population, checked against the "
                                          "scalar reference (docs/performance.md)");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("--json", o->json, "also write the results as JSON to FILE");
  cmd->add_option("--backends", o->headline.backends, "backends to measure (default: reference simd vulkan)")
      ->delimiter(',');
  cmd->add_option("--populations", o->headline.populations, "population sizes (default: 60 1024 16384 65536)")
      ->delimiter(',');
  cmd->add_option("--min-time", o->headline.min_time_s, "seconds of calls per row (default 0.5)")
      ->check(positive_up_to(600));
  cmd->add_option("--device", o->headline.device, "Vulkan device: index or part of its name");
  cmd->add_option("--threads", o->headline.threads, "simd threads (default: one per hardware thread)")
      ->check(CLI::Range(1, config::kMaxCpuThreads));
  return [o] {
    check(*o);
    std::printf("%-16s %10s %14s %14s %10s   %s\n", "backend", "population", "evals/s", "evals/33ms",
                "x papers", "agrees with reference");
    const perf::HeadlineReport report = perf::run_headline(
        o->headline, print_row, [](const std::string& line) { std::fprintf(stderr, "dualeye: %s\n", line.c_str()); });
    std::printf("machine: %s\nx papers: evaluations per 33 ms frame over the papers' %.0f.\n", report.machine.c_str(),
                perf::kPapersEvalsPerFrame);
    if (!o->json.empty()) perf::write_headline_json(o->json, report);
    for (const perf::HeadlineRow& r : report.rows)
      if (!r.agrees_with_reference) return 1;
    return 0;
  };
}

}  // namespace dualeye::cli
