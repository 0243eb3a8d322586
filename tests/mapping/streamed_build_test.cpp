// The map builder fed one frame at a time (FrameFeed, as the mapper streams a log) gives
// the map it gives from the frames in memory, exactly, and frees the scans of the frames
// that are no map frame as it passes them (the synthetic block of map_builder_test: two
// laps, the second mostly revisits the first).
#include <gtest/gtest.h>

#include <random>

#include "mapping/map_builder.hpp"
#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::mapping {
namespace {

struct Drive {
  std::vector<KeyFrame> frames;
  std::vector<GpsObservation> gps;
};

Drive make_drive(unsigned seed, int drive, std::size_t count) {
  const umbra::testing::World world = umbra::testing::city_block_world();
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  umbra::testing::LaserSpec laser;
  laser.range_noise_m = 0.01;
  Drive d;
  Pose2 odometry;
  const std::size_t frames = std::min(count, truth.size());
  for (std::size_t k = 0; k < frames; ++k) {
    if (k > 0) {
      const Pose2 step = truth[k - 1].between(truth[k]);
      odometry = odometry * Pose2(1.02 * step.x + 0.005 * n(rng), 1.02 * step.y + 0.005 * n(rng),
                                  step.heading + deg_to_rad(0.1) * std::hypot(step.x, step.y) + 0.001 * n(rng));
    }
    const double t = 100.0 + static_cast<double>(k);
    const LaserScan scan = umbra::testing::make_scan(world, truth[k], laser, seed + static_cast<unsigned>(k));
    d.frames.push_back({t, odometry, scan::preprocess(scan, SensorMounting{}, scan::PreprocessConfig{}).points, drive});
    if (k < 12 || k + 12 >= frames) {
      GpsObservation g;
      g.timestamp_s = t;
      g.odometry = odometry;
      g.position_m = truth[k].translation() + Eigen::Vector2d(0.02 * n(rng), 0.02 * n(rng));
      g.covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
      g.drive = drive;
      d.gps.push_back(g);
    }
  }
  return d;
}

/// Hands out copies of the frames one at a time and counts the calls.
class CountingFeed : public FrameFeed {
 public:
  explicit CountingFeed(const std::vector<KeyFrame>& frames) : frames_(frames) {}
  bool next(KeyFrame* out) override {
    ++calls;
    if (next_ >= frames_.size()) return false;
    *out = frames_[next_++];
    return true;
  }
  std::size_t calls = 0;

