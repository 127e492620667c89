// A coarse level of the fitness (ga.coarse_level): the frame's class tables at 1/factor of the resolution and
// the rig whose cameras see that image, so any backend scores a pose on it as it would on the full image, with
// circles factor times smaller and so fewer rows (and lookups) per sphere. Cheaper and less exact: for the
// search's early work, the full level for what it keeps (engine/tracker/wide_search.hpp).
//
// Coarse pixel (C, R) covers the fine pixels of columns factor*C .. factor*C + factor - 1 and the same rows; a
// pixel's integer coordinates are its centre (engine/fitness/disk_counts.hpp), so the coarse pixel's centre is
// the fine point (factor*C + (factor - 1)/2, ...), and a fine coordinate x is the coarse (x - (factor - 1)/2) /
// factor. The fine columns and rows past the last whole coarse pixel are left out.
#pragma once

#include "dualeye/camera.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

// fx/factor, fy/factor, cx and cy as above, width and height the whole coarse pixels; the distortion acts on
// normalised coordinates and stays. Throws std::invalid_argument for a factor under 1 or an image smaller than
// one coarse pixel.
CameraIntrinsics coarse_intrinsics(const CameraIntrinsics& fine, int factor);
StereoRig coarse_rig(const StereoRig& fine, int factor);

// A coarse pixel is in class k when at least half of its factor^2 fine pixels are; its label is the first
// class it is in. Read from the fine prefix tables: `factor` lookup pairs per coarse pixel and class.
void downsample_into(const SegmentedImage& fine, int factor, SegmentedImage& coarse);

}  // namespace dualeye
