// The localizer of Yang et al. 2011, section 4, on a small synthetic world with exact
// truth: tracking, a kidnapped start, an unmapped start, unusable scans, time going
// backwards.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "localization/initialization.hpp"
#include "localization/localizer.hpp"
#include "loc_fixture.hpp"

namespace umbra::localization {
namespace {

using loctest::SimDrive;

class LocalizerWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new testing::World(loctest::loop_world());
    map_ = new Map(loctest::make_map(*world_, loctest::polyline_path(loctest::loop_corners(), 1.0)));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete world_;
  }

  struct Run {
    std::vector<ScanResult> results;
    int first_matched = -1;  ///< index of the first scan with status matched
    double max_error_after_first_match = 0.0;
    double rms_error_matched = 0.0;
    int matched = 0;
  };

  static Run run(Localizer& loc, const SimDrive& d, std::size_t begin = 0) {
    Run out;
    double sum2 = 0.0;
    for (std::size_t k = begin; k < d.scans.size(); ++k) {
      const ScanResult r = loc.process(d.scans[k], d.odometry[k]);
      out.results.push_back(r);
      const double e = translation_distance(r.pose, d.truth[k]);
      if (r.status == LocalizationStatus::kMatched) {
        ++out.matched;
        sum2 += e * e;
        if (out.first_matched < 0) out.first_matched = static_cast<int>(k - begin);
      }
      if (out.first_matched >= 0) out.max_error_after_first_match = std::max(out.max_error_after_first_match, e);
    }
    out.rms_error_matched = out.matched ? std::sqrt(sum2 / out.matched) : 0.0;
    return out;
  }

  static testing::World* world_;
  static Map* map_;
};
testing::World* LocalizerWorld::world_ = nullptr;
Map* LocalizerWorld::map_ = nullptr;

TEST_F(LocalizerWorld, TracksASecondPathThroughTheMap) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6, 2), 0.6), 11);
  Localizer loc(*map_, LocalizerConfig{});
  loc.initialize(d.truth[0], loctest::start_covariance(0.1, 0.02), d.odometry[0]);
  const Run r = run(loc, d);
  ASSERT_EQ(r.results.size(), d.scans.size());
  EXPECT_EQ(r.first_matched, 0);
  EXPECT_GT(r.matched, static_cast<int>(0.95 * d.scans.size()));
  EXPECT_LT(r.rms_error_matched, 0.03);
  EXPECT_LT(r.max_error_after_first_match, 0.10);
  double heading2 = 0.0;
  for (std::size_t k = 0; k < d.scans.size(); ++k) heading2 += std::pow(angle_diff(r.results[k].pose.heading, d.truth[k].heading), 2);
  EXPECT_LT(std::sqrt(heading2 / d.scans.size()), deg_to_rad(0.3));
  EXPECT_EQ(loc.stats().lost, 0u);
  // Dead reckoning alone drifts by metres over the same drive: the map matching matters.
  const Pose2 dr = d.truth[0].compose(d.odometry[0].between(d.odometry.back()));
  EXPECT_GT(translation_distance(dr, d.truth.back()), 1.0);
}

TEST_F(LocalizerWorld, EveryResultCarriesTheMatchAndTheRawMapMatchingPose) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 12);
  Localizer loc(*map_, LocalizerConfig{});
  loc.initialize(d.truth[0], loctest::start_covariance(0.1, 0.02), d.odometry[0]);
  const Run r = run(loc, d);
  int with_match = 0;
  for (const ScanResult& s : r.results) {
    if (s.status != LocalizationStatus::kMatched) continue;
    ++with_match;
    EXPECT_TRUE(s.fused);
    EXPECT_TRUE(s.map_match_valid);
    EXPECT_GE(s.frame_id, 0);
    EXPECT_GT(s.icp_inliers, 20);
    EXPECT_LT(translation_distance(s.map_match_pose, s.pose), 0.1);
    EXPECT_GT(s.covariance(0, 0), 0.0);
  }
  EXPECT_GT(with_match, 100);
}