 private:
  const std::vector<KeyFrame>& frames_;
  std::size_t next_ = 0;
};

void expect_same_map(const MappingResult& a, const MappingResult& b) {
  ASSERT_TRUE(a.ok && b.ok) << a.message << " / " << b.message;
  ASSERT_EQ(a.map_frames, b.map_frames);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  ASSERT_EQ(a.covariances.size(), b.covariances.size());
  for (std::size_t k = 0; k < a.poses.size(); ++k) {
    EXPECT_LT(translation_distance(a.poses[k], b.poses[k]), 1e-9) << k;
    EXPECT_LT(heading_distance(a.poses[k], b.poses[k]), 1e-12) << k;
    EXPECT_LT((a.covariances[k] - b.covariances[k]).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
  EXPECT_EQ(a.edges.size(), b.edges.size());
  EXPECT_EQ(a.revisits, b.revisits);
  EXPECT_EQ(a.ghosts, b.ghosts);
}

// One build of each kind (they take a while): the same map, and what the streamed one freed
// (keeping no revisit's scan for the self-check).
TEST(StreamedBuild, GivesTheMapOfTheFramesInMemoryAndFreesTheFramesNotKept) {
  const Drive d = make_drive(17, 0, 100000);
  // The scan adjustment uses the visitors' scans while they are in memory, and this build
  // frees them: the network and its solve are what must agree.
  MappingConfig config;
  config.scan_adjustment.enabled = false;
  const MappingResult in_memory = build_map(d.frames, d.gps, config);
  CountingFeed feed(d.frames);
  StreamLayout layout;
  layout.max_revisit_scans = 0;  // none kept for the self-check
  const MappingResult r = build_map(feed, d.gps, {}, layout, config);
  expect_same_map(in_memory, r);
  // The in-memory build kept every revisit's scan (fewer than 5000) for the self-check.
  ASSERT_EQ(in_memory.revisit_keyframes.size(), in_memory.revisits);
  ASSERT_EQ(in_memory.revisit_frames.size(), in_memory.revisits);
  for (std::size_t s = 0; s < in_memory.revisits; ++s)
    EXPECT_EQ(in_memory.revisit_keyframes[s].scan.points, d.frames[in_memory.revisit_frames[s]].scan.points);
  EXPECT_EQ(in_memory.scans_released, 0u);
  EXPECT_TRUE(r.revisit_keyframes.empty());
  EXPECT_EQ(feed.calls, d.frames.size() + 1);  // every frame once, then the end
  ASSERT_GT(r.revisits, d.frames.size() / 4);
  // Every frame that is no map frame gave its scan back, and only those.
  EXPECT_EQ(r.scans_released, r.revisits);
  std::size_t bytes = 0;
  std::vector<bool> is_map(d.frames.size(), false);
  for (std::size_t k : r.map_frames) is_map[k] = true;
  for (std::size_t k = 0; k < d.frames.size(); ++k)
    if (!is_map[k]) bytes += d.frames[k].scan.size() * 2 * sizeof(Eigen::Vector2d);
  EXPECT_EQ(r.scan_bytes_released, bytes);
  // The map frames with their scans and timestamps, in map frame order.
  ASSERT_EQ(r.frames.size(), r.map_frames.size());
  for (std::size_t s = 0; s < r.frames.size(); ++s) {
    const KeyFrame& want = d.frames[r.map_frames[s]];
    EXPECT_EQ(r.frames[s].timestamp_s, want.timestamp_s);
    ASSERT_EQ(r.frames[s].scan.size(), want.scan.size());
    EXPECT_EQ(r.frames[s].scan.points, want.scan.points);
  }
}

TEST(StreamedBuild, WithoutTheBudgetEveryFrameIsKept) {
  const Drive d = make_drive(17, 0, 230);
  MappingConfig all;
  all.budget.enabled = false;
  CountingFeed feed(d.frames);
  const MappingResult r = build_map(feed, d.gps, {}, StreamLayout{}, all);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.scans_released, 0u);
  EXPECT_EQ(r.frames.size(), d.frames.size());
}

TEST(StreamedBuild, SeveralDrivesOnTheSameTimelineGiveTheSameMap) {
  Drive a = make_drive(17, 0, 230), b = make_drive(29, 1, 230);
  std::vector<KeyFrame> frames = a.frames;
  frames.insert(frames.end(), b.frames.begin(), b.frames.end());
  std::vector<GpsObservation> gps = a.gps;
  gps.insert(gps.end(), b.gps.begin(), b.gps.end());
  MappingConfig config;
  const MappingResult in_memory = build_map(frames, gps, {}, config);
  StreamLayout layout;
  layout.drives = 2;
  layout.timeline = make_timeline(frames, gps, 2, timeline_gap_s(config.gps));
  CountingFeed feed(frames);
  const MappingResult streamed = build_map(feed, gps, {}, layout, config);
  expect_same_map(in_memory, streamed);
  ASSERT_EQ(streamed.frames.size(), streamed.map_frames.size());
  for (std::size_t s = 0; s < streamed.frames.size(); ++s)  // their own time, not the timeline's
    EXPECT_EQ(streamed.frames[s].timestamp_s, frames[streamed.map_frames[s]].timestamp_s);
}

TEST(StreamedBuild, AFeedThatBreaksTheLayoutIsAnError) {
  Drive d = make_drive(17, 0, 40);
  std::swap(d.frames[20], d.frames[21]);  // time goes back
  CountingFeed feed(d.frames);
  const MappingResult r = build_map(feed, d.gps, {}, StreamLayout{}, MappingConfig{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("does not increase"), std::string::npos) << r.message;
  EXPECT_EQ(feed.calls, 22u);  // it stopped there
}

}  // namespace
}  // namespace umbra::mapping
