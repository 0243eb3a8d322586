// A map frame's reference with its neighbours along the drive (localization/submap.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "localization/map_matcher.hpp"
#include "localization/submap.hpp"
#include "loc_fixture.hpp"

namespace umbra::localization {
namespace {

MapFrame frame_with(const Pose2& pose, const std::vector<Eigen::Vector2d>& points, std::uint32_t drive = 0) {
  MapFrame f;
  f.pose = pose;
  f.drive = drive;
  for (const Eigen::Vector2d& p : points) {
    f.scan.points.push_back(p);
    f.scan.normals.push_back(Eigen::Vector2d(1, 0));
  }
  return f;
}

TEST(Submap, NeighboursArePlacedInTheFramesCoordinatesByTheMapPoses) {
  Map map;
  map.frames.push_back(frame_with(Pose2(0, 0, 0), {{1, 0}}));
  map.frames.push_back(frame_with(Pose2(2, 1, kPi / 2), {{1, 0}}));  // its point at (2, 2) in the map
  SubmapConfig c;
  c.neighbours = 1;
  const ScanPoints s = submap_scan(map, 0, c);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR((s.points[0] - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-12);  // its own points first
  EXPECT_NEAR((s.points[1] - Eigen::Vector2d(2, 2)).norm(), 0.0, 1e-12);
  // The normal turns with the neighbour: (1, 0) in a frame heading north is (0, 1).
  EXPECT_NEAR((s.normals[1] - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-12);
  // Seen from the second frame the first one's point (1, 0) lies at (-1, 1).
  const ScanPoints t = submap_scan(map, 1, c);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR((t.points[1] - Eigen::Vector2d(-1, 1)).norm(), 0.0, 1e-12);
}

TEST(Submap, LeavesOutOtherDrivesFarFramesFilledCellsAndFramesBeyondTheCount) {
  Map map;
  map.frames.push_back(frame_with(Pose2(0, 0, 0), {{1.05, 1.05}}));
  map.frames.push_back(frame_with(Pose2(1, 0, 0), {{0.07, 1.07}, {5.05, 5.05}}));  // the first in frame 0's cell
  map.frames.push_back(frame_with(Pose2(2, 0, 0), {{3.05, 3.05}}));
  map.frames.push_back(frame_with(Pose2(3, 0, 0), {{4.05, 4.05}}, 1));  // another drive
  map.frames.push_back(frame_with(Pose2(30, 0, 0), {{6.05, 6.05}}));    // too far
  SubmapConfig c;
  c.neighbours = 1;
  c.max_distance_m = 8.0;
  c.cell_m = 0.1;
  // Frame 0: frame 1's first point lands in frame 0's own cell; its second is new.
  const ScanPoints s0 = submap_scan(map, 0, c);
  ASSERT_EQ(s0.size(), 2u);
  EXPECT_NEAR((s0.points[1] - Eigen::Vector2d(6.05, 5.05)).norm(), 0.0, 1e-12);
  // Frame 1: its two, frame 0's point in its own first point's cell, frame 2's new.
  EXPECT_EQ(submap_scan(map, 1, c).size(), 3u);
  // Frame 2 with two on each side: frames 1 and 0 (frame 0's point falls in the cell of
  // frame 1's, nearer, already there), not 3 (another drive) nor 4 (too far).
  c.neighbours = 2;
  EXPECT_EQ(submap_scan(map, 2, c).size(), 3u);
  c.max_distance_m = 1.5;  // frame 1 only
  EXPECT_EQ(submap_scan(map, 2, c).size(), 3u);
  c.max_distance_m = 0.5;  // none
  EXPECT_EQ(submap_scan(map, 2, c).size(), 1u);
  c.neighbours = 0;
  c.max_distance_m = 8.0;
  EXPECT_EQ(submap_scan(map, 2, c).size(), 1u);
}

// A scan taken between two frames that each see only part of what it sees: with the
// neighbours' points the nearest frame's reference explains more of it.
TEST(Submap, TheMatchExplainsMoreOfTheScanThanTheFrameAlone) {
  const auto world = loctest::loop_world();
  const std::vector<Pose2> frames = {Pose2(2, 0, 0), Pose2(8, 0, 0), Pose2(14, 0, 0), Pose2(20, 0, 0), Pose2(26, 0, 0)};
  const Map map = loctest::make_map(world, frames, 12.0);
  const Pose2 truth(11.0, 0.3, 0.03);
  const ScanPoints scan =
      scan::preprocess(loctest::scan_at(world, truth, 1.0, 7, 0.01, 12.0), SensorMounting{}, scan::PreprocessConfig{}).points;
  MapMatcherConfig alone;
  alone.submap.neighbours = 0;
  alone.fuse_frames = 1;
  MapMatcherConfig with = alone;
  with.submap.neighbours = 2;
  const Pose2 predicted(11.1, 0.25, 0.035);
  const MapMatch a = MapMatcher(map, alone).match(scan, predicted, loctest::start_covariance(0.2, 0.05));
  const MapMatch b = MapMatcher(map, with).match(scan, predicted, loctest::start_covariance(0.2, 0.05));
  ASSERT_TRUE(b.verified);
  EXPECT_GT(b.icp.inlier_ratio, a.icp.inlier_ratio + 0.05);
  EXPECT_LT(translation_distance(b.pose, truth), 0.03);
  EXPECT_LT(heading_distance(b.pose, truth), 0.005);
}

}  // namespace
}  // namespace umbra::localization
