// Section 4.2's reference frame selection: nearest scan centre, ranked, with a limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "localization/frame_index.hpp"

namespace umbra::localization {
namespace {

MapFrame frame_with_points(std::uint32_t id, const Pose2& pose, const std::vector<Eigen::Vector2d>& pts) {
  MapFrame f;
  f.id = id;
  f.pose = pose;
  for (const auto& p : pts) f.scan.points.push_back(p), f.scan.normals.emplace_back(1.0, 0.0);
  return f;
}

TEST(FrameIndex, ScanCentreIsTheMeanOfThePointsPlacedAtThePose) {
  ScanPoints s;
  s.points = {{1.0, 0.0}, {3.0, 2.0}};  // mean (2, 1) in the robot frame
  const Eigen::Vector2d c = scan_centre(s, Pose2(10.0, 5.0, kPi / 2));
  EXPECT_NEAR(c.x(), 10.0 - 1.0, 1e-12);
  EXPECT_NEAR(c.y(), 5.0 + 2.0, 1e-12);
  const Eigen::Vector2d empty = scan_centre(ScanPoints{}, Pose2(1.0, 2.0, 0.3));
  EXPECT_NEAR(empty.x(), 1.0, 1e-15);
  EXPECT_NEAR(empty.y(), 2.0, 1e-15);
}

TEST(FrameIndex, SelectsByScanCentreNotByPose) {
  // Frame 0 sits at the query but looks 10 m ahead; frame 1 sits 4 m away looking back
  // at the query's own centre.
  std::vector<MapFrame> frames;
  frames.push_back(frame_with_points(0, Pose2(0, 0, 0), {{10, -1}, {10, 1}}));   // centre (10, 0)
  frames.push_back(frame_with_points(1, Pose2(4, 0, kPi), {{2, -1}, {2, 1}}));   // centre (2, 0)
  const FrameIndex index(frames);
  const auto c = index.nearest(Eigen::Vector2d(2.5, 0.0), 2, 100.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].index, 1);
  EXPECT_NEAR(c[0].distance_m, 0.5, 1e-12);
  EXPECT_EQ(c[1].index, 0);
  EXPECT_NEAR(c[1].distance_m, 7.5, 1e-12);
}

TEST(FrameIndex, RanksLikeBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-50.0, 50.0), h(-kPi, kPi), local(-8.0, 8.0);
  std::vector<MapFrame> frames;
  for (std::uint32_t k = 0; k < 300; ++k) {
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < 20; ++i) pts.emplace_back(local(rng) + 5.0, local(rng));
    frames.push_back(frame_with_points(k, Pose2(u(rng), u(rng), h(rng)), pts));
  }
  const FrameIndex index(frames);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2d query(u(rng), u(rng));
    const double limit = 12.0;
    std::vector<std::pair<double, int>> brute;
    for (int k = 0; k < 300; ++k) {
      const double d = (scan_centre(frames[k].scan, frames[k].pose) - query).norm();
      if (d <= limit) brute.emplace_back(d, k);
    }
    std::sort(brute.begin(), brute.end());
    const auto got = index.nearest(query, 4, limit);
    ASSERT_EQ(got.size(), std::min<std::size_t>(4, brute.size())) << q;
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].index, brute[i].second) << q << " rank " << i;
      EXPECT_NEAR(got[i].distance_m, brute[i].first, 1e-9);
    }
  }
}

TEST(FrameIndex, NothingWithinTheLimitMeansOutsideTheMap) {
  std::vector<MapFrame> frames = {frame_with_points(0, Pose2(0, 0, 0), {{1, 0}})};
  const FrameIndex index(frames);
  EXPECT_TRUE(index.nearest(Eigen::Vector2d(20.0, 0.0), 3, 15.0).empty());
  EXPECT_EQ(index.nearest(Eigen::Vector2d(14.0, 0.0), 3, 15.0).size(), 1u);
  EXPECT_TRUE(index.nearest(Eigen::Vector2d(1.0, 0.0), 0, 15.0).empty());
  EXPECT_TRUE(FrameIndex().nearest(Eigen::Vector2d(0.0, 0.0), 3, 15.0).empty());
}

TEST(FrameIndex, InTheMapByTheFramesPositionsNotByTheScanCentres) {
  // A frame at the origin looking 10 m ahead: a query 12 m behind it is 22 m from its
  // scan centre (no candidate) but 12 m from its position (in the map).
  const std::vector<MapFrame> frames = {frame_with_points(0, Pose2(0, 0, 0), {{10, -1}, {10, 1}})};
  const FrameIndex index(frames);
  EXPECT_TRUE(index.nearest(Eigen::Vector2d(-12.0, 0.0), 3, 15.0).empty());
  EXPECT_TRUE(index.within(Eigen::Vector2d(-12.0, 0.0), 15.0));
  EXPECT_FALSE(index.within(Eigen::Vector2d(-16.0, 0.0), 15.0));
  EXPECT_FALSE(index.within(Eigen::Vector2d(0.0, 0.0), -1.0));
  EXPECT_FALSE(FrameIndex().within(Eigen::Vector2d(0.0, 0.0), 15.0));
}

TEST(FrameIndex, EqualDistancesRankByIndex) {
  std::vector<MapFrame> frames;
  const std::vector<Eigen::Vector2d> at = {{0, -3}, {3, 0}, {-3, 0}, {0, 3}};  // all exactly 3 m away
  for (std::uint32_t k = 0; k < 4; ++k) frames.push_back(frame_with_points(k, Pose2(at[k].x(), at[k].y(), 0), {{0, 0}}));
  const auto got = FrameIndex(frames).nearest(Eigen::Vector2d::Zero(), 4, 10.0);
  ASSERT_EQ(got.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(got[k].index, k);
}

}  // namespace
}  // namespace umbra::localization
