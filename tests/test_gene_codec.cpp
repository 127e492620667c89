// The gene codec against the contract's mapping: fields linear over the search box, eps = quaternion vector part.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dualeye/gene.hpp"

namespace dualeye {
namespace {

TEST(GeneCodec, GeneRoundTripIsExact) {
  const GeneCodec codec(SearchBox{}, 12);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> field(0, 4095);
  for (int i = 0; i < 2000; ++i) {
    Gene g;
    for (auto& f : g.field) f = static_cast<std::uint16_t>(field(rng));
    EXPECT_EQ(codec.encode(codec.decode(g)), g);
  }
}

TEST(GeneCodec, FieldsMapLinearlyOntoTheBox) {
  const SearchBox box;  // x [-400,400], y [-200,200], z [200,1200], e_max 0.5
  const GeneCodec codec(box, 12);
  Gene lo, hi;
  hi.field.fill(4095);
  const Transform a = codec.decode(lo), b = codec.decode(hi);
  EXPECT_DOUBLE_EQ(a.translation_mm.x(), -400);
  EXPECT_DOUBLE_EQ(b.translation_mm.z(), 1200);
  // eps = (-0.5, -0.5, -0.5): w = sqrt(1 - 0.75) = 0.5, the quaternion is (0.5, -0.5, -0.5, -0.5).
  EXPECT_NEAR(a.rotation.w(), 0.5, 1e-12);
  EXPECT_NEAR(a.rotation.x(), -0.5, 1e-12);
  Gene mid;
  mid.field = {2048, 2048, 2048, 2048, 2048, 2048};
  const Transform m = codec.decode(mid);
  EXPECT_NEAR(m.translation_mm.x(), -400 + 800.0 * 2048 / 4095, 1e-9);
  EXPECT_NEAR(codec.resolution()[2], 1000.0 / 4095, 1e-12);
}

TEST(GeneCodec, PoseRoundTripWithinHalfAStep) {
  const GeneCodec codec(SearchBox{}, 12);
  const auto step = codec.resolution();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    Transform T;
    T.translation_mm = {300 * u(rng), 150 * u(rng), 700 + 400 * u(rng)};
    const Eigen::Vector3d eps(0.45 * u(rng), 0.45 * u(rng), 0.45 * u(rng));
    T.rotation = Eigen::Quaterniond(std::sqrt(1 - eps.squaredNorm()), eps.x(), eps.y(), eps.z());
    const Transform back = codec.decode(codec.encode(T));
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(back.translation_mm[k] - T.translation_mm[k]), step[k] / 2 + 1e-9);
    EXPECT_LE(std::abs(back.rotation.x() - T.rotation.x()), step[3]);
  }
}

TEST(GeneCodec, NegativeWIsTheSameRotation) {
  const GeneCodec codec(SearchBox{}, 12);
  Transform T;
  T.translation_mm = {0, 0, 600};
  T.rotation = Eigen::Quaterniond(-0.9, 0.1, -0.2, 0.3).normalized();
  const Transform back = codec.decode(codec.encode(T));
  EXPECT_LT(back.rotation.angularDistance(T.rotation), 1e-3);
}

TEST(GeneCodec, BitsAreFieldMajorMostSignificantFirst) {
  const GeneCodec codec(SearchBox{}, 12);
  Gene g;
  codec.flip(g, 0);  // MSB of x
  EXPECT_EQ(g.field[0], 2048);
  codec.flip(g, 12 + 11);  // LSB of y
  EXPECT_EQ(g.field[1], 1);
  EXPECT_TRUE(codec.bit(g, 0));
  EXPECT_TRUE(codec.bit(g, 23));
  EXPECT_FALSE(codec.bit(g, 22));
  EXPECT_EQ(codec.total_bits(), 72);
}

TEST(GeneCodec, RejectsUnusableBoxesAndBits) {
  EXPECT_THROW(GeneCodec(SearchBox{}, 1), std::invalid_argument);
  EXPECT_THROW(GeneCodec(SearchBox{}, 17), std::invalid_argument);
  SearchBox inverted;
  inverted.z_mm = {900, 300};
  EXPECT_THROW(GeneCodec(inverted, 12), std::invalid_argument);
  SearchBox wide;
  wide.e_max = 0.7;  // |eps| could reach 1.2: no real w
  EXPECT_THROW(GeneCodec(wide, 12), std::invalid_argument);
}

}  // namespace
}  // namespace dualeye
