// Several drives, one map (issue 11) on the synthetic city block: two drives of the same
// place, each with its own odometry frame, clock and GPS windows, become one map whose
// frames of both drives lie on the truth; drives that share no place are an error naming
// them (or, with GPS on both, a map in two parts); a map updated with a second drive, its
// first drive's frames held by pose priors of their covariance, matches mapping both
// drives together within the frames' own sigmas.
#include <gtest/gtest.h>

#include <random>

#include "mapping/drives.hpp"
#include "mapping/map_builder.hpp"
#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::mapping {
namespace {

using umbra::testing::World;

struct DriveSpec {
  int drive = 0;
  unsigned seed = 17;
  double scale = 1.02;                 ///< odometry scale error
  Pose2 odometry_start;                ///< the odometry frame: odometry pose at the first frame
  Eigen::Vector2d world_shift = Eigen::Vector2d::Zero();  ///< the place: the block moved by this
  bool gps = true;                     ///< fixes at the entry and the exit
  double t0_s = 100.0;
  std::size_t poses = 230;  ///< of the two laps: once round and 50 m again
};

struct Drive {
  std::vector<KeyFrame> frames;
  std::vector<GpsObservation> gps;
  std::vector<Pose2> truth;
};

World shifted(World w, const Eigen::Vector2d& d) {
  for (auto& s : w.segments) s.a += d, s.b += d;
  for (auto& c : w.circles) c.c += d;
  return w;
}

Drive make_drive(const DriveSpec& spec) {
  const World world = shifted(umbra::testing::city_block_world(), spec.world_shift);
  Drive d;
  const std::vector<Pose2> path = umbra::testing::two_laps_around_the_block();
  for (std::size_t k = 0; k < path.size() && k < spec.poses; ++k)
    d.truth.push_back(Pose2(path[k].x + spec.world_shift.x(), path[k].y + spec.world_shift.y(), path[k].heading));
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> n(0.0, 1.0);
  umbra::testing::LaserSpec laser;
  laser.range_noise_m = 0.01;
  Pose2 odometry = spec.odometry_start;
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    if (k > 0) {
      const Pose2 step = d.truth[k - 1].between(d.truth[k]);
      const double len = std::hypot(step.x, step.y);
      odometry = odometry * Pose2(spec.scale * step.x + 0.005 * n(rng), spec.scale * step.y + 0.005 * n(rng),
                                  step.heading + deg_to_rad(0.1) * len + 0.001 * n(rng));
    }
    const double t = spec.t0_s + static_cast<double>(k);
    const LaserScan scan = umbra::testing::make_scan(world, d.truth[k], laser, spec.seed * 1000u + static_cast<unsigned>(k));
    d.frames.push_back(
        {t, odometry, scan::preprocess(scan, SensorMounting{}, scan::PreprocessConfig{}).points, spec.drive});
    if (spec.gps && (k < 12 || k + 12 >= d.truth.size())) {
      GpsObservation g;
      g.timestamp_s = t;
      g.odometry = odometry;
      g.position_m = d.truth[k].translation() + Eigen::Vector2d(0.02 * n(rng), 0.02 * n(rng));
      g.covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
      g.drive = spec.drive;
      d.gps.push_back(g);
    }
  }
  return d;
}

/// The drives one after the other.
Drive join(const std::vector<Drive>& drives) {
  Drive all;
  for (const Drive& d : drives) {
    all.frames.insert(all.frames.end(), d.frames.begin(), d.frames.end());
    all.gps.insert(all.gps.end(), d.gps.begin(), d.gps.end());
    all.truth.insert(all.truth.end(), d.truth.begin(), d.truth.end());
  }
  return all;
}

double rmse(const std::vector<Pose2>& a, const std::vector<Pose2>& b, std::size_t from, std::size_t to) {
  double s = 0.0;
  for (std::size_t k = from; k < to; ++k) s += std::pow(translation_distance(a[k], b[k]), 2);
  return std::sqrt(s / static_cast<double>(to - from));
}

DriveSpec second_drive() {
  DriveSpec b;
  b.drive = 1;
  b.seed = 29;
  b.scale = 0.985;
  b.odometry_start = Pose2(-40.0, 25.0, 2.0);  // another odometry frame
  return b;  // and the same clock: both start at 100 s
}

// Every frame a map frame: these tests compare the drives frame by frame (the frame
// budget's revisits of the second drive are tested in map_builder_test.cpp).
MappingConfig every_frame() {
  MappingConfig c;
  c.budget.enabled = false;
  return c;
}

