#include "host/io/pose_writer.hpp"

#include <utility>
#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/errors.hpp"
#include "host/io/json_text.hpp"
#include "host/io/number_format.hpp"

namespace dualeye {
namespace {

// A T_cam_marker as seven columns: <prefix>x_mm, y_mm, z_mm (mm), <prefix>qw, qx, qy, qz (canonical, w >= 0).
void add_pose(std::vector<Field>& out, const std::string& prefix, const Transform& T_cam_marker) {
  const Eigen::Vector3d& t = T_cam_marker.translation_mm;
  const Eigen::Quaterniond q = canonical(T_cam_marker.rotation);
  const std::pair<const char*, std::string> columns[] = {
      {"x_mm", fixed(t.x(), 4)}, {"y_mm", fixed(t.y(), 4)}, {"z_mm", fixed(t.z(), 4)}, {"qw", fixed(q.w(), 6)},
      {"qx", fixed(q.x(), 6)},   {"qy", fixed(q.y(), 6)},   {"qz", fixed(q.z(), 6)}};
  for (const auto& [name, value] : columns) out.push_back({prefix + name, value});
}

// The one list of columns, in the contract's order, then the extensions (docs/interface.md: new columns after the
// contract's); the CSV header and the JSON keys both come from it. docs/config.md says what each one is.
std::vector<Field> fields(const PoseRow& row) {
  const TrackResult& r = row.result;
  const Eigen::Vector3d& h = r.T_H_marker.translation_mm;
  const EulerDeg rpy = marker_attitude_rpy_deg(r.T_H_marker.rotation);
  std::vector<Field> out = {{"frame", std::to_string(row.frame)},
                            {"time_s", fixed(row.time_s, 6)},
                            {"fitness", fixed(r.fitness, 5)},
                            {"detected", r.detected ? "1" : "0"}};
  add_pose(out, "", r.T_cam_marker);
  out.insert(out.end(), {{"hx_mm", fixed(h.x(), 4)},
                         {"hy_mm", fixed(h.y(), 4)},
                         {"hz_mm", fixed(h.z(), 4)},
                         {"yaw_deg", fixed(rpy.yaw_deg, 4)},
                         {"pitch_deg", fixed(rpy.pitch_deg, 4)},
                         {"roll_deg", fixed(rpy.roll_deg, 4)},
                         {"generations", std::to_string(r.generations)},
                         {"evaluations", std::to_string(r.evaluations)},
                         {"frame_ms", fixed(r.times.frame_ms, 3)},
                         {"sigma_x_mm", fixed(r.uncertainty.sigma_mm.x(), 4)},
                         {"sigma_y_mm", fixed(r.uncertainty.sigma_mm.y(), 4)},
                         {"sigma_z_mm", fixed(r.uncertainty.sigma_mm.z(), 4)},
                         {"sigma_deg", fixed(r.uncertainty.sigma_deg, 4)}});
  add_pose(out, "filt_", r.T_cam_marker_filtered);
  out.insert(out.end(), {{"hidden_sphere", std::to_string(r.hidden_sphere)},
                         {"rotation_held", r.rotation_held ? "1" : "0"}});
  add_pose(out, "gene_", r.T_cam_marker_gene);
  out.insert(out.end(), {{"smooth_fitness", fixed(r.smooth_fitness, 5)},
                         {"gene_smooth_fitness", fixed(r.gene_smooth_fitness, 5)},
                         {"segment_ms", fixed(r.times.segment_ms, 3)},
                         {"evolve_ms", fixed(r.times.evolve_ms, 3)},
                         {"refine_ms", fixed(r.times.refine_ms, 3)},
                         {"adapt_filter_ms", fixed(r.times.adapt_filter_ms, 3)}});
  return out;
}

// JSONL only: the lighting adaptation's state, one object per camera keyed by class name. Too wide for CSV
// columns (four numbers per class and camera), and a CSV user who wants it can take the JSONL.
std::string adaptation_json(const TrackResult& r) {
  std::string out = "{\"reset\":" + std::string(r.adaptation_reset ? "true" : "false");
  const char* camera_names[] = {"left", "right"};
  for (int cam = 0; cam < 2; ++cam) {
    out.append(",\"").append(camera_names[cam]).append("\":{");
    const char* separator = "";
    for (const HueClass& c : r.hue_classes[cam])
      out.append(std::exchange(separator, ","))
          .append(json_string(c.name))
          .append(":{\"hue_deg\":[" + fixed(c.hue_lo_deg, 2) + "," + fixed(c.hue_hi_deg, 2) +
                  "],\"sat_min\":" + fixed(c.sat_min, 4) + ",\"val_min\":" + fixed(c.val_min, 4) + "}");
    out += '}';
  }
  return out + '}';
}

}  // namespace

std::string pose_json_open(const PoseRow& row) {
  return json_open(fields(row)).append(",\"adaptation\":").append(adaptation_json(row.result));
}

PoseWriter::PoseWriter(const std::string& path) : rows_(path, fields(PoseRow{})) {}

void PoseWriter::write(const PoseRow& row) {
  rows_.write_line(rows_.jsonl() ? pose_json_open(row) + "}" : csv_line(fields(row)));
}

}  // namespace dualeye
