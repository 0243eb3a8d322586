// mapper --update (mapper/map_update.hpp): the priors of an old drive together hold it
// as firmly as prior_anchors of its frames per GPS window its kept fixes span.
#include "mapper/map_update.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

namespace umbra::mapper {
namespace {

// An old map of two drives, `per_drive` frames each with position sigma 0.1 m; drive 0
// kept fixes in two windows (three fixes 100 s apart), drive 1 none.
Map old_map(int per_drive) {
  Map m;
  m.georeferenced = true;
  m.drives = {"a", "b"};
  for (std::uint32_t d = 0; d < 2; ++d)
    for (int k = 0; k < per_drive; ++k) {
      MapFrame f;
      f.id = static_cast<std::uint32_t>(m.frames.size());
      f.timestamp_s = 1000.0 * d + k;
      f.pose = Pose2(k, 10.0 * d, 0.0);
      f.covariance = Eigen::Vector3d(0.01, 0.01, 1e-4).asDiagonal();
      f.drive = d;
      m.frames.push_back(f);
    }
  for (double t : {0.0, 1.0, 30.0}) {  // windows split by a gap of more than 20 s
    MapFix x;
    x.frame = static_cast<std::uint32_t>(t);
    x.timestamp_s = t;
    x.position_m = Eigen::Vector2d(t, 0.0);
    x.covariance = Eigen::Matrix2d::Identity() * 4e-4;
    m.fixes.push_back(x);
  }
  return m;
}

// Sum over a drive's priors of tr(position covariance^-1).
double prior_information(const DriveSet& set, int drive) {
  double sum = 0.0;
  for (const auto& p : set.priors)
    if (set.frames[static_cast<std::size_t>(p.frame)].drive == drive)
      sum += p.covariance.topLeftCorner<2, 2>().llt().solve(Eigen::Matrix2d::Identity()).trace();
  return sum;
}

TEST(MapUpdate, TheOldDrivesPriorsAreWorthTheirAnchorsPerKeptWindow) {
  DriveSet set;
  UpdateConfig config;
  config.prior_anchors = 1.0;
  add_old_map(&set, old_map(40), "old.map", config);
  ASSERT_EQ(set.priors.size(), 80u);
  EXPECT_EQ(set.gps.size(), 3u);
  const double one_frame = 2.0 / 0.01;  // tr of a frame's position information
  EXPECT_NEAR(prior_information(set, 0) / one_frame, 2.0, 0.02) << "two windows kept";
  EXPECT_NEAR(prior_information(set, 1) / one_frame, 1.0, 0.01) << "no fixes: one window's worth";

  DriveSet twenty;
  config.prior_anchors = 20.0;
  add_old_map(&twenty, old_map(40), "old.map", config);
  EXPECT_NEAR(prior_information(twenty, 1) / one_frame, 20.0, 0.2);
  EXPECT_NEAR(prior_information(twenty, 0) / one_frame, 40.0, 0.4) << "never above the frames' own";
}

// A map that stored its network: its frames and visitors come back in each drive's time
// order, every stored link attached to its later end with the new indices, no priors
// while the kept fixes anchor the map, the first frame's own prior when none were kept.
TEST(MapUpdate, AStoredNetworkComesBackAsLinksInTimeOrder) {
  Map m = old_map(3);  // frames 0-2 drive 0 (t 0, 1, 2), 3-5 drive 1 (t 1000-1002)
  m.visitors = {{1, 1000.5, Pose2(0.5, 10.0, 0.0)}, {0, 1.5, Pose2(1.5, 0.0, 0.0)}};  // nodes 6 and 7
  const Eigen::Matrix3d c = Eigen::Vector3d(0.01, 0.02, 1e-4).asDiagonal();
  m.links = {{0, 1, 0, Pose2(1.0, 0.0, 0.0), c},  {7, 2, 2, Pose2(0.5, 0.0, 0.0), c},
             {1, 7, 1, Pose2(0.5, 0.0, 0.0), c},  {6, 3, 3, Pose2(-0.5, 0.0, 0.0), 2.0 * c},
             {2, 4, 2, Pose2(0.0, 10.0, 0.0), c}};
  m.fixes.pop_back();  // the one on frame 30: this map has 6
  // The fixes at t 0 and 1 (drive 0) on nodes 0 and 7 (the visitor at t 1.5).
  m.fix_nodes = {{0, Pose2()}, {7, Pose2(-0.5, 0.0, 0.0)}};
  DriveSet set;
  ASSERT_TRUE(add_old_map(&set, m, "old.map", UpdateConfig{}));
  ASSERT_EQ(set.gps.size(), 2u);
  EXPECT_LT(translation_distance(set.gps[0].odometry, Pose2(0.0, 0.0, 0.0)), 1e-12);
  EXPECT_LT(translation_distance(set.gps[1].odometry, Pose2(1.0, 0.0, 0.0)), 1e-12) << "the visitor's pose and offset";
  // Drive 0: frames 0, 1, visitor 7, frame 2; drive 1: frame 3, visitor 6, frames 4, 5.
  ASSERT_EQ(set.frames.size(), 8u);
  const std::vector<double> times = {0.0, 1.0, 1.5, 2.0, 1000.0, 1000.5, 1001.0, 1002.0};
  for (std::size_t k = 0; k < 8; ++k) EXPECT_DOUBLE_EQ(set.frames[k].timestamp_s, times[k]) << k;
  EXPECT_TRUE(set.frames[2].scan.empty());
  EXPECT_EQ(set.frames[5].drive, 1);
  ASSERT_EQ(set.priors.size(), 8u);
  std::size_t links = 0;
  for (std::size_t k = 0; k < 8; ++k) {
    const auto& p = set.priors[k];
    EXPECT_EQ(p.frame, static_cast<int>(k));
    EXPECT_TRUE(p.stored);
    EXPECT_FALSE(p.anchor) << "the kept fixes anchor the map";
    EXPECT_EQ(p.visitor, k == 2 || k == 5) << k;
    for (const auto& l : p.links) EXPECT_EQ(std::max(l.from, l.to), static_cast<int>(k)) << "at its later end";
    links += p.links.size();
  }
  EXPECT_EQ(links, 5u);
  ASSERT_EQ(set.priors[3].links.size(), 1u);  // stored 7 -> 2: visitor 7 is now 2, frame 2 is 3
  EXPECT_EQ(set.priors[3].links[0].from, 2);
  EXPECT_EQ(set.priors[3].links[0].to, 3);
  EXPECT_EQ(set.priors[3].links[0].kind, mapping::NetworkEdge::Kind::kLoop);
  ASSERT_EQ(set.priors[5].links.size(), 1u);  // 6 -> 3: visitor 6 is 5, frame 3 is 4
  EXPECT_EQ(set.priors[5].links[0].from, 5);
  EXPECT_EQ(set.priors[5].links[0].to, 4);
  EXPECT_EQ(set.priors[5].links[0].kind, mapping::NetworkEdge::Kind::kDense);
  EXPECT_LT((set.priors[5].links[0].covariance - 2.0 * c).norm(), 1e-15);
  EXPECT_EQ(set.frames_per_drive[0], 4u);
  m.fixes.clear();
  m.fix_nodes.clear();
  DriveSet bare;
  ASSERT_TRUE(add_old_map(&bare, m, "old.map", UpdateConfig{}));
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(bare.priors[k].anchor, k == 0) << "no fixes: the first frame holds the map";
}

}  // namespace
}  // namespace umbra::mapper
