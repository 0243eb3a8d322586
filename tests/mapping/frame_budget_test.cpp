// The per-place frame budget: which loop closures make a frame a revisit, and the pose
// a frame takes from its closures.
#include <gtest/gtest.h>

#include "core/angles.hpp"
#include "mapping/frame_budget.hpp"

namespace umbra::mapping {
namespace {

Link closure(int from, int to, const Pose2& measurement, double sigma_m) {
  Link l;
  l.from = from, l.to = to, l.measurement = measurement, l.kind = NetworkEdge::Kind::kLoop;
  l.covariance = Eigen::Matrix3d::Identity() * sigma_m * sigma_m;
  return l;
}

TEST(FrameBudget, AClosureNextToAMapFrameIsARevisit) {
  FrameBudgetConfig c;
  c.radius_m = 1.0, c.heading_deg = 30.0;
  EXPECT_TRUE(is_revisit({closure(0, 9, Pose2(0.6, -0.7, deg_to_rad(29.0)), 0.1)}, c));
  EXPECT_FALSE(is_revisit({closure(0, 9, Pose2(0.8, 0.7, 0.0), 0.1)}, c));               // 1.06 m away
  EXPECT_FALSE(is_revisit({closure(0, 9, Pose2(0.1, 0.0, deg_to_rad(31.0)), 0.1)}, c));  // turned
  // Heading differences wrap: -179 deg and +181 deg are the same direction.
  EXPECT_FALSE(is_revisit({closure(0, 9, Pose2(0.1, 0.0, deg_to_rad(181.0)), 0.1)}, c));
  EXPECT_TRUE(is_revisit({closure(0, 9, Pose2(0.1, 0.0, deg_to_rad(-359.0)), 0.1)}, c));
  // One close closure among far ones is enough; none at all is not a revisit.
  EXPECT_TRUE(is_revisit({closure(0, 9, Pose2(5.0, 0.0, 0.0), 0.1), closure(1, 9, Pose2(0.2, 0.0, 0.0), 0.1)}, c));
  EXPECT_FALSE(is_revisit({}, c));
  c.enabled = false;
  EXPECT_FALSE(is_revisit({closure(0, 9, Pose2(0.0, 0.0, 0.0), 0.1)}, c));
}

TEST(FrameBudget, TheFrameTakesThePoseOfItsMostCertainClosure) {
  std::vector<KeyFrame> frames(3);
  Network network(frames);
  network.pose(0) = Pose2(10.0, 0.0, deg_to_rad(90.0));
  network.pose(1) = Pose2(0.0, 5.0, 0.0);
  const Link loose = closure(1, 2, Pose2(1.0, 0.0, 0.0), 0.5);
  const Link tight = closure(0, 2, Pose2(2.0, 0.0, deg_to_rad(-90.0)), 0.05);
  Pose2 p;
  ASSERT_TRUE(pose_from_closures(network, {loose, tight}, &p));
  // Frame 0 looks north: 2 m ahead of it is (10, 2), facing east again.
  EXPECT_LT(translation_distance(p, Pose2(10.0, 2.0, 0.0)), 1e-12);
  EXPECT_LT(heading_distance(p, Pose2(10.0, 2.0, 0.0)), 1e-12);
  EXPECT_FALSE(pose_from_closures(network, {}, &p));
}

// A later pass on another lateral line: its closure reaches map frame 0, but the place
// it revisits is the map frame nearest where the closure puts it (frame 1).
TEST(FrameBudget, TheRevisitedPlaceIsTheNearestMapFrameToWhereTheClosuresPutTheFrame) {
  std::vector<KeyFrame> frames(12);
  Network network(frames);
  network.pose(0) = Pose2(0.0, 0.0, 0.0);
  network.pose(1) = Pose2(3.0, 0.0, 0.0);
  network.pose(11) = Pose2(50.0, 50.0, 0.0);  // dead reckoning far off
  PlaceGrid grid(2.5);
  grid.rebuild({0, 1}, network.poses());
  FrameBudgetConfig c;
  c.radius_m = 2.5, c.heading_deg = 30.0;
  const Link far = closure(0, 11, Pose2(3.2, 1.8, 0.1), 0.1);  // 3.7 m from frame 0, 1.8 m from frame 1
  EXPECT_FALSE(is_revisit({far}, c));
  EXPECT_EQ(revisited_place(network, grid, 11, {far}, false, 1, c), 1);
  EXPECT_EQ(revisited_place(network, grid, 11, {far}, false, 0, c), -1);  // frame 1 is no earlier pass
  c.by_place = false;
  EXPECT_EQ(revisited_place(network, grid, 11, {far}, false, 1, c), -1);
  EXPECT_EQ(revisited_place(network, grid, 11, {closure(0, 11, Pose2(1.0, 0.5, 0.0), 0.1)}, false, 1, c), 0);
  c.by_place = true;
  // Without closures only a frame whose predecessor hangs on the map revisits, by its estimate.
  network.pose(11) = Pose2(2.5, -1.0, 0.0);
  EXPECT_EQ(revisited_place(network, grid, 11, {}, false, 1, c), -1);
  EXPECT_EQ(revisited_place(network, grid, 11, {}, true, 1, c), 1);
  c.enabled = false;
  EXPECT_EQ(revisited_place(network, grid, 11, {far}, true, 1, c), -1);
}

// The share of visitor passes follows the map's uncertainty: n passes of equal information
// hold a place to sigma_1 / sqrt(1 + n), sigma_1 its map frame's sigma on its own pass.
TEST(FrameBudget, AThinPlaceKeepsVisitorsAWellKnownPlaceGetsGhosts) {
  FrameBudgetConfig c;
  c.visits_per_frame = 1, c.thin_sigma_m = 0.2, c.thin_max_passes = 3;
  // Wide: 0.6 m alone is 0.6 / 2 = 0.3 m after three passes, still above: the cap.
  EXPECT_EQ(pass_share(0.6, 0, c), 3);
  // Narrow (intel's map frames are within 0.07 m): the fixed share, later passes ghosts.
  EXPECT_EQ(pass_share(0.05, 0, c), 1);
  EXPECT_EQ(pass_share(0.2, 0, c), 1);  // at the level: known well enough
  // 0.3 m alone: 0.212 m after one pass (above 0.2 m), 0.173 m after two: two passes.
  EXPECT_EQ(pass_share(0.3, 0, c), 2);
  // The same 0.3 m measured after one pass already is 0.424 m alone: the cap.
  EXPECT_EQ(pass_share(0.3, 1, c), 3);
  // 0.3 m measured after two passes is 0.520 m alone: still the cap, never beyond it.
  EXPECT_EQ(pass_share(0.3, 2, c), 3);
  // No marginal yet: the fixed share.
  EXPECT_EQ(pass_share(0.0, 0, c), 1);
  // The rule off (cap at or below the fixed share) and the budget's fixed share 0.
  c.thin_max_passes = 1;
  EXPECT_EQ(pass_share(0.6, 0, c), 1);
  c.visits_per_frame = 0, c.thin_max_passes = 2;
  EXPECT_EQ(pass_share(0.05, 0, c), 0);
  EXPECT_EQ(pass_share(0.25, 0, c), 1);  // 0.25 / sqrt(2) = 0.177 m after one pass
}

}  // namespace
}  // namespace umbra::mapping
