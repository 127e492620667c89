// Pose output (host/io/pose_writer): CSV and JSONL rows carry the contract's columns and parse back to the pose
// that was written.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "host/io/csv_table.hpp"
#include "dualeye/errors.hpp"
#include "host/io/pose_writer.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::error_of;
using test::ScratchDir;

const char* const kHeader =
    "frame,time_s,fitness,detected,x_mm,y_mm,z_mm,qw,qx,qy,qz,hx_mm,hy_mm,hz_mm,yaw_deg,pitch_deg,roll_deg,"
    "generations,evaluations,frame_ms,sigma_x_mm,sigma_y_mm,sigma_z_mm,sigma_deg,filt_x_mm,filt_y_mm,filt_z_mm,"
    "filt_qw,filt_qx,filt_qy,filt_qz,hidden_sphere,rotation_held,gene_x_mm,gene_y_mm,gene_z_mm,gene_qw,gene_qx,gene_qy,"
    "gene_qz,smooth_fitness,gene_smooth_fitness,segment_ms,evolve_ms,refine_ms,adapt_filter_ms";

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);) parts.push_back(part);
  return parts;
}

// A known pose: the marker 500 mm ahead, turned 30 degrees about the optical axis, given with w < 0.
PoseRow sample_row() {
  PoseRow row;
  row.frame = 7;
  row.time_s = 7.0 / 30;
  TrackResult& r = row.result;
  r.T_cam_marker.rotation.coeffs() =
      -Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ())).coeffs();
  r.T_cam_marker.translation_mm = {12.5, -3.25, 500};
  r.T_H_marker = default_T_H_cam() * r.T_cam_marker;
  r.fitness = 0.93125;
  r.detected = true;
  r.generations = 9;
  r.evaluations = 540;
  r.times = {.segment_ms = 1.25, .evolve_ms = 8.5, .refine_ms = 2.125, .adapt_filter_ms = 0.375, .frame_ms = 12.345};
  // The GA's best gene, 0.75 mm nearer than the refined pose and turned 10 degrees about y, given with w < 0.
  r.T_cam_marker_gene.translation_mm = {12.5, -3.25, 499.25};
  r.T_cam_marker_gene.rotation.coeffs() =
      -Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 18, Eigen::Vector3d::UnitY())).coeffs();
  r.smooth_fitness = 0.9375;
  r.gene_smooth_fitness = 0.90625;
  r.uncertainty.sigma_mm = {0.25, 0.5, 1.75};
  r.uncertainty.sigma_deg = 0.125;
  r.T_cam_marker_filtered.translation_mm = {12, -3, 499.5};
  r.T_cam_marker_filtered.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitX()));
  r.hidden_sphere = 2;
  r.rotation_held = true;
  r.hue_classes = {builtin_hue_classes(), builtin_hue_classes()};
  r.hue_classes[1][0].hue_lo_deg = 345.5;
  r.hue_classes[1][0].val_min = 0.0625;
  r.adaptation_reset = false;
  return row;
}

// The row's values, as the expected text of each column.
std::map<std::string, double> expected_values(const PoseRow& row) {
  const TrackResult& r = row.result;
  const Eigen::Quaterniond q = canonical(r.T_cam_marker.rotation);
  return {{"frame", 7},
          {"time_s", row.time_s},
          {"fitness", r.fitness},
          {"detected", 1},
          {"x_mm", 12.5},
          {"y_mm", -3.25},
          {"z_mm", 500},
          {"qw", q.w()},
          {"qx", q.x()},
          {"qy", q.y()},
          {"qz", q.z()},
          {"hx_mm", 500},
          {"hy_mm", 12.5},
          {"hz_mm", -3.25},
          // Turned 30 degrees about the optical axis, which is H's x: relative to facing squarely, a roll of 30.
          {"yaw_deg", 0},
          {"pitch_deg", 0},
          {"roll_deg", 30},
          {"generations", 9},
          {"evaluations", 540},
          {"frame_ms", 12.345},
          {"sigma_x_mm", 0.25},
          {"sigma_y_mm", 0.5},
          {"sigma_z_mm", 1.75},
          {"sigma_deg", 0.125},
          {"filt_x_mm", 12},
          {"filt_y_mm", -3},
          {"filt_z_mm", 499.5},
          {"filt_qw", std::cos(M_PI / 6)},
          {"filt_qx", std::sin(M_PI / 6)},
          {"filt_qy", 0},
          {"filt_qz", 0},
          {"hidden_sphere", 2},
          {"rotation_held", 1},
          {"gene_x_mm", 12.5},
          {"gene_y_mm", -3.25},
          {"gene_z_mm", 499.25},
          {"gene_qw", std::cos(M_PI / 36)},
          {"gene_qx", 0},
          {"gene_qy", std::sin(M_PI / 36)},
          {"gene_qz", 0},
          {"smooth_fitness", 0.9375},
          {"gene_smooth_fitness", 0.90625},
          {"segment_ms", 1.25},
          {"evolve_ms", 8.5},
          {"refine_ms", 2.125},
          {"adapt_filter_ms", 0.375}};
}

