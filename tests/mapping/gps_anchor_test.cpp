#include <gtest/gtest.h>

#include "mapping/gps_anchor.hpp"
#include "optimization/lu_milios.hpp"

namespace umbra::mapping {
namespace {

// A drive along a gentle curve in the odometry frame; the map frame is rotated and shifted.
const Pose2 kOdometryToMap(120.0, -40.0, 0.7);

Pose2 odometry_at(double t) { return Pose2(2.0 * t, 0.02 * t * t, 0.02 * t); }

std::vector<GpsObservation> fixes(double t0, double t1, double step = 1.0) {
  std::vector<GpsObservation> out;
  for (double t = t0; t <= t1 + 1e-9; t += step) {
    GpsObservation g;
    g.timestamp_s = t;
    g.odometry = odometry_at(t);
    g.position_m = (kOdometryToMap * g.odometry).translation();
    g.covariance = Eigen::Matrix2d::Identity() * 1e-4;
    out.push_back(g);
  }
  return out;
}

std::vector<KeyFrame> frames(double t0, double t1, double step) {
  std::vector<KeyFrame> out;
  for (double t = t0; t <= t1 + 1e-9; t += step) out.push_back({t, odometry_at(t), {}});
  return out;
}

TEST(GpsAnchor, WindowsSplitAtGaps) {
  auto g = fixes(0, 5);
  auto exit = fixes(100, 103);
  g.insert(g.end(), exit.begin(), exit.end());
  const auto w = split_windows(g, 20.0);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].begin, 0u);
  EXPECT_EQ(w[0].end, 6u);
  EXPECT_EQ(w[1].end, 10u);
}

TEST(GpsAnchor, AlignmentRecoversTheOdometryToMapTransform) {
  const auto g = fixes(0, 8);
  const GpsAlignment a = align_odometry(g, {0, g.size()}, GpsAnchorConfig{});
  ASSERT_TRUE(a.ok);
  EXPECT_LT(translation_distance(a.odometry_to_map, kOdometryToMap), 1e-9);
  EXPECT_LT(heading_distance(a.odometry_to_map, kOdometryToMap), 1e-12);
  // Too short a window gives no heading.
  const auto shortg = fixes(0, 0.5, 0.5);
  EXPECT_FALSE(align_odometry(shortg, {0, shortg.size()}, GpsAnchorConfig{}).ok);
}

TEST(GpsAnchor, MultipathJumpsWithNormalQualityAreRejected) {
  auto g = fixes(0, 8);                              // 9 consistent fixes at the entry
  auto exit = fixes(60, 66);                         // 7 at the exit
  g[3].position_m += Eigen::Vector2d(30.0, -12.0);   // multipath: 32 m off
  exit[5].position_m += Eigen::Vector2d(0.0, 11.0);  // 11 m off
  g.insert(g.end(), exit.begin(), exit.end());
  std::size_t rejected = 0;
  const auto kept = reject_gps_outliers(g, GpsAnchorConfig{}, &rejected);
  EXPECT_EQ(rejected, 2u);
  ASSERT_EQ(kept.size(), g.size() - 2);
  for (const auto& k : kept) EXPECT_LT((k.position_m - (kOdometryToMap * k.odometry).translation()).norm(), 1e-6);
  // Clean fixes are all kept, as is a window of a single fix.
  auto clean = fixes(0, 8);
  clean.push_back(fixes(50, 50).front());
  EXPECT_EQ(reject_gps_outliers(clean, GpsAnchorConfig{}, &rejected).size(), clean.size());
  EXPECT_EQ(rejected, 0u);
}

TEST(GpsAnchor, NearestFrameInTime) {
  const auto f = frames(0, 10, 2);
  EXPECT_EQ(nearest_frame(f, 4.9, 2.5), 2);
  EXPECT_EQ(nearest_frame(f, 5.1, 2.5), 3);
  EXPECT_EQ(nearest_frame(f, -3.0, 2.5), -1);
  EXPECT_EQ(nearest_frame(f, 13.0, 2.5), -1);
}

// Every mode's constraints are satisfied exactly by the true map poses.
class GpsModes : public ::testing::TestWithParam<const char*> {};

TEST_P(GpsModes, TruePosesSatisfyTheConstraints) {
  auto g = fixes(0, 8);
  auto exit = fixes(60, 68);
  g.insert(g.end(), exit.begin(), exit.end());
  const auto f = frames(0, 68, 2);
  GpsAnchorConfig c;
  c.mode = GetParam();
  optimization::PoseGraph graph;
  for (const auto& k : f) graph.add_node(kOdometryToMap * k.odometry);
  const GpsConstraintStats s = add_gps_constraints(f, g, c, f.size(), &graph);
  EXPECT_EQ(s.windows, 2u);
  EXPECT_EQ(s.fixes_used, g.size());
  for (const auto& p : graph.positions)
    EXPECT_LT(optimization::residual(p, graph.initial_poses[static_cast<std::size_t>(p.node)]).norm(), 1e-9);
  for (const auto& p : graph.priors)
    EXPECT_LT(optimization::residual(p, graph.initial_poses[static_cast<std::size_t>(p.node)]).norm(), 1e-9);
  for (const auto& r : graph.relative)
    EXPECT_LT(optimization::residual(r, graph.initial_poses[static_cast<std::size_t>(r.from)],
                                     graph.initial_poses[static_cast<std::size_t>(r.to)])
                  .norm(),
              1e-9);
  const std::string mode = GetParam();
  const std::size_t expected_positions = mode == "fixes" ? g.size() : 0u;
  const std::size_t expected_priors = mode == "poses" ? 2u : mode == "paper" ? 1u : 0u;
  const std::size_t expected_relative = mode == "paper" ? 1u : 0u;
  EXPECT_EQ(graph.positions.size(), expected_positions);
  EXPECT_EQ(graph.priors.size(), expected_priors);
  EXPECT_EQ(graph.relative.size(), expected_relative);
}

INSTANTIATE_TEST_SUITE_P(Modes, GpsModes, ::testing::Values("fixes", "poses", "paper"));

}  // namespace
}  // namespace umbra::mapping
