// One camera's frame reduced to what the fitness needs: for each hue class, per-row prefix sums of its pixels,
// so the class pixels of any row span cost two lookups.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dualeye/image.hpp"
#include "dualeye/marker.hpp"

namespace dualeye {

class SegmentedImage {
 public:
  SegmentedImage() = default;
  SegmentedImage(int width, int height, int num_classes);

  // Sizes the tables for a frame, all counts zero. Keeps the memory of the previous frame when it fits: on the
  // VMs we run on, first-touch page faults of fresh tables cost several times the segmentation itself.
  void reshape(int width, int height, int num_classes);

  int width() const { return width_; }
  int height() const { return height_; }
  int num_classes() const { return num_classes_; }

  // prefix_row(k, row)[c] = class-k pixels in columns [0, c) of `row`; width + 1 entries.
  const std::int32_t* prefix_row(int k, int row) const { return &prefix_[index(k, row)]; }
  std::int32_t* prefix_row(int k, int row) { return &prefix_[index(k, row)]; }
  // Class-k pixels of `row` in columns [col_lo, col_hi] (inclusive), clipped to the image; 0 when empty or
  // when the row is outside the image.
  // Inline: the fitness calls it twice per row of every projected disk.
  std::int32_t row_count(int k, int row, int col_lo, int col_hi) const {
    if (row < 0 || row >= height_) return 0;
    col_lo = std::max(col_lo, 0);
    col_hi = std::min(col_hi, width_ - 1);
    if (col_lo > col_hi) return 0;
    const std::int32_t* prefix = prefix_row(k, row);
    return prefix[col_hi + 1] - prefix[col_lo];
  }

  // 0: no class; k + 1: the first class (in Marker::classes order) the pixel belongs to. For display.
  const std::vector<std::uint8_t>& labels() const { return labels_; }
  std::vector<std::uint8_t>& labels() { return labels_; }

 private:
  std::size_t index(int k, int row) const {
    return (static_cast<std::size_t>(k) * height_ + row) * (width_ + 1);
  }
  int width_ = 0, height_ = 0, num_classes_ = 0;
  std::vector<std::int32_t> prefix_;
  std::vector<std::uint8_t> labels_;
};

// A pixel may belong to several classes (overlapping ranges); each class's table counts it.
SegmentedImage segment(const ImageViewBGR& image, const std::vector<HueClass>& classes);
// The same into an existing image, reusing its memory (the per-frame path).
void segment_into(const ImageViewBGR& image, const std::vector<HueClass>& classes, SegmentedImage& out);

}  // namespace dualeye
