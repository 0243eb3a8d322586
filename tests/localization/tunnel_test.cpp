// The localizer in a tunnel (issue 5: "the reported along-axis uncertainty grows where
// the geometry gives no constraint and its error stays inside 3 sigma"): a synthetic
// street - tunnel - street world with exact truth, odometry 2 % long and drifting in
// heading, a map from exact poses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "localization/localizer.hpp"
#include "loc_fixture.hpp"

namespace umbra::localization {
namespace {

constexpr double kRangeM = 20.0;

class LocalizerTunnel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new testing::World(loctest::tunnel_world());
    std::vector<Pose2> frames;
    for (double x = -38.0; x <= 158.0; x += 1.0) frames.emplace_back(x, 0.0, 0.0);
    map_ = new Map(loctest::make_map(*world_, frames, kRangeM));
    drive_ = new loctest::SimDrive(loctest::make_drive(
        *world_, loctest::polyline_path({{-35.0, 0.3}, {40.0, -0.5}, {155.0, 0.3}}, 0.6), 31, kRangeM));
  }
  static void TearDownTestSuite() {
    delete drive_;
    delete map_;
    delete world_;
  }

  static std::vector<ScanResult> run(const LocalizerConfig& config) {
    Localizer loc(*map_, config);
    loc.initialize(drive_->truth[0], loctest::start_covariance(0.1, 0.01), drive_->odometry[0]);
    std::vector<ScanResult> out;
    for (std::size_t k = 0; k < drive_->scans.size(); ++k) out.push_back(loc.process(drive_->scans[k], drive_->odometry[k]));
    return out;
  }

  // Scans whose true position lies between x0 and x1.
  static std::vector<std::size_t> between(double x0, double x1) {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < drive_->truth.size(); ++k)
      if (drive_->truth[k].x >= x0 && drive_->truth[k].x <= x1) out.push_back(k);
    return out;
  }

  // Share of the scans `ks` whose along-axis error is within 3 sigma_x.
  static double within_three_sigma(const std::vector<ScanResult>& r, const std::vector<std::size_t>& ks) {
    int inside = 0;
    for (const std::size_t k : ks)
      inside += std::abs(r[k].pose.x - drive_->truth[k].x) <= 3.0 * std::sqrt(r[k].covariance(0, 0));
    return static_cast<double>(inside) / static_cast<double>(ks.size());
  }

  static testing::World* world_;
  static Map* map_;
  static loctest::SimDrive* drive_;
};
testing::World* LocalizerTunnel::world_ = nullptr;
Map* LocalizerTunnel::map_ = nullptr;
loctest::SimDrive* LocalizerTunnel::drive_ = nullptr;

TEST_F(LocalizerTunnel, AlongAxisSigmaGrowsAndCoversTheErrorWhereTheWallsGiveNoConstraint) {
  const std::vector<ScanResult> r = run(LocalizerConfig{});
  const std::vector<std::size_t> inside = between(20.0, 100.0);
  ASSERT_GT(inside.size(), 120u);
  // The matches there constrain the lateral position and the heading only.
  int two = 0;
  for (const std::size_t k : inside) two += r[k].observed_dimensions == 2;
  EXPECT_GT(two, static_cast<int>(0.8 * inside.size()));
  // The reported sigma along the axis grows with the distance, and covers the error.
  const double first = std::sqrt(r[inside.front()].covariance(0, 0));
  const double last = std::sqrt(r[inside.back()].covariance(0, 0));
  EXPECT_GT(last, 2.0 * first);
  EXPECT_GT(last, 0.1);
  EXPECT_GE(within_three_sigma(r, inside), 0.95);
  RecordProperty("within_3_sigma", std::to_string(within_three_sigma(r, inside)));
  RecordProperty("sigma_x_first_last", std::to_string(first) + " " + std::to_string(last));
  RecordProperty("error_x_last", std::to_string(r[inside.back()].pose.x - drive_->truth[inside.back()].x));
  RecordProperty("dims_2_share", std::to_string(static_cast<double>(two) / static_cast<double>(inside.size())));
  for (const std::size_t k : inside) {
    EXPECT_NE(r[k].status, LocalizationStatus::kLost) << k;
    EXPECT_LT(std::abs(r[k].pose.y - drive_->truth[k].y), 0.1) << k;
    EXPECT_LT(heading_distance(r[k].pose, drive_->truth[k]), 0.01) << k;
  }
  // The scale was learnt in the street before: odometry 2 % long, s = 1 / 1.02 - 1.
  const ScanResult& entry = r[between(-1.0, 0.0).front()];
  EXPECT_NEAR(entry.calibration.scale, 1.0 / 1.02 - 1.0, 3.0 * entry.calibration.scale_sigma);
  EXPECT_LT(entry.calibration.scale_sigma, 0.01);
  // Out of the tunnel the street constrains the position again.
  int matched = 0;
  const std::vector<std::size_t> after = between(130.0, 160.0);
  for (const std::size_t k : after) {
    EXPECT_LT(translation_distance(r[k].pose, drive_->truth[k]), 0.1) << k;
    matched += r[k].status == LocalizationStatus::kMatched;
  }
  EXPECT_GT(matched, static_cast<int>(0.9 * after.size()));
}

TEST_F(LocalizerTunnel, WithoutTheCalibrationStatesTheSigmaIsOverconfident) {
  // The per-step noise alone grows the sigma with the square root of the distance,
  // the scale error grows the error with the distance.
  LocalizerConfig cfg;
  cfg.calibration.states = filter::CalibrationStates::kNone;
  const std::vector<ScanResult> r = run(cfg);
  EXPECT_LT(within_three_sigma(r, between(20.0, 100.0)), 0.5);
  RecordProperty("within_3_sigma_without", std::to_string(within_three_sigma(r, between(20.0, 100.0))));
  const std::vector<ScanResult> calibrated = run(LocalizerConfig{});
  const std::size_t k = between(20.0, 100.0).back();
  EXPECT_GT(std::abs(r[k].pose.x - drive_->truth[k].x), 2.0 * std::abs(calibrated[k].pose.x - drive_->truth[k].x));
  RecordProperty("error_x_last_without_with", std::to_string(r[k].pose.x - drive_->truth[k].x) + " " +
                                                  std::to_string(calibrated[k].pose.x - drive_->truth[k].x));
}

}  // namespace
}  // namespace umbra::localization
