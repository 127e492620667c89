// Paper 004's experiments in the closed loop, every estimator on the same scenarios and seeds (a plain program,
// like bench_robustness): each scenario is run with each estimator for seeds 1..N and the per-run statistics of
// host/dock/run_stats.hpp are printed as Markdown tables, the per-run one, the pooled one and the regulation error
// over time; --figure also writes one seed's errors over time as a PNG (host/io/plot). docs/led-monocular.md's
// "In the loop" section is its output.
//
//   bench_led_dock [--seeds N] [--config FILE] [--scenarios A,B] [--estimators A,B] [--settle S] [--reach MM]
//                  [--window S] [--threads N] [--figure SCENARIO:SEED:PATH]...
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dualeye/errors.hpp"
#include "engine/stats/quantile.hpp"
#include "host/dock/dock_run.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/dock/run_stats.hpp"
#include "host/io/plot.hpp"

namespace {

using namespace dualeye;

struct Figure {
  std::string scenario, path;
  std::uint64_t seed = 1;
};

struct Options {
  int seeds = 3;
  std::string config;
  std::vector<std::string> scenarios{"led-regulate-0", "led-regulate-0.5", "led-regulate-neg0.5", "led-track",
                                     "bluerov2"};
  std::vector<std::string> estimators{"stereo", "led-paper", "led-pnp"};
  double settle_s = 10;  // the approach from the start is over by then (reach_s in the table says so)
  double reach_mm = 200;
  double window_s = 5;
  int threads = 1;
  std::vector<Figure> figures;
};

struct Run {
  std::string scenario, estimator;
  std::uint64_t seed = 1;
  std::vector<dock::DockFrame> rows;
  dock::RunStats stats;
};

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, by);)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw UsageError(flag + ": needs a value");
    const std::string value = argv[++i];
    if (flag == "--seeds") o.seeds = std::max(1, std::atoi(value.c_str()));
    else if (flag == "--config") o.config = value;
    else if (flag == "--scenarios") o.scenarios = split(value, ',');
    else if (flag == "--estimators") o.estimators = split(value, ',');
    else if (flag == "--settle") o.settle_s = std::atof(value.c_str());
    else if (flag == "--reach") o.reach_mm = std::atof(value.c_str());
    else if (flag == "--window") o.window_s = std::max(0.1, std::atof(value.c_str()));
    else if (flag == "--threads") o.threads = std::max(1, std::atoi(value.c_str()));
    else if (flag == "--figure") {
      const std::vector<std::string> parts = split(value, ':');
      if (parts.size() != 3) throw UsageError("--figure: want SCENARIO:SEED:PATH, got " + value);
      o.figures.push_back({parts[0], parts[2], std::strtoull(parts[1].c_str(), nullptr, 10)});
    } else {
      throw UsageError("unknown option " + flag);
    }
  }
  return o;
}

void run_one(const Options& o, Run& run) {
  dock::DockChoices choices;
  choices.config = o.config;
  choices.estimator = run.estimator;
  choices.seed = run.seed;
  dock::DockRun loop(dock::find_dock_scenario(run.scenario), dock::dock_settings(choices));
  loop.run([&](const dock::DockFrame& row, const dock::WorldFrame&, const dock::PoseSource&) {
    run.rows.push_back(row);
  });
  run.stats = dock::run_stats(run.rows, o.settle_s, o.reach_mm);
}

// Every run on o.threads workers; the first failure is rethrown.
std::vector<Run> run_all(const Options& o) {
  std::vector<Run> runs;
  for (const std::string& s : o.scenarios)
    for (const std::string& e : o.estimators)
      for (int seed = 1; seed <= o.seeds; ++seed) runs.push_back({s, e, static_cast<std::uint64_t>(seed), {}, {}});
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex lock;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      try {
        run_one(o, runs[i]);
        std::fprintf(stderr, "\r%zu/%zu runs", ++done, runs.size());
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!failure) failure = std::current_exception();
        next = runs.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < o.threads; ++w) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  std::fprintf(stderr, "\n");
  if (failure) std::rethrow_exception(failure);
  return runs;
}

