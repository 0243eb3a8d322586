// The place grid of the frame budget: which map frame is "here, facing this way", by a
// hash grid, checked against exact answers and against a brute-force search.
#include <gtest/gtest.h>

#include <random>

#include "core/angles.hpp"
#include "mapping/place_grid.hpp"

namespace umbra::mapping {
namespace {

// Frames 0-4 every 1.5 m along y = 0 facing east, frame 5 at (3, 0.2) facing west.
std::vector<Pose2> street() {
  std::vector<Pose2> p;
  for (int k = 0; k < 5; ++k) p.emplace_back(1.5 * k, 0.0, 0.0);
  p.emplace_back(3.0, 0.2, kPi);
  return p;
}

PlaceGrid grid_of(const std::vector<Pose2>& poses, double cell_m) {
  PlaceGrid g(cell_m);
  std::vector<int> all;
  for (int k = 0; k < static_cast<int>(poses.size()); ++k) all.push_back(k);
  g.rebuild(all, poses);
  return g;
}

TEST(PlaceGrid, FindsTheNearestFrameFacingTheSameWay) {
  const std::vector<Pose2> poses = street();
  const PlaceGrid g = grid_of(poses, 2.5);
  EXPECT_EQ(g.size(), 6u);
  const double h = deg_to_rad(30.0);
  EXPECT_EQ(g.nearest(Pose2(3.1, 1.0, 0.1), 2.5, h, poses), 2);    // 1.0 m from frame 2
  EXPECT_EQ(g.nearest(Pose2(3.1, 0.3, kPi - 0.1), 2.5, h, poses), 5);  // the other way: frame 5
  EXPECT_EQ(g.nearest(Pose2(3.0, 3.0, 0.0), 2.5, h, poses), -1);   // 3 m from the nearest
  EXPECT_EQ(g.nearest(Pose2(3.0, 0.0, deg_to_rad(31.0)), 2.5, h, poses), -1);  // turned away
  // Only frames up to last_frame: the nearest of the earlier pass.
  EXPECT_EQ(g.nearest(Pose2(3.1, 1.0, 0.0), 2.5, h, poses, 1), 1);
  const std::vector<int> near = g.near(Pose2(3.1, 0.0, 0.0), 2.5, h, poses, 10);
  ASSERT_EQ(near.size(), 3u);  // nearest first: frames 2, 3 (1.4 m), 1 (1.6 m)
  EXPECT_EQ(near[0], 2);
  EXPECT_EQ(near[1], 3);
  EXPECT_EQ(near[2], 1);
}

TEST(PlaceGrid, HeadingsWrapAndNegativeCellsWork) {
  std::vector<Pose2> poses = {Pose2(-0.1, -0.1, deg_to_rad(179.0))};
  const PlaceGrid g = grid_of(poses, 2.0);
  EXPECT_EQ(g.nearest(Pose2(0.1, 0.1, deg_to_rad(-179.0)), 1.0, deg_to_rad(5.0), poses), 0);
  EXPECT_EQ(g.nearest(Pose2(0.1, 0.1, deg_to_rad(170.0)), 1.0, deg_to_rad(5.0), poses), -1);
}

TEST(PlaceGrid, FramesMovedBySolveAreFoundWhereTheyAreAfterARebuild) {
  std::vector<Pose2> poses = street();
  PlaceGrid g = grid_of(poses, 2.5);
  poses[2] = Pose2(100.0, 0.0, 0.0);
  EXPECT_EQ(g.nearest(Pose2(100.0, 0.5, 0.0), 2.5, 0.5, poses), -1);  // filed at its old place
  g.rebuild({0, 1, 2, 3, 4, 5}, poses);
  EXPECT_EQ(g.nearest(Pose2(100.0, 0.5, 0.0), 2.5, 0.5, poses), 2);
  EXPECT_EQ(g.nearest(Pose2(3.0, 0.0, 0.0), 1.0, 0.5, poses), -1);  // no longer here
}

TEST(PlaceGrid, AgreesWithABruteForceSearch) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-50.0, 50.0), th(-kPi, kPi);
  std::vector<Pose2> poses;
  for (int k = 0; k < 400; ++k) poses.emplace_back(xy(rng), xy(rng), th(rng));
  const PlaceGrid g = grid_of(poses, 3.0);
  const double radius = 7.0, max_h = deg_to_rad(45.0);
  for (int q = 0; q < 300; ++q) {
    const Pose2 at(xy(rng), xy(rng), th(rng));
    int best = -1;
    double best_d = 1e18;
    for (int k = 0; k < static_cast<int>(poses.size()); ++k) {
      const double d = (poses[k].translation() - at.translation()).norm();
      if (d <= radius && std::abs(angle_diff(poses[k].heading, at.heading)) <= max_h && d < best_d) best = k, best_d = d;
    }
    EXPECT_EQ(g.nearest(at, radius, max_h, poses), best) << "query " << q;
  }
}

}  // namespace
}  // namespace umbra::mapping
