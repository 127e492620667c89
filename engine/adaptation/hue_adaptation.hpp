// Lighting adaptation (the docking-under-lighting paper): the hue classes of each camera follow what the spheres
// look like under the present light. The projected best model says where the spheres are; their core pixels give
// the hue spread and the saturation and value floors, the ring around them says how low the saturation floor
// may go before the water counts as marker.
#pragma once

#include <array>
#include <vector>

#include "dualeye/config.hpp"
#include "dualeye/image.hpp"
#include "dualeye/marker.hpp"
#include "engine/geometry/sphere_projection.hpp"

namespace dualeye {

class HueAdaptation {
 public:
  HueAdaptation(const Marker& marker, const AdaptationParams& params, double ring_scale);

  // The classes camera `camera` (0 left, 1 right) segments the next frame with, indexed like Marker::classes.
  const std::vector<HueClass>& classes(int camera) const { return adapted_[camera]; }
  // True when the last update went back to the marker's own classes after a run of lost frames.
  bool reset_last_update() const { return reset_; }

  // After a frame: `images` the frame, `silhouettes` the best pose projected, `fitness` that pose's. Moves the
  // ranges towards the sampled ones when the fitness says the model is on the marker; counts lost frames else.
  // The tracker calls it only when adaptation is enabled.
  void update(const std::array<ImageViewBGR, 2>& images, const MarkerSilhouettes& silhouettes, double fitness,
              double detect_threshold);

 private:
  Marker marker_;
  AdaptationParams params_;
  double ring_scale_;
  std::array<std::vector<HueClass>, 2> adapted_;
  int lost_frames_ = 0;
  bool reset_ = false;
};

}  // namespace dualeye
