#include <gtest/gtest.h>

#include <cmath>

#include "scan/clustering.hpp"

namespace umbra::scan {
namespace {

// Points at given ranges along consecutive beams of 1 degree.
ProjectedScan polar(const std::vector<double>& ranges, const std::vector<int>& beams = {}) {
  ProjectedScan s;
  s.angle_increment_rad = kPi / 180.0;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const int b = beams.empty() ? static_cast<int>(k) : beams[k];
    const double a = -kPi / 2 + b * s.angle_increment_rad;
    s.points.emplace_back(ranges[k] * std::cos(a), ranges[k] * std::sin(a));
    s.ranges_m.push_back(ranges[k]);
    s.beams.push_back(b);
  }
  return s;
}

TEST(Clustering, BreakpointDistanceByHand) {
  ClusteringConfig c;
  c.grazing_angle_deg = 10.0, c.range_noise_m = 0.01, c.min_break_distance_m = 0.0;
  const double dphi = kPi / 180.0, lambda = kPi / 18.0;
  EXPECT_NEAR(breakpoint_distance_m(10.0, dphi, 1, c), 10.0 * std::sin(dphi) / std::sin(lambda - dphi) + 0.03, 1e-12);
  // Two beams apart: twice the angle.
  EXPECT_NEAR(breakpoint_distance_m(10.0, dphi, 2, c), 10.0 * std::sin(2 * dphi) / std::sin(lambda - 2 * dphi) + 0.03,
              1e-12);
  c.min_break_distance_m = 5.0;
  EXPECT_DOUBLE_EQ(breakpoint_distance_m(1.0, dphi, 1, c), 5.0);
}

TEST(Clustering, SplitsAtRangeJumpsAndDropsSmallClusters) {
  std::vector<double> r;
  for (int k = 0; k < 20; ++k) r.push_back(5.0);   // object A
  for (int k = 0; k < 15; ++k) r.push_back(10.0);  // object B, 5 m behind
  for (int k = 0; k < 3; ++k) r.push_back(2.0);    // 3-point blip: noise
  for (int k = 0; k < 6; ++k) r.push_back(10.0);   // B again, 6 points
  const ClusteringResult c = cluster_scan(polar(r), ClusteringConfig{});
  ASSERT_EQ(c.clusters.size(), 3u);
  EXPECT_EQ(c.clusters[0].begin, 0u);
  EXPECT_EQ(c.clusters[0].end, 20u);
  EXPECT_EQ(c.clusters[1].begin, 20u);
  EXPECT_EQ(c.clusters[1].end, 35u);
  EXPECT_EQ(c.clusters[2].begin, 38u);
  EXPECT_EQ(c.clusters[2].size(), 6u);
  EXPECT_EQ(c.dropped_small, 1u);
  EXPECT_EQ(c.dropped_points, 3u);
}

TEST(Clustering, AWallSeenAtAShallowAngleStaysOneCluster) {
  // Wall x = 2 seen from the origin, beams from -60 to +60 degrees: spacing grows with range.
  std::vector<double> r;
  for (int k = 30; k <= 150; ++k) r.push_back(2.0 / std::cos(-kPi / 2 + k * kPi / 180.0));
  std::vector<int> beams;
  for (int k = 30; k <= 150; ++k) beams.push_back(k);
  const ClusteringResult c = cluster_scan(polar(r, beams), ClusteringConfig{});
  ASSERT_EQ(c.clusters.size(), 1u);
  EXPECT_EQ(c.clusters[0].size(), r.size());
}

TEST(Clustering, MissingBeamsSplitWhenTheGapIsLong) {
  std::vector<double> r(12, 4.0);
  std::vector<int> beams = {0, 1, 2, 3, 4, 5, 9, 10, 11, 12, 13, 14};  // 3 beams missing between 5 and 9
  ClusteringConfig c;
  c.max_missing_beams = 2;
  EXPECT_EQ(cluster_scan(polar(r, beams), c).clusters.size(), 2u);
  c.max_missing_beams = 3;
  EXPECT_EQ(cluster_scan(polar(r, beams), c).clusters.size(), 1u);
}

}  // namespace
}  // namespace umbra::scan
