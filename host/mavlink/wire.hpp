// Little-endian field writing and reading for MAVLink payloads. The reader zero-extends: MAVLink 2 drops a
// payload's trailing zero bytes on the wire, so a field past the received end reads as 0.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace dualeye::mavlink {

template <class T>
using WireInteger = std::conditional_t<sizeof(T) == 1, std::uint8_t,
                    std::conditional_t<sizeof(T) == 2, std::uint16_t,
                    std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

class PayloadWriter {
 public:
  template <class T>
  void put(T value) {
    const auto bits = std::bit_cast<WireInteger<T>>(value);
    for (std::size_t i = 0; i < sizeof(T); ++i) bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  template <class T, std::size_t N>
  void put(const std::array<T, N>& values) {
    for (const T& v : values) put(v);
  }
  template <class T>
  void operator()(const T& field) {
    put(field);
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class PayloadReader {
 public:
  explicit PayloadReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    WireInteger<T> bits = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i, ++offset_)
      if (offset_ < bytes_.size()) bits |= static_cast<WireInteger<T>>(WireInteger<T>{bytes_[offset_]} << (8 * i));
    return std::bit_cast<T>(bits);
  }
  template <class T>
  void operator()(T& field) {
    field = get<T>();
  }
  template <class T, std::size_t N>
  void operator()(std::array<T, N>& values) {
    for (T& v : values) v = get<T>();
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
};

}  // namespace dualeye::mavlink