TEST_F(LocalizerWorld, KidnappedStartIsMatchedWithin20Scans) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 13);
  // Started 5 m and 30 degrees off, in each of eight directions.
  for (int dir = 0; dir < 8; ++dir) {
    const double a = kPi / 4 * dir;
    const double dh = deg_to_rad(dir % 2 == 0 ? 30.0 : -30.0);
    const Pose2 start(d.truth[0].x + 5 * std::cos(a), d.truth[0].y + 5 * std::sin(a), wrap_angle(d.truth[0].heading + dh));
    Localizer loc(*map_, LocalizerConfig{});
    loc.initialize(start, initial_covariance(InitialPoseConfig{}), d.odometry[0]);
    const Run r = run(loc, d);
    ASSERT_GE(r.first_matched, 0) << "direction " << dir;
    EXPECT_LE(r.first_matched, 20) << "direction " << dir;
    const std::size_t k = static_cast<std::size_t>(r.first_matched);
    EXPECT_LT(translation_distance(r.results[k].pose, d.truth[k]), 0.3) << "direction " << dir;
    EXPECT_LT(r.max_error_after_first_match, 0.3) << "direction " << dir;
    // Before the re-acquisition the status never claimed a match.
    for (std::size_t j = 0; j < k; ++j) EXPECT_NE(r.results[j].status, LocalizationStatus::kMatched);
    EXPECT_GE(loc.stats().recoveries, 1u);
  }
}

// One match per scan while tracking (matching.fuse_frames 1) still lets the recovery
// combine the agreeing frames it needs (recovery.min_agreeing_frames): before, the matcher
// stopped at one and no start or re-acquisition was ever confirmed.
TEST_F(LocalizerWorld, KidnappedStartIsMatchedWithOneMatchPerScan) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 13);
  LocalizerConfig config;
  config.matcher.fuse_frames = 1;
  ASSERT_GE(config.recovery.min_agreeing_frames, 2);
  for (int dir = 0; dir < 8; dir += 3) {
    const double a = kPi / 4 * dir;
    const Pose2 start(d.truth[0].x + 5 * std::cos(a), d.truth[0].y + 5 * std::sin(a),
                      wrap_angle(d.truth[0].heading + deg_to_rad(30.0)));
    Localizer loc(*map_, config);
    loc.initialize(start, initial_covariance(InitialPoseConfig{}), d.odometry[0]);
    const Run r = run(loc, d);
    ASSERT_GE(r.first_matched, 0) << "direction " << dir;
    EXPECT_LE(r.first_matched, 20) << "direction " << dir;
    EXPECT_LT(r.max_error_after_first_match, 0.3) << "direction " << dir;
    EXPECT_GT(r.matched, static_cast<int>(0.9 * d.scans.size())) << "direction " << dir;
    // Two agreeing frames confirmed the start; tracking combined one.
    int combined = 0;
    for (const ScanResult& s : r.results) combined += s.frames_fused >= 2;
    EXPECT_GE(combined, 1) << "direction " << dir;
    EXPECT_LT(combined, 10) << "direction " << dir;
  }
}

TEST_F(LocalizerWorld, UnmappedStartCoastsAndReacquiresOnEnteringTheMap) {
  // From 45 m west of the loop along the entry street, then once round the loop.
  std::vector<Eigen::Vector2d> corners = {{-45.0, 0.3}, {0.3, 0.3}};
  for (const auto& c : loctest::loop_corners(0.3)) corners.push_back(c);
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(corners, 0.6), 14);
  Localizer loc(*map_, LocalizerConfig{});
  loc.initialize(d.truth[0], loctest::start_covariance(0.1, 0.01), d.odometry[0]);
  const Run r = run(loc, d);
  // Outside the map: no frame centre within reach, status lost, dead reckoning goes on.
  ASSERT_GT(r.first_matched, 20);
  for (int k = 0; k < 20; ++k) {
    EXPECT_TRUE(r.results[k].outside_map) << k;
    EXPECT_EQ(r.results[k].status, LocalizationStatus::kLost) << k;
    EXPECT_FALSE(r.results[k].fused);
    const Pose2 dr = d.truth[0].compose(d.odometry[0].between(d.odometry[k]));
    // The estimate is dead reckoning (the UKF mean differs from the deterministic path
    // by the second-order effect of the heading uncertainty only).
    EXPECT_LT(translation_distance(r.results[k].pose, dr), 0.01) << k;
  }
  // Coasting grew the uncertainty.
  const auto position_variance = [&](int k) { return r.results[k].covariance.topLeftCorner<2, 2>().trace(); };
  EXPECT_GT(position_variance(20), 2.0 * position_variance(0));
  // Re-acquired soon after the drive entered the mapped loop (x > -6 m) and stays right.
  std::size_t entered = 0;
  while (entered < d.truth.size() && d.truth[entered].x < -6.0) ++entered;
  EXPECT_LE(static_cast<std::size_t>(r.first_matched), entered + 20);
  EXPECT_LT(r.max_error_after_first_match, 0.3);
  int matched_after = 0;
  for (std::size_t k = static_cast<std::size_t>(r.first_matched); k < r.results.size(); ++k)
    matched_after += r.results[k].status == LocalizationStatus::kMatched;
  EXPECT_GT(matched_after, static_cast<int>(0.9 * (r.results.size() - r.first_matched)));
}

