#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/segmentation/classify_row.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "engine/segmentation/classify_row.hpp"
#include "engine/segmentation/hsv.hpp"

HWY_BEFORE_NAMESPACE();
namespace dualeye {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Lanes of float; the pixels' bytes and ints ride in vectors of the same lane count.
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using D8 = hn::Rebind<std::uint8_t, DF>;

void ClassifyRow(const std::uint8_t* bgr, int width, const ClassBounds* classes, int num_classes,
                 std::uint8_t* hits, std::uint8_t* labels) {
  const DF df;
  const DI di;
  const D8 d8;
  const int lanes = static_cast<int>(hn::Lanes(df));
  int col = 0;
  for (; col + lanes <= width; col += lanes) {
    hn::Vec<D8> b8, g8, r8;
    hn::LoadInterleaved3(d8, bgr + 3 * col, b8, g8, r8);
    const auto b = hn::PromoteTo(di, b8), g = hn::PromoteTo(di, g8), r = hn::PromoteTo(di, r8);
    // bgr_to_hsv, step by step (its comments say why each step is as it is), then in_class per class.
    const auto v = hn::Max(hn::Max(b, g), r);
    const auto diff = hn::Sub(v, hn::Min(hn::Min(b, g), r));
    const auto r_max = hn::Eq(v, r);
    const auto g_max = hn::AndNot(r_max, hn::Eq(v, g));
    const auto numerator = hn::IfThenElse(r_max, hn::Sub(g, b), hn::IfThenElse(g_max, hn::Sub(b, r), hn::Sub(r, g)));
    const auto offset = hn::IfThenElse(hn::RebindMask(df, r_max), hn::Zero(df),
                                       hn::IfThenElse(hn::RebindMask(df, g_max), hn::Set(df, 120.0f),
                                                      hn::Set(df, 240.0f)));
    const auto one = hn::Set(di, 1);
    auto h = hn::Add(hn::Div(hn::ConvertTo(df, hn::Mul(hn::Set(di, 60), numerator)),
                             hn::ConvertTo(df, hn::Max(diff, one))),
                     offset);
    h = hn::IfThenElse(hn::Lt(h, hn::Zero(df)), hn::Add(h, hn::Set(df, 360.0f)), h);
    const auto s = hn::Div(hn::ConvertTo(df, diff), hn::ConvertTo(df, hn::Max(v, one)));
    const auto val = hn::Div(hn::ConvertTo(df, v), hn::Set(df, 255.0f));

    auto label = hn::Zero(di);
    for (int k = num_classes - 1; k >= 0; --k) {  // backwards, so the first class's label is written last
      const ClassBounds& c = classes[k];
      const auto lo = hn::Set(df, c.hue_lo), hi = hn::Set(df, c.hue_hi);
      const auto above_lo = hn::Ge(h, lo), below_hi = hn::Le(h, hi);
      const auto hue_ok = c.hue_lo <= c.hue_hi ? hn::And(above_lo, below_hi) : hn::Or(above_lo, below_hi);
      const auto hit = hn::And(hn::And(hn::Ge(s, hn::Set(df, c.sat_min)), hn::Ge(val, hn::Set(df, c.val_min))), hue_ok);
      const auto hit_i = hn::RebindMask(di, hit);
      hn::StoreU(hn::DemoteTo(d8, hn::IfThenElseZero(hit_i, one)), d8, hits + static_cast<std::ptrdiff_t>(k) * width + col);
      label = hn::IfThenElse(hit_i, hn::Set(di, k + 1), label);
    }
    hn::StoreU(hn::DemoteTo(d8, label), d8, labels + col);
  }
  for (; col < width; ++col) {  // the row's last few pixels, through the scalar functions themselves
    const Hsv hsv = bgr_to_hsv(bgr[3 * col], bgr[3 * col + 1], bgr[3 * col + 2]);
    std::uint8_t label = 0;
    for (int k = 0; k < num_classes; ++k) {
      const bool hit = in_class(hsv, classes[k]);
      hits[static_cast<std::ptrdiff_t>(k) * width + col] = hit;
      if (hit && label == 0) label = static_cast<std::uint8_t>(k + 1);
    }
    labels[col] = label;
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace dualeye
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace dualeye {
HWY_EXPORT(ClassifyRow);

void classify_row(const std::uint8_t* bgr, int width, const std::vector<ClassBounds>& classes, std::uint8_t* hits,
                  std::uint8_t* labels) {
  HWY_DYNAMIC_DISPATCH(ClassifyRow)(bgr, width, classes.data(), static_cast<int>(classes.size()), hits, labels);
}

}  // namespace dualeye
#endif
