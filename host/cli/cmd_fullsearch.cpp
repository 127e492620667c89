// `dualeye fullsearch`: the papers' check of the GA. Track up to frame N so the GA has converged as it would
// while tracking, then score a grid over two pose axes around its best on that frame, with the same backend,
// and report how far the GA's best is from the grid's.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#include "dualeye/tracker.hpp"
#include "host/analysis/grid_search.hpp"
#include "host/analysis/heatmap_figure.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/stereo_inputs.hpp"
#include "dualeye/errors.hpp"
#include "host/io/image_view.hpp"
#include "host/io/number_format.hpp"
#include "host/io/progress.hpp"

namespace dualeye::cli {
namespace {

constexpr long kDefaultFrame = 30;  // the GA has acquired and settled well before this on every rendered scene

struct FullSearchOptions {
  StereoInputOptions in;
  long frame = -1;
  std::string axes = "x,y", out = "fullsearch.png", csv;
  double range_mm = 20, step_mm = 1, range_deg = 10, step_deg = 0.5;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

void require_positive(const char* option, double value, const char* unit) {
  if (!(value > 0) || !std::isfinite(value))
    throw UsageError(std::string(option) + " " + number(value) + ": must be a positive number of " + unit);
}

// Checked before anything is loaded, so a typo costs no tracking.
analysis::GridSpec grid_spec(const FullSearchOptions& o) {
  analysis::GridSpec spec;
  try {
    spec.axes = analysis::parse_axes(o.axes);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--axes '" + o.axes + "': " + e.what());
  }
  require_positive("--range", o.range_mm, "mm");
  require_positive("--step", o.step_mm, "mm");
  require_positive("--range-deg", o.range_deg, "degrees");
  require_positive("--step-deg", o.step_deg, "degrees");
  spec.range_mm = o.range_mm;
  spec.step_mm = o.step_mm;
  spec.range_deg = o.range_deg;
  spec.step_deg = o.step_deg;
  const long n0 = analysis::points_per_axis(spec, 0), n1 = analysis::points_per_axis(spec, 1);
  if (n1 > analysis::kMaxGridPoints / n0)
    throw UsageError("--range " + number(o.range_mm) + " / --step " + number(o.step_mm) + ", --range-deg " +
                     number(o.range_deg) + " / --step-deg " + number(o.step_deg) + ": " + std::to_string(n0) +
                     " x " + std::to_string(n1) + " grid points, more than " +
                     std::to_string(analysis::kMaxGridPoints));
  return spec;
}

// Tracks frames 0..N and returns N: the requested frame, else kDefaultFrame or the last frame if fewer.
long track_to_frame(const FullSearchOptions& o, StereoInputs& in, Tracker& tracker, TrackResult& result) {
  const long count = in.source->frame_count();
  long target = o.frame >= 0 ? o.frame : kDefaultFrame;
  if (o.frame < 0 && count > 0) target = std::min(target, count - 1);
  if (o.frame >= 0 && count >= 0 && o.frame >= count)
    throw InputError("--frame " + std::to_string(o.frame) + ": " + source_name(o.in) + " has " +
                     std::to_string(count) + " frames");
  Progress progress("fullsearch: tracking", target + 1);
  for (long frame = 0;; ++frame) {
    result = tracker.track(view_of(in.left), view_of(in.right));
    progress.update(frame + 1);
    if (frame == target) break;
    if (!in.source->read(in.left, in.right)) {
      if (o.frame >= 0)
        throw InputError("--frame " + std::to_string(o.frame) + ": " + source_name(o.in) + " ends after frame " +
                         std::to_string(frame));
      target = frame;  // a stream of unknown length that was shorter than the default
      break;
    }
  }
  progress.finish(target + 1);
  return target;
}

// "x_mm", "rz_deg": the column and key names of an axis.
std::string key(const analysis::GridResult& grid, int slot) {
  return std::string(analysis::axis_name(grid.spec.axes[slot])) + "_" + analysis::axis_unit(grid.spec.axes[slot]);
}

void write_csv(const analysis::GridResult& grid, const std::string& path) {
  std::ofstream out(path);
  out << key(grid, 0) << ',' << key(grid, 1) << ",fitness\n";
  for (long j = 0; j < grid.n[1]; ++j)
    for (long i = 0; i < grid.n[0]; ++i)
      out << fixed(grid.value(0, i), 3) << ',' << fixed(grid.value(1, j), 3) << ','
          << fixed(grid.fitness[static_cast<std::size_t>(j * grid.n[0] + i)], 6) << '\n';
  out.close();
  if (!out) throw InputError(path + ": cannot write CSV");
}

void print_point(const char* label, const analysis::GridResult& grid, const analysis::GridPoint& p) {
  std::printf("%-9s %s=%.3f %s=%.3f fitness=%.6f\n", label, key(grid, 0).c_str(), p.value[0], key(grid, 1).c_str(),
              p.value[1], p.fitness);
}

int run_fullsearch(const FullSearchOptions& o) {
  const analysis::GridSpec spec = grid_spec(o);
  StereoInputs in = open_stereo_inputs(o.in);
  Tracker tracker = make_tracker(in);
  TrackResult result;
  const long frame = track_to_frame(o, in, tracker, result);

  // Progress counts batches (Progress knows frames and runs, not points); one batch needs no progress line.
  const long points = analysis::points_per_axis(spec, 0) * analysis::points_per_axis(spec, 1);
  const long batches = (points + analysis::kGridBatch - 1) / analysis::kGridBatch;
  std::optional<Progress> progress;
  if (batches > 1) progress.emplace("fullsearch: grid batches", batches, Progress::Unit::runs);
  const auto evaluate = [&](std::span<const Transform> poses, std::span<double> fitness) {
    tracker.evaluate(poses, fitness);
  };
  const auto report = [&](long done, long) {
    if (progress) progress->update((done + analysis::kGridBatch - 1) / analysis::kGridBatch);
  };
  // The papers' check is of the GA: the grid goes through its best gene, which `fitness` scores, not through the
  // refined pose reported after it.
  const Transform& best = result.T_cam_marker_gene;
  const analysis::GridResult grid = analysis::full_search(evaluate, best, spec, report);
  if (progress) progress->finish(batches);

  analysis::FullSearchFigure figure{grid, analysis::on_axes(spec, best, best, result.fitness), {}, frame};
  for (const Transform& gene : tracker.population()) figure.genes.push_back(analysis::on_axes(spec, best, gene, 0));
  analysis::write_full_search_png(figure, o.out);
  if (!o.csv.empty()) write_csv(grid, o.csv);

  print_point("ga_best", grid, figure.ga_best);
  print_point("grid_best", grid, grid.best);
  std::printf("%s frame=%ld backend=%s\n",
              analysis::gap_text(spec, figure.ga_best, grid.best, analysis::GapStyle::key_value).c_str(), frame,
              tracker.backend_name());
  return 0;
}

}  // namespace

Runner add_fullsearch_command(CLI::App& app) {
  auto o = std::make_shared<FullSearchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fullsearch", "check the GA: the fitness on a grid over two axes around its best on frame N, as a heat map");
  add_stereo_input_options(*cmd, o->in);
  cmd->add_option("--frame", o->frame, "frame to search (tracked from 0 up to it; default 30, or the last if fewer)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--axes", o->axes,
                  "two axes of the left camera frame: x, y, z (mm along them), rx, ry, rz (degrees about them)")
      ->capture_default_str();
  cmd->add_option("--range", o->range_mm, "half width of the grid around the GA's best on x, y, z, mm")
      ->capture_default_str();
  cmd->add_option("--step", o->step_mm, "grid step on x, y, z, mm")->capture_default_str();
  cmd->add_option("--range-deg", o->range_deg, "half width on rx, ry, rz, degrees")->capture_default_str();
  cmd->add_option("--step-deg", o->step_deg, "grid step on rx, ry, rz, degrees")->capture_default_str();
  cmd->add_option("--out", o->out, "heat map image (PNG)")->capture_default_str();
  cmd->add_option("--csv", o->csv, "also write the grid: <a>_mm,<b>_mm,fitness per point");
  return [o] { return run_fullsearch(*o); };
}

}  // namespace dualeye::cli