TEST_F(LocalizerWorld, UnusableScansOnlyPredict) {
  SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 15);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = 40; k < 45; ++k)
    for (auto& v : d.scans[k].ranges_m) v = nan;                      // all NaN
  for (auto& v : d.scans[46].ranges_m) v = 81.9f;                     // no returns at all
  d.scans[48].ranges_m[100] = nan;                                    // one NaN beam
  Localizer loc(*map_, LocalizerConfig{});
  loc.initialize(d.truth[0], loctest::start_covariance(0.1, 0.02), d.odometry[0]);
  const Run r = run(loc, d);
  for (std::size_t k : {40u, 41u, 42u, 43u, 44u, 46u, 48u}) {
    const ScanResult& s = r.results[k];
    EXPECT_TRUE(s.scan_skipped) << k;
    EXPECT_FALSE(s.fused) << k;
    EXPECT_EQ(s.frame_id, -1) << k;
    EXPECT_EQ(s.status, LocalizationStatus::kOdometry) << k;
    // The filter kept predicting: the estimate moved with the vehicle.
    EXPECT_GT(translation_distance(s.pose, r.results[k - 1].pose), 0.4) << k;
    EXPECT_LT(translation_distance(s.pose, d.truth[k]), 0.1) << k;
  }
  EXPECT_GT(r.results[44].covariance(0, 0) + r.results[44].covariance(1, 1),
            r.results[39].covariance(0, 0) + r.results[39].covariance(1, 1));
  EXPECT_EQ(r.results[45].status, LocalizationStatus::kMatched);
  EXPECT_EQ(loc.stats().skipped, 7u);
  EXPECT_LT(r.rms_error_matched, 0.03);
}

TEST_F(LocalizerWorld, TimeGoingBackwardsDropsTheScanWithoutAJump) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 16);
  Localizer loc(*map_, LocalizerConfig{});
  loc.initialize(d.truth[0], loctest::start_covariance(0.1, 0.02), d.odometry[0]);
  ScanResult last;
  for (std::size_t k = 0; k < 30; ++k) last = loc.process(d.scans[k], d.odometry[k]);
  // A scan from the past (and one repeating the last time), with odometry far away.
  LaserScan old = d.scans[10];
  const Pose2 far(100.0, 100.0, 1.0);
  const ScanResult back = loc.process(old, far);
  EXPECT_TRUE(back.dropped);
  EXPECT_LT(translation_distance(back.pose, last.pose), 1e-12);
  LaserScan same = d.scans[29];
  EXPECT_TRUE(loc.process(same, far).dropped);
  EXPECT_LT(translation_distance(loc.filter().pose(), last.pose), 1e-12);
  EXPECT_EQ(loc.stats().dropped, 2u);
  // The next scan continues from where the estimate was.
  const ScanResult next = loc.process(d.scans[30], d.odometry[30]);
  EXPECT_FALSE(next.dropped);
  EXPECT_LT(translation_distance(next.pose, d.truth[30]), 0.05);
  EXPECT_EQ(next.status, LocalizationStatus::kMatched);
}

// A calibration known exactly (the prior sigmas tiny): the prediction is deterministic.
LocalizerConfig certain_calibration(LocalizerConfig cfg, double scale = 0.0, double bias_rad_per_m = 0.0) {
  cfg.calibration.initial_scale = scale;
  cfg.calibration.scale_sigma = 1e-9;
  cfg.calibration.initial_heading_bias_rad_per_m = bias_rad_per_m;
  cfg.calibration.heading_bias_sigma_rad_per_m = 1e-12;
  cfg.calibration.scale_random_walk_per_sqrt_km = 0.0;
  cfg.calibration.heading_bias_random_walk_rad_per_m_per_sqrt_km = 0.0;
  return cfg;
}

TEST_F(LocalizerWorld, ArcProcessModelIsEquationFive) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 17);
  LocalizerConfig cfg;
  cfg.process_model = ProcessModel::kArc;
  Localizer loc(*map_, certain_calibration(cfg));
  // A (nearly) certain start: the UKF mean then follows eq. (5) exactly.
  loc.initialize(d.truth[0], loctest::start_covariance(1e-6, 1e-7), d.odometry[0]);
  const ScanResult r = loc.process(d.scans[1], d.odometry[1]);
  const Pose2 expected = filter::predict(d.truth[0], filter::increment_between(d.odometry[0], d.odometry[1]));
  EXPECT_LT(translation_distance(r.predicted, expected), 1e-8);
  EXPECT_LT(heading_distance(r.predicted, expected), 1e-8);
}