std::string number(double value, int decimals = 0) {
  if (!std::isfinite(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string four(const dock::ErrorStats& s, int decimals = 0) {
  return number(s.mean_mm, decimals) + " / " + number(s.median_mm, decimals) + " / " + number(s.rms_mm, decimals) +
         " / " + number(s.max_mm, decimals);
}

void print_header(bool with_seed) {
  std::printf("| scenario | estimator |%s detected | reached (s) | estimate error mean / median / RMS / max (mm) | "
              "yaw error median (deg) | regulation error mean / median / RMS / max (mm) |\n",
              with_seed ? " seed |" : " runs reached |");
  std::printf("|---|---|---|---|---|---|---|---|\n");
}

void print_runs(const std::vector<Run>& runs) {
  print_header(true);
  for (const Run& r : runs) {
    const dock::RunStats& s = r.stats;
    std::printf("| %s | %s | %llu | %s %% | %s | %s | %s | %s |\n", r.scenario.c_str(), r.estimator.c_str(),
                static_cast<unsigned long long>(r.seed), number(100 * s.detected_share).c_str(),
                s.reach_s < 0 ? "never" : number(s.reach_s, 1).c_str(), four(s.estimate, 1).c_str(),
                number(s.estimate_yaw_deg.median_mm, 1).c_str(), four(s.regulation).c_str());
  }
}

// The frames of every seed together, per scenario and estimator (run_stats over them all; its reach_s would be
// the first run's, so the runs' own are counted instead).
void print_pooled(const Options& o, const std::vector<Run>& runs) {
  print_header(false);
  for (const std::string& scenario : o.scenarios)
    for (const std::string& estimator : o.estimators) {
      std::vector<dock::DockFrame> rows;
      std::vector<double> reach;
      int reached = 0, count = 0;
      for (const Run& r : runs) {
        if (r.scenario != scenario || r.estimator != estimator) continue;
        ++count;
        if (r.stats.reach_s >= 0) reach.push_back(r.stats.reach_s);
        if (r.stats.reach_s >= 0 && r.stats.reach_s <= o.settle_s) ++reached;
        rows.insert(rows.end(), r.rows.begin(), r.rows.end());
      }
      const dock::RunStats s = dock::run_stats(rows, o.settle_s, o.reach_mm);
      std::printf("| %s | %s | %d of %d | %s %% | %s | %s | %s | %s |\n", scenario.c_str(), estimator.c_str(), reached,
                  count, number(100 * s.detected_share).c_str(),
                  reach.empty() ? "never" : number(stats::median(reach), 1).c_str(), four(s.estimate, 1).c_str(),
                  number(s.estimate_yaw_deg.median_mm, 1).c_str(), four(s.regulation).c_str());
    }
}

// The regulation error's median over the seeds' frames in each window, per scenario and estimator.
void print_over_time(const Options& o, const std::vector<Run>& runs) {
  for (const std::string& scenario : o.scenarios) {
    double end_s = 0;
    for (const Run& r : runs)
      if (r.scenario == scenario && !r.rows.empty()) end_s = std::max(end_s, r.rows.back().time_s);
    const int windows = static_cast<int>(std::ceil((end_s + 1e-9) / o.window_s));
    std::printf("\n%s: median regulation error (mm) over seeds 1-%d, per %.0f s window (median estimate error)\n\n",
                scenario.c_str(), o.seeds, o.window_s);
    std::printf("| estimator |");
    for (int w = 0; w < windows; ++w) std::printf(" %.0f-%.0f s |", w * o.window_s, (w + 1) * o.window_s);
    std::printf("\n|---|");
    for (int w = 0; w < windows; ++w) std::printf("---|");
    std::printf("\n");
    for (const std::string& estimator : o.estimators) {
      std::vector<std::vector<double>> regulation(windows), estimate(windows);
      for (const Run& r : runs) {
        if (r.scenario != scenario || r.estimator != estimator) continue;
        for (const dock::DockFrame& row : r.rows) {
          const int w = std::min(windows - 1, static_cast<int>(row.time_s / o.window_s));
          regulation[w].push_back(dock::regulation_error_mm(row));
          if (row.detected) estimate[w].push_back(dock::estimate_error_mm(row));
        }
      }
      std::printf("| %s |", estimator.c_str());
      for (int w = 0; w < windows; ++w)
        std::printf(" %s (%s) |", number(dock::error_stats(regulation[w]).median_mm).c_str(),
                    number(dock::error_stats(estimate[w]).median_mm).c_str());
      std::printf("\n");
    }
  }
}

// One seed's regulation and estimate errors over time, one series per estimator; NaN where a run had ended or
// saw nothing.
void write_figure(const Options& o, const std::vector<Run>& runs, const Figure& f) {
  TimeFigure figure;
  figure.title = f.scenario + " (seed " + std::to_string(f.seed) + "): the BlueROV2 under sta, each estimator";
  PlotPanel regulation{"regulation error |true - setpoint| (mm)", {}, {o.reach_mm}};
  PlotPanel estimate{"estimate error |estimate - truth| (mm)", {}, {}};
  PlotPanel lateral{"marker y in H, true (mm); dashed: the setpoint", {}, {}};
  std::size_t frames = 0;
  for (const Run& r : runs)
    if (r.scenario == f.scenario && r.seed == f.seed) frames = std::max(frames, r.rows.size());
  if (frames == 0) throw UsageError("--figure: no run of " + f.scenario + " with seed " + std::to_string(f.seed));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double fps = dock::find_dock_scenario(f.scenario).fps;
  for (std::size_t k = 0; k < frames; ++k) figure.time_s.push_back(k / fps);
  for (const Run& r : runs) {
    if (r.scenario != f.scenario || r.seed != f.seed) continue;
    if (lateral.guides.empty()) lateral.guides.push_back(r.rows.back().setpoint.y_mm);
    PlotSeries reg{r.estimator, std::vector<double>(frames, nan)}, est{r.estimator, std::vector<double>(frames, nan)};
    PlotSeries y{r.estimator, std::vector<double>(frames, nan)};
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
      reg.y[k] = dock::regulation_error_mm(r.rows[k]);
      if (r.rows[k].detected) est.y[k] = dock::estimate_error_mm(r.rows[k]);
      y.y[k] = r.rows[k].truth.y_mm;
    }
    regulation.series.push_back(reg);
    estimate.series.push_back(est);
    lateral.series.push_back(y);
  }
  figure.panels = {regulation, estimate, lateral};
  write_figure_png(figure, f.path);
  std::fprintf(stderr, "wrote %s\n", f.path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const std::vector<Run> runs = run_all(o);
    std::printf("Seeds 1-%d; after settling: t >= %.0f s; reached: first time within %.0f mm of the setpoint.\n\n",
                o.seeds, o.settle_s, o.reach_mm);
    print_runs(runs);
    std::printf("\nPooled over the seeds' frames:\n\n");
    print_pooled(o, runs);
    print_over_time(o, runs);
    for (const Figure& f : o.figures) write_figure(o, runs, f);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "bench_led_dock: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_led_dock: %s\n", e.what());
    return 3;
  }
}
