// Tracks the marker through a stereo image sequence with the installed dualeye library, printing one CSV row
// per frame: the marker's position in the left camera frame (mm) and the fitness. The sequence is in the
// layout `dualeye render` writes (left/%04d.png, right/%04d.png, calib.yml, marker.yml).
//
//   track_sequence SEQUENCE_DIR [FRAMES]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include <dualeye/files.hpp>
#include <dualeye/tracker.hpp>
#include <opencv2/imgcodecs.hpp>

namespace {

// OpenCV's image, seen by the tracker without a copy.
dualeye::ImageViewBGR view(const cv::Mat& bgr) {
  return {bgr.data, bgr.cols, bgr.rows, static_cast<std::ptrdiff_t>(bgr.step)};
}

std::string frame_path(const std::string& dir, const char* side, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "/%s/%04d.png", side, frame);
  return dir + name;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SEQUENCE_DIR [FRAMES]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int frames = argc > 2 ? std::atoi(argv[2]) : 1000000;
  try {
    dualeye::TrackerSetup setup = dualeye::load_tracker_setup(dir + "/calib.yml", dir + "/marker.yml");
    std::unique_ptr<dualeye::Tracker> tracker;
    std::printf("frame,x_mm,y_mm,z_mm,fitness\n");
    for (int frame = 0; frame < frames; ++frame) {
      const cv::Mat left = cv::imread(frame_path(dir, "left", frame), cv::IMREAD_COLOR);
      const cv::Mat right = cv::imread(frame_path(dir, "right", frame), cv::IMREAD_COLOR);
      if (left.empty() || right.empty()) break;
      if (!tracker) {  // the calibration may not give the image size: the first frame does
        dualeye::check_image_size(setup.rig, dir + "/calib.yml", left.cols, left.rows);
        tracker = std::make_unique<dualeye::Tracker>(setup.rig, setup.marker, setup.config);
      }
      const dualeye::TrackResult r = tracker->track(view(left), view(right), frame / 30.0);
      const Eigen::Vector3d& t = r.T_cam_marker.translation_mm;
      std::printf("%d,%.3f,%.3f,%.3f,%.4f\n", frame, t.x(), t.y(), t.z(), r.fitness);
    }
  } catch (const dualeye::UsageError& e) {  // a calibration, marker or config file that will not do
    std::fprintf(stderr, "track_sequence: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // the Tracker's: a rig or frames it cannot use, named
    std::fprintf(stderr, "track_sequence: %s\n", e.what());
    return 2;
  }
  return 0;
}
