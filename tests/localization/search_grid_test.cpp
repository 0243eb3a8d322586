// The searches spread over scans (latency, issues 8 and 9): the map grid kept between
// scans (search_grid.hpp), a search in it finding what the one-shot search finds, one
// piece of the heading search per scan, the recovery's probe of the prediction; and the
// guard against a single frame's far-out match in a direction the prediction leaves wide
// (the tunnel's along-axis 3 sigma).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "localization/heading_search.hpp"
#include "localization/localizer.hpp"
#include "localization/recovery.hpp"
#include "localization/search_grid.hpp"
#include "loc_fixture.hpp"
#include "registration/correlative_matcher.hpp"
#include "scan/preprocess.hpp"

namespace umbra::localization {
namespace {

// Three walls of a room, points every 5 cm (map frame).
ScanPoints room() {
  ScanPoints p;
  for (double x = -6.0; x <= 6.0; x += 0.05) p.points.emplace_back(x, 4.0);
  for (double y = -3.0; y <= 4.0; y += 0.05) p.points.emplace_back(-6.0, y), p.points.emplace_back(6.0, y);
  for (double x = 1.0; x <= 3.0; x += 0.05) p.points.emplace_back(x, -1.0);  // a box breaks the symmetry
  return p;
}

TEST(SearchGrid, CoversTheDiskItWasBuiltForAndFindsWhatTheOneShotSearchFinds) {
  Map map;
  map.frames.push_back({});
  map.frames[0].scan = room();
  const MapCloud cloud(map, 0.05);
  registration::CorrelativeConfig c = {0.10, 0.15, 5, 20.0, 200, 0.6};
  SearchGrid grid;
  grid.reserve(10.0, c);
  EXPECT_FALSE(grid.built());
  EXPECT_FALSE(grid.covers({0.0, 0.0}, 1.0));
  grid.build(cloud, {0.0, 0.0}, 8.0, 2.0, c);
  ASSERT_TRUE(grid.built());
  EXPECT_GT(grid.points(), 400u);
  // Built to the reserved radius (10 m > 8 + 2): a 7 m disk 3 m off still fits, 8 m does not.
  EXPECT_TRUE(grid.covers({3.0, 0.0}, 7.0));
  EXPECT_FALSE(grid.covers({3.0, 0.0}, 7.5));
  // The robot at (0.4, -0.3, 0.05) sees the room; both searches from the origin find it.
  const Pose2 truth(0.4, -0.3, 0.05);
  ScanPoints scan;
  for (const auto& p : room().points) scan.points.push_back(truth.inverse().transform(p));
  const registration::SearchWindow window{1.0, 0.2};
  const registration::CorrelativeResult once = registration::correlative_match(room(), scan, Pose2(), window, c);
  const registration::CorrelativeResult kept = registration::correlative_match(grid.grid(), scan, Pose2(), window, c);
  ASSERT_TRUE(once.found);
  ASSERT_TRUE(kept.found);
  EXPECT_LT(translation_distance(kept.pose, truth), 0.11);
  EXPECT_LT(std::abs(angle_diff(kept.pose.heading, truth.heading)), 0.02);
  EXPECT_LT(translation_distance(kept.pose, once.pose), 0.11);
  EXPECT_GT(kept.score, 0.9);
}

TEST(GuardNewDirections, LeavesOutASingleFramesFarMatchWhereThePredictionIsWide) {
  LocalizerConfig c;
  MapMatch m;
  m.verified = true;
  m.frames_fused = 1;
  m.pose = Pose2(11.0, 5.0, 0.0);  // 1 m along x from the prediction, 2.0 of its sigmas
  const Pose2 prediction(10.0, 5.0, 0.0);
  const Eigen::Matrix3d noise = Eigen::Vector3d(1e-4, 4e-4, 1e-6).asDiagonal();
  const Eigen::Matrix3d wide_x = Eigen::Vector3d(0.45 * 0.45, 0.01 * 0.01, 1e-4).asDiagonal();
  const double unobserved2 = c.matcher.unobserved_sigma_m * c.matcher.unobserved_sigma_m;
  const Eigen::Matrix3d g = guard_new_directions(m, noise, prediction, wide_x, c);
  EXPECT_GT(g(0, 0), unobserved2);               // x left out ...
  EXPECT_NEAR(g(1, 1), noise(1, 1), 1e-15);      // ... y and heading as they were
  EXPECT_NEAR(g(2, 2), noise(2, 2), 1e-15);
  EXPECT_NEAR(g(0, 1), 0.0, 1e-12);
  // Two agreeing frames, a narrow prediction, or a match near the prediction: unchanged.
  MapMatch two = m;
  two.frames_fused = 2;
  EXPECT_LT((guard_new_directions(two, noise, prediction, wide_x, c) - noise).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::Matrix3d narrow = Eigen::Vector3d(0.2 * 0.2, 0.01 * 0.01, 1e-4).asDiagonal();
  EXPECT_LT((guard_new_directions(m, noise, prediction, narrow, c) - noise).cwiseAbs().maxCoeff(), 1e-15);
  MapMatch near = m;
  near.pose = Pose2(10.8, 5.0, 0.0);  // 1.8 sigmas
  EXPECT_LT((guard_new_directions(near, noise, prediction, wide_x, c) - noise).cwiseAbs().maxCoeff(), 1e-15);
  // A direction the match leaves unconstrained stays as it was.
  const Eigen::Matrix3d open_x = Eigen::Vector3d(4.0 * unobserved2, 4e-4, 1e-6).asDiagonal();
  EXPECT_LT((guard_new_directions(m, open_x, prediction, wide_x, c) - open_x).cwiseAbs().maxCoeff(), 1e-9);
}

class SpreadSearch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new testing::World(loctest::loop_world());
    map_ = new Map(loctest::make_map(*world_, loctest::polyline_path(loctest::loop_corners(), 1.0)));
    drive_ = new loctest::SimDrive(
        loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 17));
  }
  static void TearDownTestSuite() {
    delete drive_;
    delete map_;
    delete world_;
  }
  static ScanPoints points(std::size_t k) {
    return scan::preprocess(drive_->scans[k], map_->mounting, scan::PreprocessConfig{}).points;
  }
  static testing::World* world_;
  static Map* map_;
  static loctest::SimDrive* drive_;
};
testing::World* SpreadSearch::world_ = nullptr;
Map* SpreadSearch::map_ = nullptr;
loctest::SimDrive* SpreadSearch::drive_ = nullptr;

