// Foliage: intervals inside patches, return probability, scan-to-scan change.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/foliage.hpp"
#include "sim/laser_model.hpp"

namespace umbra::sim {
namespace {

FoliagePatch disc(double x, double y, double r, double rate) {
  FoliagePatch p;
  p.shape = FoliagePatch::Shape::kCircle;
  p.circle = {{x, y}, r};
  p.return_rate_per_m = rate;
  return p;
}

FoliagePatch square(double x0, double y0, double x1, double y1, double rate) {
  FoliagePatch p;
  p.shape = FoliagePatch::Shape::kPolygon;
  p.polygon.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  p.return_rate_per_m = rate;
  return p;
}

TEST(Foliage, IntervalsThroughDiscsAndPolygons) {
  const FoliageField field({disc(10.0, 0.0, 2.0, 1.0), square(20.0, -1.0, 25.0, 1.0, 1.0)});
  const auto iv = field.intervals({0.0, 0.0}, {1.0, 0.0}, 80.0);
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0].enter_m, 8.0, 1e-12);
  EXPECT_NEAR(iv[0].exit_m, 12.0, 1e-12);
  EXPECT_EQ(iv[0].patch, 0u);
  EXPECT_NEAR(iv[1].enter_m, 20.0, 1e-12);
  EXPECT_NEAR(iv[1].exit_m, 25.0, 1e-12);
  // Clipped by max_t (e.g. a wall at 22 m), and starting inside the square.
  const auto clipped = field.intervals({0.0, 0.0}, {1.0, 0.0}, 22.0);
  ASSERT_EQ(clipped.size(), 2u);
  EXPECT_NEAR(clipped[1].exit_m, 22.0, 1e-12);
  const auto inside = field.intervals({21.0, 0.0}, {1.0, 0.0}, 80.0);
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_NEAR(inside[0].enter_m, 0.0, 1e-12);
  EXPECT_NEAR(inside[0].exit_m, 4.0, 1e-12);
}

TEST(Foliage, ConcavePolygonGivesTwoIntervals) {
  FoliagePatch u;  // a U open to the north: a ray along y = 2 crosses both arms
  u.shape = FoliagePatch::Shape::kPolygon;
  u.polygon.points = {{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 1}, {2, 1}, {2, 4}, {0, 4}};
  const FoliageField field({u});
  const auto iv = field.intervals({-1.0, 2.0}, {1.0, 0.0}, 80.0);
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0].enter_m, 1.0, 1e-12);
  EXPECT_NEAR(iv[0].exit_m, 3.0, 1e-12);
  EXPECT_NEAR(iv[1].enter_m, 5.0, 1e-12);
  EXPECT_NEAR(iv[1].exit_m, 7.0, 1e-12);
}

TEST(Foliage, ReturnProbabilityAndDepthFollowThePoissonModel) {
  // A 4 m chord at 0.5 returns per metre: P(return) = 1 - exp(-2) = 0.8647, and the
  // depth of a return is exponential truncated to the chord.
  const FoliageField field({disc(10.0, 0.0, 2.0, 0.5)});
  NoiseStream noise(11, 0, NoiseSource::kFoliage);
  const int n = 20000;
  int returns = 0;
  double depth_sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const auto r = field.sample_return({0.0, 0.0}, {1.0, 0.0}, 80.0, noise);
    if (!r) continue;
    ++returns;
    ASSERT_GE(*r, 8.0);
    ASSERT_LT(*r, 12.0);
    depth_sum += *r - 8.0;
  }
  const double p = 1.0 - std::exp(-2.0);
  EXPECT_NEAR(static_cast<double>(returns) / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
  // Mean of an exponential (rate 0.5) truncated at 4: 1/l - L e^{-lL} / (1 - e^{-lL}).
  const double mean = 2.0 - 4.0 * std::exp(-2.0) / (1.0 - std::exp(-2.0));
  EXPECT_NEAR(depth_sum / returns, mean, 0.03);
}

TEST(Foliage, ReturnsChangeFromScanToScanWhileWallsStay) {
  World w;
  w.polygons.push_back({{{-30.0, -30.0}, {30.0, -30.0}, {30.0, 30.0}, {-30.0, 30.0}}, true});
  w.foliage.push_back(disc(10.0, 0.0, 3.0, 0.3));  // a bush straight ahead
  LaserConfig c;
  c.range_noise_m = 0.0;
  c.angle_noise_deg = 0.0;
  const LaserSimulator laser(w, c);
  LaserNoise noise(5, 0);
  ScanStats stats;
  const LaserScan a = laser.scan(Pose2(0.0, 0.0, 0.0), 0.0, noise, &stats);
  const LaserScan b = laser.scan(Pose2(0.0, 0.0, 0.0), 1.0, noise, &stats);
  int bush_differs = 0, wall_differs = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double angle = a.beam_angle_rad(i);
    const bool through_bush = std::abs(10.0 * std::sin(angle)) < 3.0 && std::cos(angle) > 0.0;
    const bool same = std::abs(a.ranges_m[i] - b.ranges_m[i]) < 1e-6f;
    if (through_bush) bush_differs += same ? 0 : 1;
    else wall_differs += same ? 0 : 1;
  }
  EXPECT_GT(bush_differs, 30);  // ~70 beams cross the bush (|angle| < 17.5 deg)
  EXPECT_EQ(wall_differs, 0);
  EXPECT_GT(stats.foliage_returns, 20u);
}

}  // namespace
}  // namespace umbra::sim
