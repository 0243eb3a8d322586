// The widening search schedule of the recovery and its anchor geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "localization/recovery.hpp"

namespace umbra::localization {
namespace {

TEST(RecoverySchedule, WidensToTheFullCircleInPartsNearestFirst) {
  RecoveryConfig c;
  c.start_translation_m = 1.0;
  c.start_rotation_rad = 0.25;
  c.growth = 2.0;
  c.max_translation_m = 8.0;
  c.max_rotation_rad = kPi;
  c.max_rotation_per_search_rad = 0.5;
  const auto s = recovery_schedule(c);
  // Rounds: (1, 0.25) x1, (2, 0.5) x1, (4, 1.0) x2, (8, 2.0) x4, (8, pi) x7.
  ASSERT_EQ(s.size(), 15u);
  EXPECT_NEAR(s[0].window.translation_m, 1.0, 1e-12);
  EXPECT_NEAR(s[0].window.rotation_rad, 0.25, 1e-12);
  EXPECT_NEAR(s[0].heading_offset_rad, 0.0, 1e-12);
  EXPECT_NEAR(s[1].window.rotation_rad, 0.5, 1e-12);
  EXPECT_EQ(s[2].round, 2);
  EXPECT_NEAR(std::abs(s[2].heading_offset_rad), 0.5, 1e-12);
  EXPECT_NEAR(s[2].heading_offset_rad + s[3].heading_offset_rad, 0.0, 1e-12);
  EXPECT_NEAR(s[4].window.translation_m, 8.0, 1e-12);
  // The last round covers [-pi, pi] without gaps, parts nearest the prediction first.
  double covered = 0.0, last_abs = 0.0;
  for (std::size_t k = 8; k < s.size(); ++k) {
    EXPECT_EQ(s[k].round, 4);
    EXPECT_LE(s[k].window.rotation_rad, 0.5 + 1e-12);
    EXPECT_GE(std::abs(s[k].heading_offset_rad) + 1e-12, last_abs);
    last_abs = std::abs(s[k].heading_offset_rad);
    covered += 2.0 * s[k].window.rotation_rad;
  }
  EXPECT_NEAR(covered, 2.0 * kPi, 1e-9);
  EXPECT_NEAR(s[8].heading_offset_rad, 0.0, 1e-12);
}

TEST(RecoverySchedule, RepeatsTheWidestRound) {
  RecoveryConfig c;
  c.probe_prediction = false;  // the schedule alone
  Recovery r(c);
  const std::size_t n = r.schedule().size();
  const int last_round = r.schedule().back().round;
  std::size_t first_of_last = 0;
  while (r.schedule()[first_of_last].round != last_round) ++first_of_last;
  // Steps without a scan do nothing; with an empty map cloud the schedule still advances.
  MapCloud empty;
  ScanPoints scan;
  scan.points = {{1.0, 0.0}};
  scan.normals = {{-1.0, 0.0}};
  Map map;
  map.frames.push_back({});
  map.frames[0].scan = scan;
  const MapMatcher matcher(map, MapMatcherConfig{});
  SearchGrid grid;
  for (std::size_t k = 0; k < n + 3; ++k) {
    const RecoveryAttempt a = r.step(matcher, empty, &grid, scan, registration::IcpPrior{});
    EXPECT_FALSE(a.searched);  // no map points around
  }
  EXPECT_EQ(r.position(), first_of_last + 3);
  r.reset();
  EXPECT_EQ(r.position(), 0u);
}

TEST(RecoverySchedule, HeadingHypothesesTurnThePathAboutTheAnchor) {
  // 10 m driven east from the anchor; a heading error of +90 degrees at the anchor
  // puts the vehicle 10 m north of it instead, heading north.
  const Pose2 anchor(5.0, 5.0, 0.0);
  const Pose2 predicted(15.0, 5.0, 0.0);
  const Pose2 c = search_centre(anchor, predicted, kPi / 2);
  EXPECT_NEAR(c.x, 5.0, 1e-12);
  EXPECT_NEAR(c.y, 15.0, 1e-12);
  EXPECT_NEAR(c.heading, kPi / 2, 1e-12);
  const Pose2 same = search_centre(anchor, predicted, 0.0);
  EXPECT_LT(translation_distance(same, predicted), 1e-12);
}

}  // namespace
}  // namespace umbra::localization