TEST_F(SpreadSearch, HeadingSearchDoesOnePieceAScan) {
  const LocalizerConfig lc;
  const MapMatcher matcher(*map_, lc.matcher);
  const MapCloud cloud(*map_, lc.recovery.cloud_cell_m);
  SearchGrid grid;
  HeadingSearch hs(lc.heading_search, lc.recovery);
  hs.set_anchor(drive_->truth[0].translation(), 0.1, drive_->odometry[0]);
  bool pending = false, recovered = false;
  int builds = 0;
  for (std::size_t k = 0; k < 12 && !recovered; ++k) {
    const HeadingSearchStep s = hs.step(matcher, cloud, &grid, points(k), drive_->odometry[k]);
    // One piece a scan; a cheap search verifies its hit at once, a costly one on the next scan.
    const bool at_once = s.searched && s.verified_hit;
    EXPECT_LE(int(s.built_grid) + int(s.searched) + int(s.verified_hit && !at_once), 1) << k;
    if (at_once) {
      EXPECT_LE(s.search.evaluated, static_cast<long>(lc.recovery.verify_at_once_max_evaluations)) << k;
    }
    if (k == 0) {
      EXPECT_TRUE(s.built_grid);
    }
    builds += s.built_grid;
    EXPECT_EQ(s.verified_hit && !s.searched, pending) << k;
    pending = s.searched && s.found && !s.verified_hit;
    if (s.verified_hit && s.recovered) {
      recovered = true;
      EXPECT_LT(translation_distance(s.match.pose, drive_->truth[k]), 0.3) << k;
      EXPECT_LT(std::abs(angle_diff(s.match.pose.heading, drive_->truth[k].heading)), 0.05) << k;
    }
  }
  EXPECT_TRUE(recovered);
  EXPECT_EQ(builds, 1);  // the grid about the anchor served every part
}

