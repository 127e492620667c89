#include "engine/segmentation/segmented_image.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/segmentation/classify_row.hpp"

namespace dualeye {

SegmentedImage::SegmentedImage(int width, int height, int num_classes) { reshape(width, height, num_classes); }

void SegmentedImage::reshape(int width, int height, int num_classes) {
  if (width < 0 || height < 0 || num_classes < 0) {
    throw std::invalid_argument("SegmentedImage: negative width, height or class count");
  }
  // Labels are stored as class + 1 in a byte.
  if (num_classes > 254) throw std::invalid_argument("SegmentedImage: more than 254 hue classes");
  width_ = width;
  height_ = height;
  num_classes_ = num_classes;
  prefix_.assign(static_cast<std::size_t>(num_classes) * height * (width + 1), 0);
  labels_.assign(static_cast<std::size_t>(width) * height, 0);
}

SegmentedImage segment(const ImageViewBGR& image, const std::vector<HueClass>& classes) {
  SegmentedImage out;
  segment_into(image, classes, out);
  return out;
}

void segment_into(const ImageViewBGR& image, const std::vector<HueClass>& classes, SegmentedImage& out) {
  if (image.width_px < 0 || image.height_px < 0 || (image.data == nullptr && image.width_px * image.height_px > 0)) {
    throw std::invalid_argument("segment: invalid image view");
  }
  out.reshape(image.width_px, image.height_px, static_cast<int>(classes.size()));
  const int width = out.width(), num_classes = out.num_classes();
  std::vector<ClassBounds> bounds;
  for (const HueClass& cls : classes) bounds.push_back(bounds_of(cls));
  std::vector<std::uint8_t> hits(static_cast<std::size_t>(num_classes) * width);
  for (int row = 0; row < out.height(); ++row) {
    classify_row(image.pixel(0, row), width, bounds, hits.data(),
                 out.labels().data() + static_cast<std::size_t>(row) * width);
    for (int k = 0; k < num_classes; ++k) {
      std::int32_t* prefix = out.prefix_row(k, row);
      const std::uint8_t* hit = hits.data() + static_cast<std::size_t>(k) * width;
      for (int col = 0; col < width; ++col) prefix[col + 1] = prefix[col] + hit[col];
    }
  }
}

}  // namespace dualeye
