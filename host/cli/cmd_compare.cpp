// `dualeye compare`: accuracy of a pose file against the renderer's truth.csv, frame by frame.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "dualeye/pose.hpp"
#include "engine/stats/quantile.hpp"
#include "host/cli/commands.hpp"
#include "host/io/csv_table.hpp"
#include "dualeye/errors.hpp"

namespace dualeye::cli {
namespace {

using stats::median;
using stats::quantile;

struct CompareOptions {
  std::string truth, poses;
  long skip = -1;
  double require_median_mm = 0, require_median_deg = 0;
};

struct FramePose {
  Eigen::Vector3d t_mm;
  Eigen::Quaterniond q;
};

std::map<long, FramePose> read_poses(const std::string& path) {
  const CsvTable table(path);
  const std::size_t f = table.column("frame"), x = table.column("x_mm"), y = table.column("y_mm"),
                    z = table.column("z_mm"), qw = table.column("qw"), qx = table.column("qx"),
                    qy = table.column("qy"), qz = table.column("qz");
  std::map<long, FramePose> out;
  for (std::size_t r = 0; r < table.rows(); ++r)
    out[std::lround(table.at(r, f))] = {{table.at(r, x), table.at(r, y), table.at(r, z)},
                                        Eigen::Quaterniond(table.at(r, qw), table.at(r, qx), table.at(r, qy),
                                                           table.at(r, qz))
                                            .normalized()};
  return out;
}

int run_compare(const CompareOptions& o) {
  const auto truth = read_poses(o.truth);
  const auto poses = read_poses(o.poses);
  // Within both of the truth, the tracker has found the marker (not a false peak of the fitness).
  constexpr double kAcquiredMm = 10.0, kAcquiredDeg = 5.0;

  long acquired = -1;
  std::vector<long> frames;
  for (const auto& [frame, pose] : poses) {
    const auto it = truth.find(frame);
    if (it == truth.end()) throw InputError(o.poses + ": frame " + std::to_string(frame) + " not in " + o.truth);
    if (acquired < 0 && (pose.t_mm - it->second.t_mm).norm() < kAcquiredMm &&
        rotation_angle_deg(pose.q, it->second.q) < kAcquiredDeg)
      acquired = frame;
    frames.push_back(frame);
  }
  const long first = o.skip >= 0 ? o.skip : std::max(0L, acquired);
  std::vector<double> pos, rot, dx, dy, dz;
  for (long frame : frames) {
    if (frame < first) continue;
    const FramePose& p = poses.at(frame);
    const FramePose& t = truth.at(frame);
    const Eigen::Vector3d d = p.t_mm - t.t_mm;
    pos.push_back(d.norm());
    dx.push_back(std::abs(d.x()));
    dy.push_back(std::abs(d.y()));
    dz.push_back(std::abs(d.z()));
    rot.push_back(rotation_angle_deg(p.q, t.q));
  }
  std::printf("frames compared: %zu of %zu (from frame %ld)\n", pos.size(), frames.size(), first);
  if (acquired >= 0)
    std::printf("acquired: frame %ld (first within %.0f mm and %.0f deg of the truth)\n", acquired, kAcquiredMm,
                kAcquiredDeg);
  else
    std::printf("acquired: never (no frame within %.0f mm and %.0f deg of the truth)\n", kAcquiredMm, kAcquiredDeg);
  std::printf("position error mm: median %.2f  p90 %.2f  max %.2f  (median |dx| %.2f |dy| %.2f |dz| %.2f)\n",
              median(pos), quantile(pos, 0.9), quantile(pos, 1.0), median(dx), median(dy), median(dz));
  std::printf("rotation error deg: median %.2f  p90 %.2f  max %.2f\n", median(rot), quantile(rot, 0.9),
              quantile(rot, 1.0));
  // No frames compared: the NaN medians fail the requirements.
  const bool pos_ok = o.require_median_mm <= 0 || median(pos) <= o.require_median_mm;
  const bool rot_ok = o.require_median_deg <= 0 || median(rot) <= o.require_median_deg;
  if (!pos_ok || !rot_ok) {
    std::printf("FAILED: median error above the required %.2f mm / %.2f deg\n", o.require_median_mm,
                o.require_median_deg);
    return 1;
  }
  return 0;
}

}  // namespace

Runner add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "accuracy of a pose CSV against a truth CSV (from render)");
  cmd->add_option("--truth", o->truth, "truth.csv written by `dualeye render`")->required();
  cmd->add_option("--poses", o->poses, "pose CSV written by `dualeye track`")->required();
  cmd->add_option("--skip", o->skip, "first frame of the statistics (default: the frame the marker was acquired)");
  cmd->add_option("--require-median-mm", o->require_median_mm, "exit 1 when the median position error is above");
  cmd->add_option("--require-median-deg", o->require_median_deg, "exit 1 when the median rotation error is above");
  return [o] { return run_compare(*o); };
}

}  // namespace dualeye::cli
