// Ray casting against hand-computed ranges and a brute-force reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.hpp"
#include "sim/raycast.hpp"
#include "sim/sim_test_util.hpp"

namespace umbra::sim {
namespace {

using test::box_world;

TEST(Raycast, BoxRangesAlongTheAxesAndDiagonals) {
  const Raycaster rc(box_world());
  const Eigen::Vector2d o(0.0, 0.0);
  EXPECT_NEAR(rc.cast(o, direction_of(0.0), 80.0).range_m, 5.0, 1e-12);
  EXPECT_NEAR(rc.cast(o, direction_of(kPi), 80.0).range_m, 5.0, 1e-12);
  EXPECT_NEAR(rc.cast(o, direction_of(kPi / 2), 80.0).range_m, 3.0, 1e-12);
  EXPECT_NEAR(rc.cast(o, direction_of(-kPi / 2), 80.0).range_m, 3.0, 1e-12);
  // 45 degrees: the ray meets y = 3 at x = 3, before x = 5.
  EXPECT_NEAR(rc.cast(o, direction_of(kPi / 4), 80.0).range_m, 3.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(rc.cast(o, direction_of(-3 * kPi / 4), 80.0).range_m, 3.0 * std::sqrt(2.0), 1e-12);
  // From (2, 1) at 45 degrees: y = 3 at x = 4, range 2 sqrt(2).
  EXPECT_NEAR(rc.cast({2.0, 1.0}, direction_of(kPi / 4), 80.0).range_m, 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(Raycast, CircleHitInFrontOfTheWall) {
  World w = box_world();
  w.circles.push_back({{2.0, 0.0}, 0.5});
  const Raycaster rc(w);
  const RayHit hit = rc.cast({0.0, 0.0}, direction_of(0.0), 80.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.surface, RayHit::Surface::kCircle);
  EXPECT_NEAR(hit.range_m, 1.5, 1e-12);
  // Tangent-ish ray above the circle: passes at y = 0.6 > 0.5 and meets the wall.
  const RayHit above = rc.cast({0.0, 0.6}, direction_of(0.0), 80.0);
  EXPECT_EQ(above.surface, RayHit::Surface::kSegment);
  EXPECT_NEAR(above.range_m, 5.0, 1e-12);
  // Ray at angle: from (0,0) towards the circle's edge. Hit distance by hand: the ray
  // y = x tan(a) meets (x-2)^2 + y^2 = 0.25; for a = 10 degrees solve the quadratic.
  const double a = deg_to_rad(10.0);
  const double b = -2.0 * 2.0 * std::cos(a), c = 4.0 - 0.25;  // t^2 + b t + c = 0
  const double t = 0.5 * (-b - std::sqrt(b * b - 4.0 * c));
  EXPECT_NEAR(rc.cast({0.0, 0.0}, direction_of(a), 80.0).range_m, t, 1e-12);
}

TEST(Raycast, NothingWithinMaxRange) {
  const Raycaster rc(box_world());
  // From outside, pointing away: nothing.
  const RayHit away = rc.cast({10.0, 0.0}, direction_of(0.0), 80.0);
  EXPECT_FALSE(away.hit);
  EXPECT_EQ(away.surface, RayHit::Surface::kNone);
  // The wall is 5 m away but the range is only 4 m.
  EXPECT_FALSE(rc.cast({0.0, 0.0}, direction_of(0.0), 4.0).hit);
  // From outside, pointing in: the far-side wall is hit first from outside at x = 5.
  EXPECT_NEAR(rc.cast({10.0, 0.0}, direction_of(kPi), 80.0).range_m, 5.0, 1e-12);
  // An empty world.
  EXPECT_FALSE(Raycaster(World{}).cast({0.0, 0.0}, direction_of(0.3), 80.0).hit);
}

TEST(Raycast, OpenPolylineHasNoClosingEdge) {
  World w;
  w.polygons.push_back({{{0.0, 2.0}, {4.0, 2.0}, {4.0, -2.0}}, false});  // no edge (4,-2) -> (0,2)
  const Raycaster rc(w);
  EXPECT_NEAR(rc.cast({2.0, 0.0}, direction_of(kPi / 2), 80.0).range_m, 2.0, 1e-12);
  EXPECT_NEAR(rc.cast({2.0, 0.0}, direction_of(0.0), 80.0).range_m, 2.0, 1e-12);
  EXPECT_FALSE(rc.cast({2.0, 0.0}, direction_of(-kPi / 2), 80.0).hit);
}

TEST(Raycast, GridMatchesBruteForceOnARandomWorld) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pos(-100.0, 100.0), len(0.5, 20.0), ang(-kPi, kPi), rad(0.1, 2.0);
  std::vector<Segment> segments;
  std::vector<Circle> circles;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector2d a(pos(rng), pos(rng));
    segments.push_back({a, a + len(rng) * direction_of(ang(rng))});
  }
  for (int i = 0; i < 200; ++i) circles.push_back({{pos(rng), pos(rng)}, rad(rng)});
  for (double cell : {0.7, 4.0, 25.0}) {
    const Raycaster rc(segments, circles, GridConfig{cell, 4'000'000});
    int hits = 0;
    for (int k = 0; k < 3000; ++k) {
      const Eigen::Vector2d o(1.3 * pos(rng), 1.3 * pos(rng));  // some start outside the grid
      const Eigen::Vector2d d = direction_of(ang(rng));
      const RayHit g = rc.cast(o, d, 80.0);
      const RayHit b = cast_brute_force(segments, circles, o, d, 80.0);
      ASSERT_EQ(g.hit, b.hit) << "cell " << cell << " ray " << k;
      if (!g.hit) continue;
      ++hits;
      EXPECT_NEAR(g.range_m, b.range_m, 1e-9);
      EXPECT_EQ(g.surface, b.surface);
      EXPECT_EQ(g.index, b.index);
    }
    EXPECT_GT(hits, 1000);  // the comparison covered many hits
  }
}

TEST(Raycast, GridGrowsCellsToStayUnderTheCellCap) {
  std::vector<Segment> segments{{{0.0, 0.0}, {2000.0, 0.0}}, {{0.0, 2000.0}, {2000.0, 2000.0}}};
  const Raycaster rc(segments, {}, GridConfig{0.1, 10'000});
  EXPECT_NEAR(rc.cast({1000.0, 1000.0}, direction_of(kPi / 2), 2000.0).range_m, 1000.0, 1e-9);
  const UniformGrid grid({{{0.0, 0.0}, {2000.0, 2000.0}}}, GridConfig{0.1, 10'000});
  EXPECT_LE(grid.cell_count(), 10'000u);
}

}  // namespace
}  // namespace umbra::sim
