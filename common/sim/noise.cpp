#include "sim/noise.hpp"

#include <cmath>
#include <limits>

namespace umbra::sim {

NoiseStream::NoiseStream(std::uint64_t seed, std::uint64_t drive_stream, NoiseSource source) {
  auto lo = [](std::uint64_t v) { return static_cast<std::uint32_t>(v & 0xffffffffu); };
  auto hi = [](std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32); };
  std::seed_seq seq{lo(seed), hi(seed), lo(drive_stream), hi(drive_stream), static_cast<std::uint32_t>(source)};
  engine_.seed(seq);
}

double NoiseStream::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double NoiseStream::gaussian(double sigma) {
  if (has_spare_) {
    has_spare_ = false;
    return sigma * spare_;
  }
  // Marsaglia's polar method: two independent standard normals per accepted pair.
  double u = 0.0, v = 0.0, q = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    q = u * u + v * v;
  } while (q >= 1.0 || q == 0.0);
  const double f = std::sqrt(-2.0 * std::log(q) / q);
  spare_ = v * f;
  has_spare_ = true;
  return sigma * u * f;
}

double NoiseStream::exponential(double rate) {
  const double u = uniform();  // in [0, 1): 1 - u in (0, 1]
  if (rate <= 0.0) return std::numeric_limits<double>::infinity();
  return -std::log1p(-u) / rate;
}

}  // namespace umbra::sim
