// The map-wide search of a lost localizer (localization/map_wide_search.hpp): the
// centres' thinning against a brute-force check, and starts far beyond the recovery's
// window in a loop world without symmetry, found only by the map-wide search and
// confirmed on probation before the status says matched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "localization/localizer.hpp"
#include "localization/map_wide_search.hpp"
#include "loc_fixture.hpp"

namespace umbra::localization {
namespace {

using loctest::SimDrive;

Map frames_at(const std::vector<Eigen::Vector2d>& positions) {
  Map m;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    MapFrame f;
    f.id = static_cast<std::uint32_t>(k);
    f.pose = Pose2(positions[k].x(), positions[k].y(), 0.0);
    m.frames.push_back(f);
  }
  return m;
}

TEST(MapWideCentres, EveryFrameIsWithinTheSpacingOfACentreAndNoTwoCentresAreCloser) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::vector<Eigen::Vector2d> positions;
  // A path along x every 0.5 m (its centres every 4 m), then scattered frames.
  for (int k = 0; k <= 80; ++k) positions.emplace_back(0.5 * k, 0.0);
  for (int k = 0; k < 300; ++k) positions.emplace_back(u(rng), u(rng));
  const double s = 4.0;
  const std::vector<Eigen::Vector2d> c = map_wide_centres(frames_at(positions), s);
  // The path's first centres, exactly: frame order, the first one beyond 4 m each time.
  ASSERT_GE(c.size(), 11u);
  for (int k = 0; k <= 10; ++k) EXPECT_LT((c[k] - Eigen::Vector2d(4.0 * k, 0.0)).norm(), 1e-12) << k;
  for (const Eigen::Vector2d& p : positions) {  // brute force: covered
    double nearest = 1e9;
    for (const Eigen::Vector2d& q : c) nearest = std::min(nearest, (p - q).cwiseAbs().maxCoeff());
    EXPECT_LE(nearest, s);
  }
  for (std::size_t i = 0; i < c.size(); ++i)  // ... and thinned
    for (std::size_t j = i + 1; j < c.size(); ++j) EXPECT_GE((c[i] - c[j]).cwiseAbs().maxCoeff(), s) << i << " " << j;
  EXPECT_LT(c.size(), positions.size() / 2);
  EXPECT_TRUE(map_wide_centres(Map{}, s).empty());
}

TEST(MapWideCentres, EachCentreHoldsTheLooksOfTheFramesInItsWindow) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 200; ++k) positions.emplace_back(u(rng), u(rng));
  const Map map = frames_at(positions);
  const std::vector<Eigen::Vector2d> centres = map_wide_centres(map, 4.0);
  const CentreLooks looks = centre_looks(map, centres, 6.0, PlaceDescriptorConfig{});
  ASSERT_EQ(looks.frames.size(), positions.size());
  ASSERT_EQ(looks.of_centre.size(), centres.size());
  for (std::size_t c = 0; c < centres.size(); ++c) {  // brute force: the frames within 6 m on each axis
    std::vector<std::uint32_t> expected;
    for (std::size_t i = 0; i < positions.size(); ++i)
      if ((positions[i] - centres[c]).cwiseAbs().maxCoeff() <= 6.0) expected.push_back(static_cast<std::uint32_t>(i));
    EXPECT_EQ(looks.of_centre[c], expected) << c;
    EXPECT_FALSE(expected.empty()) << c;  // a centre is a frame's position
  }
}

// Frames 10 m apart along x (each its own centre, its window holding no other frame), the
// scan of frame k a ring of points 1 + k m away: the frames look alike only to themselves.
Map ring_frames(int n) {
  Map m;
  for (int k = 0; k < n; ++k) {
    MapFrame f;
    f.id = static_cast<std::uint32_t>(k);
    f.pose = Pose2(10.0 * k, 0.0, 0.0);
    for (int j = 0; j < 90; ++j) {
      const Eigen::Vector2d u(std::cos(0.07 * j), std::sin(0.07 * j));
      f.scan.points.push_back((1.0 + k) * u);
      f.scan.normals.push_back(-u);
    }
    m.frames.push_back(f);
  }
  return m;
}

// The centres the search begins, in order, until `count` have begun (a centre begun again
// right after itself would count once; with these looks it is not).
std::vector<MapWideStep> centres_begun(const Map& map, const MapWideConfig& config, const ScanPoints& scan,
                                       const Pose2& predicted, std::size_t count) {
  const LocalizerConfig lc;
  MapMatcher matcher(map, lc.matcher);
  MapCloud cloud(map, lc.recovery.cloud_cell_m);
  SearchGrid grid;
  std::vector<Eigen::Vector2d> centres = map_wide_centres(map, config.centre_spacing_m);
  CentreLooks looks = centre_looks(map, centres, config.window_m, config.place);
  MapWideSearch search(config, lc.recovery, std::move(centres), std::move(looks));
  std::vector<MapWideStep> out;
  for (int guard = 0; guard < 10000 && out.size() < count; ++guard) {
    const MapWideStep s = search.step(matcher, cloud, &grid, scan, predicted);
    if (out.empty() || s.centre != out.back().centre) out.push_back(s);
  }
  return out;
}