void expect_values(const std::map<std::string, double>& got) {
  const auto expected = expected_values(sample_row());
  ASSERT_EQ(got.size(), expected.size());
  for (const auto& [key, value] : expected) {
    ASSERT_TRUE(got.count(key)) << key;
    EXPECT_NEAR(got.at(key), value, 1e-4) << key;
  }
  EXPECT_GT(got.at("qw"), 0) << "canonical quaternion";
}

TEST(PoseWriter, CsvHasTheContractHeaderAndRowsThatParseBack) {
  ScratchDir dir("io-pose");
  const std::string path = dir / "poses.csv";
  PoseWriter writer(path);
  writer.write(sample_row());
  // Read while the writer is still open: each row is flushed at once.
  EXPECT_EQ(split(test::read_text(path), '\n').at(0), kHeader);
  const CsvTable table(path);
  ASSERT_EQ(table.rows(), 1u);
  std::map<std::string, double> got;
  for (const std::string& name : split(kHeader, ',')) got[name] = table.at(0, table.column(name));
  expect_values(got);
}

TEST(PoseWriter, JsonlCarriesTheSameKeys) {
  ScratchDir dir("io-pose");
  const std::string path = dir / "poses.jsonl";
  PoseWriter(path).write(sample_row());
  const std::vector<std::string> lines = split(test::read_text(path), '\n');
  ASSERT_EQ(lines.size(), 1u);
  const std::string& line = lines[0];
  ASSERT_EQ(line.front(), '{');
  ASSERT_EQ(line.back(), '}');
  // The flat keys, then the adaptation state as one nested object (JSONL only).
  const std::string nested = ",\"adaptation\":";
  const auto at = line.find(nested);
  ASSERT_NE(at, std::string::npos);
  const std::string adaptation = line.substr(at + nested.size(), line.size() - 1 - at - nested.size());
  EXPECT_EQ(adaptation.substr(0, 15), "{\"reset\":false,");
  EXPECT_NE(adaptation.find("\"left\":{\"red\":{\"hue_deg\":[340.00,20.00],\"sat_min\":0.3500,\"val_min\":0.1500}"),
            std::string::npos)
      << adaptation;
  EXPECT_NE(adaptation.find("\"right\":{\"red\":{\"hue_deg\":[345.50,20.00],\"sat_min\":0.3500,\"val_min\":0.0625}"),
            std::string::npos)
      << adaptation;
  EXPECT_NE(adaptation.find("\"blue\":{\"hue_deg\":[190.00,260.00]"), std::string::npos) << adaptation;
  std::map<std::string, double> got;
  std::vector<std::string> keys;
  for (const std::string& pair : split(line.substr(1, at - 1), ',')) {
    const auto colon = pair.find(':');
    ASSERT_NE(colon, std::string::npos) << pair;
    const std::string key = pair.substr(0, colon);
    ASSERT_TRUE(key.size() > 2 && key.front() == '"' && key.back() == '"') << key;
    keys.push_back(key.substr(1, key.size() - 2));
    got[keys.back()] = std::stod(pair.substr(colon + 1));
  }
  EXPECT_EQ(keys, split(kHeader, ','));
  expect_values(got);
}

TEST(PoseWriter, BadEndingOrPathIsAnError) {
  ScratchDir dir("io-pose");
  const std::string text = dir / "poses.txt";
  EXPECT_CONTAINS(error_of<UsageError>([&] { PoseWriter writer(text); }), text);
  const std::string nowhere = dir / "no/such/folder/poses.csv";
  EXPECT_EQ(error_of<InputError>([&] { PoseWriter writer(nowhere); }), nowhere + ": cannot create");
}

}  // namespace
}  // namespace dualeye
