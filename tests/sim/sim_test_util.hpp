#pragma once
// Shared by the simulator tests: the bit pattern of a double (determinism checks compare
// bits, not values) and the 10 x 6 m box room the hand-computed ranges are made in.
#include <cstdint>
#include <cstring>

#include "sim/world.hpp"

namespace umbra::sim::test {

inline std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// A closed 10 x 6 m room centred on the origin.
inline World box_world() {
  World w;
  w.polygons.push_back({{{-5.0, -3.0}, {5.0, -3.0}, {5.0, 3.0}, {-5.0, 3.0}}, true});
  return w;
}

}  // namespace umbra::sim::test