TEST(MapWideOrder, TheBestLookingCentreFirstAndEveryCentreOnceBeforeAnyAgain) {
  const Map map = ring_frames(6);
  const ScanPoints scan = ring_frames(6).frames[3].scan;  // looks like frame 3 (at x = 30 m)
  const Pose2 predicted(0.0, 0.0, 0.0);                   // ... while the prediction is at frame 0
  MapWideConfig by_look;
  by_look.place_share = 1.0;
  const std::vector<MapWideStep> a = centres_begun(map, by_look, scan, predicted, 12);
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(a[0].centre, 3);
  EXPECT_EQ(a[0].ring, -1);
  EXPECT_TRUE(a[1].centre == 2 || a[1].centre == 4) << a[1].centre;  // the next looks: 3 or 5 m rings
  std::vector<int> first(6), second(6);
  for (int k = 0; k < 6; ++k) first[k] = a[k].centre, second[k] = a[k + 6].centre;
  std::sort(first.begin(), first.end());
  std::sort(second.begin(), second.end());
  EXPECT_EQ(first, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(second, (std::vector<int>{0, 1, 2, 3, 4, 5}));

  // Half the turns by look, half ring by ring (nearest the prediction first), neither taking
  // a centre the other has searched.
  MapWideConfig half;
  half.place_share = 0.5;
  const std::vector<MapWideStep> b = centres_begun(map, half, scan, predicted, 6);
  ASSERT_EQ(b.size(), 6u);
  EXPECT_EQ(b[0].centre, 0);
  EXPECT_GE(b[0].ring, 0);
  EXPECT_EQ(b[1].centre, 3);
  EXPECT_EQ(b[1].ring, -1);
  EXPECT_EQ(b[2].centre, 1);
  std::vector<int> all;
  for (const MapWideStep& s : b) all.push_back(s.centre);
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all, (std::vector<int>{0, 1, 2, 3, 4, 5}));

  // Rings only: nearest the prediction first.
  MapWideConfig rings;
  rings.place_share = 0.0;
  const std::vector<MapWideStep> c = centres_begun(map, rings, scan, predicted, 6);
  ASSERT_EQ(c.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(c[static_cast<std::size_t>(k)].centre, k) << k;
}

// A loop without symmetry. (The fixture's loop world is close to symmetric under a half
// turn about its centre: its blocks, notches and pillars map to within a metre or two of
// each other, and a start far off locks onto that turned solution as readily as onto the
// right one, with either search.) The path of loop_corners(0.6) runs around an L-shaped
// block; the outer walls have two bays; boxes of 1-3 m (parked cars, crates) stand at
// seeded random places along the outer walls.
testing::World asymmetric_loop() {
  testing::World w;
  w.add_polygon({{-6, -6}, {8, -6}, {8, -10}, {14, -10}, {14, -6}, {46, -6}, {46, 2}, {50, 2}, {50, 6}, {46, 6},
                 {46, 26}, {-6, 26}});
  w.add_polygon({{6, 6}, {34, 6}, {34, 15}, {22, 15}, {22, 10}, {6, 10}});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(0.0, 1.0), size(1.0, 3.0);
  // Each box against one of the outer walls (south, east, north, west), clear of the path.
  for (int k = 0; k < 24; ++k) {
    const int wall = k % 4;
    const double t = along(rng), a = size(rng), b = size(rng) * 0.6;
    double x0, y0;
    if (wall == 0) x0 = -5.0 + 48.0 * t, y0 = -5.8;
    else if (wall == 1) x0 = 45.8 - b, y0 = -5.0 + 28.0 * t;
    else if (wall == 2) x0 = -5.0 + 48.0 * t, y0 = 25.8 - b;
    else x0 = -5.8, y0 = -5.0 + 28.0 * t;
    const bool along_x = wall % 2 == 0;
    w.add_box(x0, y0, x0 + (along_x ? a : b), y0 + (along_x ? b : a));
  }
  return w;
}

class MapWideWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new testing::World(asymmetric_loop());
    map_ = new Map(loctest::make_map(*world_, loctest::polyline_path(loctest::loop_corners(), 1.0)));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete world_;
  }
  struct Run {
    int first_matched = -1;
    double max_error_after_first_match = 0.0;
    int matched = 0;
    int first_matched_within_30cm = -1;  ///< the first scan matched at the right place
    LocalizerStats stats;
  };
  // Two laps from a start `offset` away from the truth, with a tight start covariance:
  // the localizer believes its wrong start.
  static Run run(const Eigen::Vector2d& offset, const LocalizerConfig& config) {
    const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6, 2), 0.6), 21);
    const Pose2 start(d.truth[0].x + offset.x(), d.truth[0].y + offset.y(), d.truth[0].heading);
    Localizer loc(*map_, config);
    loc.initialize(start, loctest::start_covariance(0.1, 0.02), d.odometry[0]);
    Run out;
    for (std::size_t k = 0; k < d.scans.size(); ++k) {
      const ScanResult r = loc.process(d.scans[k], d.odometry[k]);
      const double e = translation_distance(r.pose, d.truth[k]);
      if (r.status == LocalizationStatus::kMatched) {
        ++out.matched;
        if (e < 0.3 && out.first_matched_within_30cm < 0) out.first_matched_within_30cm = static_cast<int>(k);
        if (out.first_matched < 0) out.first_matched = static_cast<int>(k);
      }
      if (out.first_matched >= 0) out.max_error_after_first_match = std::max(out.max_error_after_first_match, e);
    }
    out.stats = loc.stats();
    return out;
  }
  static testing::World* world_;
  static Map* map_;
};
testing::World* MapWideWorld::world_ = nullptr;
Map* MapWideWorld::map_ = nullptr;

