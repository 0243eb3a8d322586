#pragma once
// Seeded noise streams for the simulator. Every noise source of a drive (range,
// beam angle, foliage, odometry, GPS, GPS faults) draws from its own stream, so changing how much
// one source draws never shifts the numbers another one sees. The streams are
// std::mt19937_64 seeded through std::seed_seq (both fully specified by the
// standard), and the normal and exponential variates are computed here rather than by
// <random>'s distributions, whose algorithms differ between standard libraries: a seed
// gives the same drive with any standard library (up to the last bit of libm's log).
#include <cstdint>
#include <random>

namespace umbra::sim {

/// Which noise a stream feeds (the value is mixed into the seed).
enum class NoiseSource : std::uint32_t {
  kRange = 1,
  kBeamAngle = 2,
  kFoliage = 3,
  kOdometry = 4,
  kGps = 5,
  kGpsFault = 6,  ///< float-fix noise and multipath directions
};

class NoiseStream {
 public:
  /// `drive_stream` separates the drives simulated with one seed (0 map, 1 localization).
  NoiseStream(std::uint64_t seed, std::uint64_t drive_stream, NoiseSource source);

  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Standard normal scaled by sigma (sigma 0 still consumes the draw).
  double gaussian(double sigma);
  /// Exponential with the given rate (1 / mean); rate <= 0 returns +infinity.
  double exponential(double rate);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace umbra::sim