TEST_F(SpreadSearch, RecoveryProbesThePredictionFirst) {
  const LocalizerConfig lc;
  const MapMatcher matcher(*map_, lc.matcher);
  const MapCloud cloud(*map_, lc.recovery.cloud_cell_m);
  SearchGrid grid;
  Recovery r(lc.recovery);
  registration::IcpPrior at;
  at.guess = drive_->truth[0].compose(Pose2(0.1, -0.05, 0.01));
  const RecoveryAttempt a = r.step(matcher, cloud, &grid, points(0), at);
  EXPECT_TRUE(a.verified_hit);
  EXPECT_FALSE(a.searched);
  EXPECT_FALSE(a.built_grid);
  ASSERT_TRUE(a.recovered);
  EXPECT_LT(translation_distance(a.match.pose, drive_->truth[0]), 0.05);
  EXPECT_EQ(r.position(), 0u);  // the schedule has not moved
  // 3 m off, the probe fails; the next step builds the grid, the one after searches.
  r.reset();
  at.guess = drive_->truth[1].compose(Pose2(3.0, 0.0, 0.0));
  EXPECT_FALSE(r.step(matcher, cloud, &grid, points(1), at).recovered);
  const RecoveryAttempt b = r.step(matcher, cloud, &grid, points(1), at);
  EXPECT_TRUE(b.built_grid);
  EXPECT_FALSE(b.searched);
  const RecoveryAttempt c = r.step(matcher, cloud, &grid, points(1), at);
  EXPECT_FALSE(c.built_grid);
  EXPECT_TRUE(c.searched);
}

// The map-wide search's way of searching a centre (map_wide_search.cpp): the whole circle
// as one part, in slices over scans. This loop world is near-symmetric under a half turn,
// so more than one slice finds a candidate above the minimum score: the part's best is
// the one verified, after its last slice, and it is the true pose.
TEST_F(SpreadSearch, BestOfPartVerifiesThePartsBestSliceAfterItsLast) {
  const std::size_t kAt = 70;  // heading north: the slice of the south-facing, turned place comes first
  const LocalizerConfig lc;
  const MapMatcher matcher(*map_, lc.matcher);
  const MapCloud cloud(*map_, lc.recovery.cloud_cell_m);
  HeadingSearchConfig c = lc.heading_search;
  c.part_half_width_rad = 3.2;  // one part
  c.max_candidates_per_scan = 2000;  // ... in several slices
  c.best_of_part = true;
  RecoveryConfig rc = lc.recovery;
  rc.correlative.min_score = 0.3;  // the half-turned place scores too
  HeadingSearch hs(c, rc);
  ASSERT_EQ(hs.parts(), 1);
  SearchGrid grid;
  hs.set_anchor(drive_->truth[kAt].translation(), 0.1, drive_->odometry[kAt]);
  const Pose2 still = drive_->odometry[kAt];  // the robot stands: every slice sees scan kAt
  std::vector<registration::CorrelativeResult> slices;
  HeadingSearchStep verified;
  for (int k = 0; k < 40 && !verified.verified_hit; ++k) {
    const HeadingSearchStep s = hs.step(matcher, cloud, &grid, points(kAt), still);
    if (s.verified_hit) verified = s;
    else if (s.searched) slices.push_back(s.search);
  }
  ASSERT_TRUE(verified.verified_hit);
  ASSERT_GE(slices.size(), 3u);
  int found = 0;
  const registration::CorrelativeResult* best = nullptr;
  for (const auto& r : slices)
    if (r.found && (found++, !best || r.score > best->score)) best = &r;
  ASSERT_NE(best, nullptr);
  EXPECT_GE(found, 2) << "one slice alone looks like the place: the test cannot tell best from first";
  EXPECT_NEAR(verified.search.score, best->score, 1e-12);
  EXPECT_LT(translation_distance(verified.search.pose, best->pose), 1e-12);
  ASSERT_TRUE(verified.recovered);
  EXPECT_LT(translation_distance(verified.match.pose, drive_->truth[kAt]), 0.3);
  EXPECT_LT(std::abs(angle_diff(verified.match.pose.heading, drive_->truth[kAt].heading)), 0.05);
  EXPECT_TRUE(hs.swept());
  // With a runner-up ratio below the turned place's share of the best (0.46 / 0.94), the
  // part is ambiguous across its slices: no hit is verified, and the circle is swept.
  rc.correlative.distinct_ratio = 0.45;
  HeadingSearch strict(c, rc);
  strict.set_anchor(drive_->truth[kAt].translation(), 0.1, drive_->odometry[kAt]);
  bool any = false, ambiguous = false;
  for (int k = 0; k < 40 && !strict.swept(); ++k) {
    const HeadingSearchStep s = strict.step(matcher, cloud, &grid, points(kAt), still);
    any = any || s.verified_hit;
    ambiguous = ambiguous || s.search.ambiguous;
  }
  EXPECT_TRUE(strict.swept());
  EXPECT_FALSE(any);
  EXPECT_TRUE(ambiguous);
}

}  // namespace
}  // namespace umbra::localization
