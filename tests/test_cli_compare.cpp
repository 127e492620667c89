// `dualeye compare` end to end on pose files whose errors against the truth are known by construction: the
// acquisition frame, the statistics it prints, --skip, the --require-* exit codes and every bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::expect_failure;
using test::run_dualeye;
using test::ScratchDir;

constexpr int kFrames = 11;
constexpr double kTurnDeg = 0.5;  // every pose's rotation error from frame 2 on

// The truth: the marker 600 mm ahead, turning 1 degree a frame about y.
Eigen::Quaterniond true_rotation(int frame) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(frame * M_PI / 180, Eigen::Vector3d::UnitY()));
}

std::string row(int frame, const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  char text[160];
  std::snprintf(text, sizeof text, "%d,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f\n", frame, t.x(), t.y(), t.z(), q.w(),
                q.x(), q.y(), q.z());
  return text;
}

class CompareCli : public ::testing::Test {
 protected:
  // Frames 0 and 1 are 50 mm off (not acquired); frame f >= 2 is f - 1 mm off along x and turned kTurnDeg about
  // z, so from the acquisition at frame 2 the position errors are 1..9 mm: median 5, max 9.
  void SetUp() override {
    const char* header = "frame,x_mm,y_mm,z_mm,qw,qx,qy,qz\n";
    std::string truth = header, poses = header;
    for (int f = 0; f < kFrames; ++f) {
      const Eigen::Vector3d t(10, -5, 600);
      truth += row(f, t, true_rotation(f));
      const double off_mm = f < 2 ? 50.0 : f - 1.0;
      const Eigen::Quaterniond turn(Eigen::AngleAxisd(kTurnDeg * M_PI / 180, Eigen::Vector3d::UnitZ()));
      poses += row(f, t + Eigen::Vector3d(off_mm, 0, 0), turn * true_rotation(f));
    }
    test::write_text(dir_ / "truth.csv", truth);
    test::write_text(dir_ / "poses.csv", poses);
  }
  std::string command(const std::string& extra = "") const {
    return "compare --truth '" + (dir_ / "truth.csv") + "' --poses '" + (dir_ / "poses.csv") + "'" + extra;
  }
  ScratchDir dir_{"compare-cli"};
};

TEST_F(CompareCli, ReportsTheAcquisitionAndTheErrorsFromIt) {
  const auto r = run_dualeye(command());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames compared: 9 of 11 (from frame 2)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("acquired: frame 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("position error mm: median 5.00"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max 9.00"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("median |dx| 5.00 |dy| 0.00 |dz| 0.00"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rotation error deg: median 0.50"), std::string::npos) << r.out;
}

TEST_F(CompareCli, SkipSetsTheFirstFrame) {
  const auto r = run_dualeye(command(" --skip 0"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames compared: 11 of 11 (from frame 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max 50.00"), std::string::npos) << r.out;
}

TEST_F(CompareCli, RequireMedianExitsOneOnlyWhenTheMedianIsAbove) {
  EXPECT_EQ(run_dualeye(command(" --require-median-mm 5.5 --require-median-deg 0.6")).exit_code, 0);
  const auto mm = run_dualeye(command(" --require-median-mm 4.5"));
  EXPECT_EQ(mm.exit_code, 1);
  EXPECT_NE(mm.out.find("FAILED: median error above the required 4.50 mm"), std::string::npos) << mm.out;
  EXPECT_EQ(run_dualeye(command(" --require-median-deg 0.4")).exit_code, 1);
}

TEST_F(CompareCli, NeverAcquiredComparesEveryFrame) {
  std::string poses = "frame,x_mm,y_mm,z_mm,qw,qx,qy,qz\n";
  for (int f = 0; f < kFrames; ++f) poses += row(f, Eigen::Vector3d(10, -5, 700), true_rotation(f));
  test::write_text(dir_ / "poses.csv", poses);
  const auto r = run_dualeye(command(" --require-median-mm 150"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("acquired: never"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("position error mm: median 100.00"), std::string::npos) << r.out;
}

TEST_F(CompareCli, BadInputsAreExit3NamingTheFileOrFrame) {
  test::write_text(dir_ / "extra.csv", "frame,x_mm,y_mm,z_mm,qw,qx,qy,qz\n99,0,0,600,1,0,0,0\n");
  expect_failure(run_dualeye("compare --truth '" + (dir_ / "truth.csv") + "' --poses '" + (dir_ / "extra.csv") + "'"),
                 3, "frame 99");
  test::write_text(dir_ / "nocol.csv", "frame,x_mm\n0,1\n");
  expect_failure(run_dualeye("compare --truth '" + (dir_ / "truth.csv") + "' --poses '" + (dir_ / "nocol.csv") + "'"),
                 3, "nocol.csv");
  expect_failure(run_dualeye("compare --truth '" + (dir_ / "missing.csv") + "' --poses '" + (dir_ / "poses.csv") + "'"),
                 3, "missing.csv");
  expect_failure(run_dualeye("compare --truth '" + (dir_ / "truth.csv") + "'"), 2, "--poses");
}

}  // namespace
}  // namespace dualeye