TEST(Drives, LayoutNeedsDrivesInOrderAndTimeWithinEach) {
  std::vector<KeyFrame> f = {{1.0, {}, {}, 0}, {2.0, {}, {}, 0}, {1.0, {}, {}, 1}, {1.5, {}, {}, 1}};
  DriveLayout l = drive_layout(f);
  ASSERT_TRUE(l.ok) << l.message;
  ASSERT_EQ(l.spans.size(), 2u);
  EXPECT_EQ(l.spans[1].begin, 2);
  EXPECT_EQ(l.spans[1].end, 4);
  f[3].timestamp_s = 0.5;
  EXPECT_FALSE(drive_layout(f).ok);
  f[3] = {3.0, {}, {}, 2};
  f[2].drive = 2;  // drive 1 missing
  EXPECT_FALSE(drive_layout(f).ok);
  EXPECT_EQ(name_drives({1, 3, 4}), "drives 1, 3 and 4");
  EXPECT_EQ(name_drives({2}), "drive 2");
}

TEST(Drives, TimelineSeparatesDrivesThatRanAtTheSameTime) {
  const std::vector<KeyFrame> f = {{100.0, {}, {}, 0}, {160.0, {}, {}, 0}, {90.0, {}, {}, 1}, {150.0, {}, {}, 1}};
  GpsObservation g;
  g.timestamp_s = 170.0, g.drive = 0;
  const DriveTimeline t = make_timeline(f, {g}, 2, 500.0);
  EXPECT_DOUBLE_EQ(t.shift(0), 0.0);
  EXPECT_DOUBLE_EQ(t.shift(1), 170.0 + 500.0 - 90.0);
  const std::vector<KeyFrame> on = on_timeline(f, t);
  EXPECT_DOUBLE_EQ(on[2].timestamp_s, 670.0);
}

TEST(Drives, TwoDrivesOfOnePlaceMakeOneMapOnTheTruth) {
  const Drive a = make_drive({}), b = make_drive(second_drive());
  const Drive all = join({a, b});
  const MappingResult r = build_map(all.frames, all.gps, {}, every_frame());
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.poses.size(), all.frames.size());
  const std::size_t na = a.frames.size();
  EXPECT_GT(rmse(r.initial_poses, all.truth, na, all.frames.size()), 1.0);  // drive 1's dead reckoning is off
  EXPECT_LT(rmse(r.poses, all.truth, 0, na), 0.05);
  EXPECT_LT(rmse(r.poses, all.truth, na, all.frames.size()), 0.05);
  EXPECT_TRUE(r.drive_parts.connected());
  EXPECT_GT(r.drive_parts.links_between, 20u);  // the loop closer and the dense pass linked them
  ASSERT_EQ(r.drive_alignments.size(), 2u);
  EXPECT_TRUE(r.drive_alignments[1].ok);
  // No odometry and no sequential link from drive 0's last frame to drive 1's first.
  for (const NetworkEdge& e : r.edges) {
    const bool across = (e.from < static_cast<int>(na)) != (e.to < static_cast<int>(na));
    if (!across) continue;
    EXPECT_TRUE(e.kind == NetworkEdge::Kind::kLoop || e.kind == NetworkEdge::Kind::kDense) << e.from << " -> " << e.to;
  }
}

TEST(Drives, OneDriveGivesTheSameMapAsBefore) {
  const Drive a = make_drive({});
  const MappingResult plain = build_map(a.frames, a.gps, MappingConfig{});
  const MappingResult with = build_map(a.frames, a.gps, {}, MappingConfig{});
  ASSERT_TRUE(plain.ok && with.ok);
  for (std::size_t k = 0; k < plain.poses.size(); ++k) {
    EXPECT_EQ(plain.poses[k].x, with.poses[k].x);
    EXPECT_EQ(plain.poses[k].heading, with.poses[k].heading);
  }
  EXPECT_TRUE(with.drive_parts.parts.empty());
}

TEST(Drives, ADriveThatSharesNoPlaceIsAnErrorNamingIt) {
  DriveSpec far = second_drive();
  far.gps = false;
  far.odometry_start = Pose2(3000.0, 3000.0, 0.0);  // no GPS and an odometry frame far from the map
  const Drive all = join({make_drive({}), make_drive(far)});
  const MappingResult r = build_map(all.frames, all.gps, {}, MappingConfig{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("drive 1 shares no place with drive 0"), std::string::npos) << r.message;
  ASSERT_EQ(r.drive_parts.parts.size(), 2u);
  EXPECT_EQ(r.drive_parts.parts[1], std::vector<int>{1});
  EXPECT_EQ(r.drive_parts.links_between, 0u);
}

TEST(Drives, WithGpsOnBothAPlaceApartIsAMapInTwoParts) {
  DriveSpec far = second_drive();
  far.world_shift = Eigen::Vector2d(600.0, 0.0);  // the same kind of block, 600 m east
  const Drive b = make_drive(far);
  const Drive all = join({make_drive({}), b});
  const MappingResult r = build_map(all.frames, all.gps, {}, every_frame());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.drive_parts.parts.size(), 2u);
  EXPECT_TRUE(r.drive_parts.all_anchored());
  const std::size_t na = all.frames.size() - b.frames.size();
  EXPECT_LT(rmse(r.poses, all.truth, na, all.frames.size()), 0.05);
}

