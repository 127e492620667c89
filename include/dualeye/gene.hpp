// The RM-GA chromosome: six `bits`-bit unsigned fields (x, y, z, eps1, eps2, eps3), 72 bits by default,
// each mapped linearly onto its range of the search box.
#pragma once

#include <array>
#include <cstdint>

#include "dualeye/pose.hpp"

namespace dualeye {

// The search volume, in the cam (left camera) frame. eps ranges over [-e_max, e_max] for each of the three
// components of the quaternion vector part; w = sqrt(1 - |eps|^2), so e_max <= 1/sqrt(3) keeps it real.
struct SearchBox {
  std::array<double, 2> x_mm{-400, 400};
  std::array<double, 2> y_mm{-200, 200};
  std::array<double, 2> z_mm{200, 1200};
  double e_max = 0.5;
};

struct Gene {
  std::array<std::uint16_t, 6> field{};  // x, y, z, eps1, eps2, eps3; each < 2^bits
  bool operator==(const Gene&) const = default;
};

class GeneCodec {
 public:
  // Throws std::invalid_argument for bits outside 2..16 or an empty/inverted box or e_max outside (0, 1/sqrt 3].
  GeneCodec(const SearchBox& box, int bits);

  int bits() const { return bits_; }
  int total_bits() const { return 6 * bits_; }
  std::uint16_t max_field() const { return static_cast<std::uint16_t>((1u << bits_) - 1u); }
  const SearchBox& box() const { return box_; }

  Transform decode(const Gene& gene) const;  // T_cam_marker
  // Nearest gene to a pose (clamped into the box); a quaternion with w < 0 is flipped first.
  Gene encode(const Transform& T_cam_marker) const;
  // Step of one unit of each field: mm for x, y, z; quaternion units for eps.
  std::array<double, 6> resolution() const;

  // Bit i of the 6*bits string, field-major, most significant bit of each field first.
  bool bit(const Gene& gene, int i) const;
  void flip(Gene& gene, int i) const;

 private:
  SearchBox box_;
  int bits_;
};

}  // namespace dualeye
