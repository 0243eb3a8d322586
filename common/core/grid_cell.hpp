#pragma once
// Square cells of a plane as hash keys: the map's points thinned to one per cell, a
// submap's cells already filled, the map-wide search's centres by place.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace umbra {

/// The index of the cell of size cell_m holding v; bounded first so that no value (a map's
/// coordinates are checked on load, an in-memory one need not be) overflows the
/// conversion, NaN to 0.
inline std::int64_t cell_index(double v, double cell_m) {
  const double c = std::floor(v / cell_m);
  return std::isfinite(c) ? static_cast<std::int64_t>(std::clamp(c, -1e15, 1e15)) : 0;
}

/// The key of cell (ix, iy): each index wrapped into 32 bits (two's complement, no shift
/// of a negative value).
inline std::uint64_t cell_key(std::int64_t ix, std::int64_t iy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(iy));
}

/// The key of the cell of size cell_m holding p.
inline std::uint64_t cell_key(const Eigen::Vector2d& p, double cell_m) {
  return cell_key(cell_index(p.x(), cell_m), cell_index(p.y(), cell_m));
}

}  // namespace umbra