TEST(Drives, AnUpdatedMapMatchesMappingBothDrivesTogether) {
  const Drive a = make_drive({}), b = make_drive(second_drive());
  const Drive all = join({a, b});
  const MappingResult joint = build_map(all.frames, all.gps, {}, every_frame());
  const MappingResult first = build_map(a.frames, a.gps, every_frame());
  ASSERT_TRUE(joint.ok && first.ok);
  // The first map as an update would load it: its poses as the frames' odometry, held by priors.
  std::vector<KeyFrame> frames;
  std::vector<FramePrior> priors;
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    frames.push_back({a.frames[k].timestamp_s, first.poses[k], a.frames[k].scan, 0});
    // As mapper --update does: the marginal spread over the drive's frames (map_update.hpp).
    const double n = static_cast<double>(a.frames.size());
    priors.push_back({static_cast<int>(k), first.poses[k], prior_covariance(n * first.covariances[k], 0.005, 1e-3)});
  }
  frames.insert(frames.end(), b.frames.begin(), b.frames.end());
  const MappingResult updated = build_map(frames, b.gps, priors, every_frame());
  ASSERT_TRUE(updated.ok) << updated.message;
  ASSERT_EQ(updated.poses.size(), joint.poses.size());
  std::size_t within = 0;
  for (std::size_t k = 0; k < joint.poses.size(); ++k) {
    const Eigen::Matrix3d& c = updated.covariances[k];
    const double sigma = std::sqrt(c(0, 0) + c(1, 1));
    within += translation_distance(updated.poses[k], joint.poses[k]) <= 3.0 * sigma;
  }
  EXPECT_GE(static_cast<double>(within), 0.95 * static_cast<double>(joint.poses.size()))
      << within << " of " << joint.poses.size();
  EXPECT_LT(rmse(updated.poses, all.truth, a.frames.size(), all.frames.size()), 0.05);
  EXPECT_GT(updated.drive_parts.links_between, 20u);
}

// With the frame budget the second drive only revisits the first one's places, so the map
// holds no frame of it; every frame's final pose still comes back with its drive and own
// time, so that the second drive can be scored on its own.
TEST(Drives, EveryFrameOfADriveThatOnlyRevisitsHasItsFinalPose) {
  const Drive a = make_drive({}), b = make_drive(second_drive());
  const Drive all = join({a, b});
  const MappingResult r = build_map(all.frames, all.gps, {}, MappingConfig{});
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.every_frame.size(), all.frames.size());
  std::size_t map_frames = 0, of_b = 0;
  std::vector<Pose2> poses;
  for (std::size_t k = 0; k < all.frames.size(); ++k) {
    const FinalFramePose& f = r.every_frame[k];
    EXPECT_EQ(f.drive, all.frames[k].drive);
    EXPECT_EQ(f.timestamp_s, all.frames[k].timestamp_s);  // its own time, not the timeline's
    map_frames += f.map_frame;
    of_b += f.map_frame && f.drive == 1;
    poses.push_back(f.pose);
  }
  EXPECT_EQ(map_frames, r.map_frames.size());
  EXPECT_LT(of_b, b.frames.size() / 4);  // drive 1 mostly revisits
  for (std::size_t s = 0; s < r.map_frames.size(); ++s)  // a map frame's pose is the map's
    EXPECT_EQ(r.every_frame[r.map_frames[s]].pose.x, r.poses[s].x);
  const std::size_t na = a.frames.size();
  EXPECT_LT(rmse(poses, all.truth, 0, na), 0.05);
  EXPECT_LT(rmse(poses, all.truth, na, all.frames.size()), 0.05);  // drive 1's revisits are on the truth too
}

// An updated map can hold a drive with no frames (all of them only revisited): the frames
// skip its number when the layout names it frameless, and it is no part apart.
TEST(Drives, ADriveWithoutFramesIsSkippedWhenTheLayoutNamesIt) {
  DriveSpec later = second_drive();
  later.drive = 2;
  const Drive all = join({make_drive({}), make_drive(later)});
  StreamLayout layout;
  layout.drives = 3;
  layout.timeline = make_timeline(all.frames, all.gps, 3, timeline_gap_s(GpsAnchorConfig{}));
  VectorFeed unnamed(all.frames);
  const MappingResult bad = build_map(unnamed, all.gps, {}, layout, every_frame());
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("follows drive 0"), std::string::npos) << bad.message;
  layout.frameless_drives = {1};
  VectorFeed named(all.frames);
  const MappingResult r = build_map(named, all.gps, {}, layout, every_frame());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.drive_parts.connected());
  ASSERT_EQ(r.drive_parts.parts.size(), 1u);
  EXPECT_EQ(r.drive_parts.parts[0], (std::vector<int>{0, 2}));
  EXPECT_LT(rmse(r.poses, all.truth, 0, all.frames.size()), 0.05);
}

}  // namespace
}  // namespace umbra::mapping