TEST_F(MapWideWorld, AStartFarBeyondTheRecoveryWindowIsFoundByTheMapWideSearch) {
  // 30 m east, and 27 m west-north-west: the dead-reckoned prediction stays that far from
  // the truth, beyond the recovery's +-8 m (16 m with the lever arm) about it.
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(30.0, 0.0), Eigen::Vector2d(-20.0, 18.0)}) {
    const Run r = run(offset, LocalizerConfig{});
    std::printf("start off by %.0f, %.0f m: first matched scan %d, %d of 400 matched, %llu map-wide pieces\n", offset.x(),
                offset.y(), r.first_matched, r.matched, static_cast<unsigned long long>(r.stats.map_wide_searches));
    ASSERT_GE(r.first_matched, 0) << offset.transpose();
    EXPECT_LE(r.first_matched, 150) << offset.transpose();
    EXPECT_GE(r.stats.map_wide_recoveries, 1u) << offset.transpose();
    EXPECT_LT(r.max_error_after_first_match, 0.3) << offset.transpose();
    EXPECT_GT(r.matched, 400 - r.first_matched - 20) << offset.transpose();
    // Without it (after_widest_rounds 0) no scan is matched at the right place within
    // those 150 scans (a wrong one may be: from the first start, the recovery about the
    // prediction found a place 39 m from the truth, and it passed its probation; the
    // right one only on the second lap): the test can fail.
    LocalizerConfig off;
    off.map_wide.after_widest_rounds = 0;
    const Run without = run(offset, off);
    EXPECT_TRUE(without.first_matched_within_30cm < 0 || without.first_matched_within_30cm > 150)
        << offset.transpose() << " " << without.first_matched_within_30cm;
    EXPECT_EQ(without.stats.map_wide_searches, 0u);
  }
}

TEST_F(MapWideWorld, RingsTooThinToReachTheMapStillSearchEveryCentre) {
  // A first ring of 0.1 m growing by 1 % reaches 1.4 m in 256 rings: the centres beyond
  // are searched as one ring, nearest first.
  LocalizerConfig c;
  c.map_wide.first_ring_m = 0.1;
  c.map_wide.ring_growth = 1.01;
  c.map_wide.place_share = 0.0;  // the rings alone
  const Run r = run({30.0, 0.0}, c);
  EXPECT_GT(r.stats.map_wide_searches, 0u);
  EXPECT_GE(r.stats.map_wide_recoveries, 1u);
  EXPECT_GE(r.first_matched_within_30cm, 0);
}

TEST_F(MapWideWorld, AFarMapWideHitIsConfirmedOnItsLongerProbation) {
  // A map-wide hit beyond the recovery's window about the prediction must be confirmed
  // by map_wide.confirm_scans scans (here 8), not fusion.confirm_scans (3), before the
  // status says matched.
  LocalizerConfig c;
  c.map_wide.confirm_scans = 8;
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6, 2), 0.6), 22);
  Localizer loc(*map_, c);
  const Pose2 start(d.truth[0].x + 30.0, d.truth[0].y, d.truth[0].heading);
  loc.initialize(start, loctest::start_covariance(0.1, 0.02), d.odometry[0]);
  std::vector<ScanResult> results;
  for (std::size_t k = 0; k < d.scans.size(); ++k) results.push_back(loc.process(d.scans[k], d.odometry[k]));
  int far_hits = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const ScanResult& r = results[k];
    if (!(r.recovered && r.map_wide)) continue;
    if (translation_distance(r.map_match_pose, r.predicted) <= c.recovery.max_translation_m) continue;
    ++far_hits;
    for (std::size_t j = k; j < std::min(results.size(), k + c.map_wide.confirm_scans); ++j)
      EXPECT_NE(results[j].status, LocalizationStatus::kMatched) << "hit at scan " << k << ", scan " << j;
  }
  EXPECT_GE(far_hits, 1);
  EXPECT_GE(loc.stats().map_wide_recoveries, 1u);
}

}  // namespace
}  // namespace umbra::localization