TEST_F(LocalizerWorld, RelativePoseProcessModelComposesTheOdometry) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 17);
  Localizer loc(*map_, certain_calibration(LocalizerConfig{}));
  loc.initialize(d.truth[0], loctest::start_covariance(1e-6, 1e-7), d.odometry[0]);
  const ScanResult r = loc.process(d.scans[1], d.odometry[1]);
  const Pose2 expected = d.truth[0].compose(d.odometry[0].between(d.odometry[1]));
  EXPECT_LT(translation_distance(r.predicted, expected), 1e-8);
  EXPECT_LT(heading_distance(r.predicted, expected), 1e-8);
}

TEST_F(LocalizerWorld, PredictionAppliesTheCalibration) {
  const SimDrive d = loctest::make_drive(*world_, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 17);
  // Odometry reading 2 % long and drifting 0.01 rad/m: s = 1/1.02 - 1, b = -0.01.
  const double s = 1.0 / 1.02 - 1.0, b = -0.01;
  for (const ProcessModel model : {ProcessModel::kRelativePose, ProcessModel::kArc}) {
    LocalizerConfig cfg;
    cfg.process_model = model;
    Localizer loc(*map_, certain_calibration(cfg, s, b));
    loc.initialize(d.truth[0], loctest::start_covariance(1e-6, 1e-7), d.odometry[0]);
    const ScanResult r = loc.process(d.scans[1], d.odometry[1]);
    const OdometryStep step = odometry_step(model, d.odometry[0], d.odometry[1], cfg.motion);
    const Pose2 expected = d.truth[0].compose(filter::corrected_motion(step.motion, step.distance_m, s, b));
    EXPECT_LT(translation_distance(r.predicted, expected), 1e-8);
    EXPECT_LT(heading_distance(r.predicted, expected), 1e-8);
    // By hand: the 0.6 m step east is 0.6 / 1.02 m long and turned by -0.003 rad.
    const Pose2 step_true = d.truth[0].between(r.predicted);
    EXPECT_NEAR(std::hypot(step_true.x, step_true.y), std::hypot(step.motion.x, step.motion.y) / 1.02, 1e-9);
    EXPECT_NEAR(angle_diff(step_true.heading, step.motion.heading), b * step.distance_m, 1e-9);
    EXPECT_NEAR(r.calibration.scale, s, 1e-12);
  }
}

TEST(MeasurementNoise, AddsTheMapTermsAndNeverShrinksADirection) {
  LocalizerConfig cfg;
  MapMatch m;
  m.attempted = m.verified = true;
  m.frames_fused = 3;
  m.covariance = Eigen::Vector3d(1e4, 4e-4, 1e-5).asDiagonal();  // a tunnel along x
  m.frame_covariance = Eigen::Vector3d(0.01, 0.02, 1e-4).asDiagonal();
  const Eigen::Matrix3d n = measurement_noise(m, cfg);
  // 4 x ICP + the frames' covariance + the floor, not divided by the 3 frames (they share their error).
  EXPECT_NEAR(n(0, 0), 4e4 + 0.01 + 0.03 * 0.03, 1e-9);
  EXPECT_NEAR(n(1, 1), 4.0 * 4e-4 + 0.02 + 0.03 * 0.03, 1e-12);
  EXPECT_NEAR(n(2, 2), 4.0 * 1e-5 + 1e-4 + 0.006 * 0.006, 1e-12);
  EXPECT_EQ(filter::observed_part(Pose2(), n, cfg.matcher.unobserved_sigma_m).dimensions, 2);
  // An untrusted match enters nowhere.
  m.verified = false;
  EXPECT_EQ(filter::observed_part(Pose2(), measurement_noise(m, cfg), cfg.matcher.unobserved_sigma_m).dimensions, 0);
}

TEST_F(LocalizerWorld, NotInitializedProcessesNothing) {
  Localizer loc(*map_, LocalizerConfig{});
  const ScanResult r = loc.process(loctest::scan_at(*world_, Pose2(1, 0, 0), 1.0, 1), Pose2());
  EXPECT_FALSE(r.initialized);
  EXPECT_EQ(loc.stats().scans, 0u);
}

}  // namespace
}  // namespace umbra::localization
