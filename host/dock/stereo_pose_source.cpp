#include "host/dock/stereo_pose_source.hpp"

#include <utility>

#include "dualeye/camera.hpp"
#include "host/dock/control_step.hpp"
#include "host/io/image_view.hpp"
#include "host/io/overlay_drawing.hpp"

namespace dualeye::dock {

StereoPoseSource::StereoPoseSource(Tracker tracker) : tracker_(std::move(tracker)) {}

void StereoPoseSource::estimate(const WorldFrame& world, DockFrame& row) {
  const TrackResult result = tracker_.track(view_of(world.images.left), view_of(world.images.right));
  fill_tracking(row, result, default_T_H_cam().rotation);
}

double StereoPoseSource::detect_threshold() const { return tracker_.config().fitness.detect_threshold; }

cv::Mat StereoPoseSource::overlay(const WorldFrame& world, const DockFrame& row) const {
  return draw_overlay(world.images.left, world.images.right, tracker_,
                      {row.frame, row.time_s, row.T_cam_marker_estimate, row.fitness, row.detected});
}

}  // namespace dualeye::dock
