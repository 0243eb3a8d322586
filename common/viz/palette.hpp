#pragma once
// The standard colours of every umbra picture: ink for text and axes, a neutral for
// ground truth, and a qualitative series palette (Tableau 10 without its grey) so that
// the same estimate keeps the same colour across tools.
#include <cstddef>

#include "viz/image.hpp"

namespace umbra::viz::palette {

inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kText{30, 30, 30};
inline constexpr Rgb kAxis{90, 90, 90};
inline constexpr Rgb kGrid{228, 228, 228};
inline constexpr Rgb kGroundTruth{45, 45, 45};
inline constexpr Rgb kMapPoints{70, 70, 70};

inline constexpr Rgb kBlue{31, 119, 180};
inline constexpr Rgb kOrange{255, 127, 14};
inline constexpr Rgb kGreen{44, 160, 44};
inline constexpr Rgb kRed{214, 39, 40};
inline constexpr Rgb kPurple{148, 103, 189};
inline constexpr Rgb kBrown{140, 86, 75};
inline constexpr Rgb kPink{227, 119, 194};
inline constexpr Rgb kOlive{188, 189, 34};
inline constexpr Rgb kCyan{23, 190, 207};

inline constexpr std::size_t kSeriesCount = 9;
/// Series colour i (cycles).
inline constexpr Rgb series(std::size_t i) {
  constexpr Rgb colours[kSeriesCount] = {kBlue, kOrange, kGreen, kRed, kPurple, kBrown, kPink, kOlive, kCyan};
  return colours[i % kSeriesCount];
}

/// Linear mix a -> b, t in [0, 1].
inline constexpr Rgb mix(Rgb a, Rgb b, double t) {
  const auto m = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(static_cast<double>(x) + t * (static_cast<double>(y) - x) + 0.5);
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

}  // namespace umbra::viz::palette
