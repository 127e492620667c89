#include "host/perf/headline.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "engine/fitness/agreement.hpp"
#include "engine/fitness/simd/simd_backend.hpp"
#include "engine/tracker/fallback_backend.hpp"
#include "engine/tracker/make_backend.hpp"
#include "engine/vulkan/vulkan_backend.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye::perf {
namespace {

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    const auto colon = line.find(':');
    if (line.rfind("model name", 0) == 0 && colon != std::string::npos) return line.substr(colon + 2);
  }
  return "unknown CPU";
}

std::string machine_description() {
  const BenchFrame& f = bench_frame();
  std::string text = cpu_model() + ", " + std::to_string(std::thread::hardware_concurrency()) +
                     " hardware threads, simd target " +
                     SimdBackend(f.scene.rig, f.scene.marker, FitnessParams{}, 1).target() + ", Vulkan: ";
  try {
    std::string devices;
    for (const VulkanDeviceInfo& d : list_vulkan_devices())
      devices += (devices.empty() ? "" : "; ") + std::to_string(d.index) + " " + d.name;
    text += devices.empty() ? "no devices" : devices;
  } catch (const VulkanUnavailable& e) {
    text += e.what();
  }
  return text;
}

// The backend that really computes (FallbackBackend forwards to its primary or its fallback).
std::string active_name(const FitnessBackend& backend) {
  const auto* fallback = dynamic_cast<const FallbackBackend*>(&backend);
  return fallback ? fallback->active().name() : backend.name();
}

double evals_per_s(FitnessBackend& backend, const std::vector<Transform>& poses, std::vector<double>& fitness,
                   double min_time_s) {
  using Clock = std::chrono::steady_clock;
  backend.evaluate(poses, fitness);  // warm-up: thread start, pipeline creation, first-touch pages
  long calls = 0;
  const Clock::time_point start = Clock::now();
  double elapsed_s = 0;
  do {
    backend.evaluate(poses, fitness);
    ++calls;
    elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed_s < min_time_s);
  return static_cast<double>(calls) * static_cast<double>(poses.size()) / elapsed_s;
}

}  // namespace

HeadlineReport run_headline(const HeadlineOptions& options, const std::function<void(const HeadlineRow&)>& on_row,
                            const std::function<void(const std::string&)>& notice) {
  const BenchFrame& f = bench_frame();
  HeadlineReport report;
  report.machine = machine_description();
  BackendOptions backend_options{options.device, options.threads, notice};
  const std::unique_ptr<FitnessBackend> reference = make_backend("reference", f.scene.rig, f.scene.marker, {});
  reference->set_frame(f.left, f.right);
  for (const std::string& name : options.backends) {
    const std::unique_ptr<FitnessBackend> backend =
        make_backend(name, f.scene.rig, f.scene.marker, {}, backend_options);
    backend->set_frame(f.left, f.right);
    for (const int population : options.populations) {
      const std::vector<Transform> poses = population_near(f.T_cam_marker_truth, static_cast<std::size_t>(population));
      std::vector<double> fitness(poses.size()), truth(poses.size());
      HeadlineRow row;
      row.requested = name;
      row.population = population;
      row.evals_per_s = evals_per_s(*backend, poses, fitness, options.min_time_s);
      row.backend = active_name(*backend);
      reference->evaluate(poses, truth);
      for (std::size_t i = 0; i < poses.size(); ++i)
        row.max_abs_diff = std::max(row.max_abs_diff, std::abs(fitness[i] - truth[i]));
      row.tolerance = agreement_tolerance(row.backend);
      row.agrees_with_reference = row.max_abs_diff <= row.tolerance;
      if (on_row) on_row(row);
      report.rows.push_back(row);
    }
  }
  return report;
}

}  // namespace dualeye::perf
