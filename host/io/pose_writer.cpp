#include "host/io/pose_writer.hpp"

#include <utility>
#include <vector>

#include "host/io/errors.hpp"
#include "host/io/json_text.hpp"
#include "host/io/number_format.hpp"

namespace dualeye {
namespace {

struct Field {
  const char* name;
  std::string value;
};

// The one list of columns, in the contract's order, then the extensions (INTERFACE.md: new columns after the
// contract's); the CSV header and the JSON keys both come from it.
std::vector<Field> fields(const PoseRow& row) {
  const TrackResult& r = row.result;
  const Eigen::Vector3d& t = r.T_cam_marker.translation_mm;
  const Eigen::Quaterniond q = canonical(r.T_cam_marker.rotation);
  const Eigen::Vector3d& h = r.T_H_marker.translation_mm;
  const EulerDeg rpy = to_rpy_deg(r.T_H_marker.rotation);
  const Eigen::Vector3d& f = r.T_cam_marker_filtered.translation_mm;
  const Eigen::Quaterniond fq = canonical(r.T_cam_marker_filtered.rotation);
  return {{"frame", std::to_string(row.frame)},
          {"time_s", fixed(row.time_s, 6)},
          {"fitness", fixed(r.fitness, 5)},
          {"detected", r.detected ? "1" : "0"},
          {"x_mm", fixed(t.x(), 4)},
          {"y_mm", fixed(t.y(), 4)},
          {"z_mm", fixed(t.z(), 4)},
          {"qw", fixed(q.w(), 6)},
          {"qx", fixed(q.x(), 6)},
          {"qy", fixed(q.y(), 6)},
          {"qz", fixed(q.z(), 6)},
          {"hx_mm", fixed(h.x(), 4)},
          {"hy_mm", fixed(h.y(), 4)},
          {"hz_mm", fixed(h.z(), 4)},
          {"yaw_deg", fixed(rpy.yaw_deg, 4)},
          {"pitch_deg", fixed(rpy.pitch_deg, 4)},
          {"roll_deg", fixed(rpy.roll_deg, 4)},
          {"generations", std::to_string(r.generations)},
          {"evaluations", std::to_string(r.evaluations)},
          {"frame_ms", fixed(r.frame_ms, 3)},
          {"sigma_x_mm", fixed(r.uncertainty.sigma_mm.x(), 4)},
          {"sigma_y_mm", fixed(r.uncertainty.sigma_mm.y(), 4)},
          {"sigma_z_mm", fixed(r.uncertainty.sigma_mm.z(), 4)},
          {"sigma_deg", fixed(r.uncertainty.sigma_deg, 4)},
          {"filt_x_mm", fixed(f.x(), 4)},
          {"filt_y_mm", fixed(f.y(), 4)},
          {"filt_z_mm", fixed(f.z(), 4)},
          {"filt_qw", fixed(fq.w(), 6)},
          {"filt_qx", fixed(fq.x(), 6)},
          {"filt_qy", fixed(fq.y(), 6)},
          {"filt_qz", fixed(fq.z(), 6)},
          {"hidden_sphere", std::to_string(r.hidden_sphere)},
          {"rotation_held", r.rotation_held ? "1" : "0"}};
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

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

PoseWriter::PoseWriter(const std::string& path) : jsonl_(ends_with(path, ".jsonl")), path_(path) {
  if (!jsonl_ && !ends_with(path, ".csv")) throw UsageError(path + ": pose output must end in .csv or .jsonl");
  out_.open(path);
  if (!out_) throw InputError(path + ": cannot create");
  if (jsonl_) return;
  std::string header;
  const char* separator = "";
  for (const Field& field : fields(PoseRow{})) header.append(std::exchange(separator, ",")).append(field.name);
  out_ << header << std::endl;
}

void PoseWriter::write(const PoseRow& row) {
  std::string line = jsonl_ ? "{" : "";
  const char* separator = "";
  for (const Field& field : fields(row)) {
    line += std::exchange(separator, ",");
    if (jsonl_) line.append("\"").append(field.name).append("\":");
    line += field.value;
  }
  if (jsonl_) line.append(",\"adaptation\":").append(adaptation_json(row.result)).append("}");
  out_ << line << std::endl;  // flushed, so a run cut short leaves whole rows
  if (!out_) throw InputError(path_ + ": cannot write");
}

}  // namespace dualeye
