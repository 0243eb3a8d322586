// GPS windows, quality codes and the geodetic conversion of fixes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/gps_model.hpp"
#include "sim/sim_test_util.hpp"

namespace umbra::sim {
namespace {

using test::bits;
TEST(GpsWindows, EveryFewKilometresOnALongRoute) {
  GpsWindows w{20.0, 20.0};
  w.every_m = 3000.0;
  w.window_m = 25.0;
  EXPECT_TRUE(gps_window_open(10.0, 10000.0, w));     // the entry
  EXPECT_FALSE(gps_window_open(25.0, 10000.0, w));    // not a window at 0 of length 25
  EXPECT_FALSE(gps_window_open(2999.0, 10000.0, w));
  EXPECT_TRUE(gps_window_open(3000.0, 10000.0, w));
  EXPECT_TRUE(gps_window_open(6025.0, 10000.0, w));
  EXPECT_FALSE(gps_window_open(6025.5, 10000.0, w));
  EXPECT_TRUE(gps_window_open(9990.0, 10000.0, w));   // the exit
}

TEST(GpsWindows, EntryAndExit) {
  const GpsWindows both{15.0, 15.0};
  EXPECT_TRUE(gps_window_open(0.0, 500.0, both));
  EXPECT_TRUE(gps_window_open(15.0, 500.0, both));
  EXPECT_FALSE(gps_window_open(15.1, 500.0, both));
  EXPECT_FALSE(gps_window_open(484.9, 500.0, both));
  EXPECT_TRUE(gps_window_open(485.0, 500.0, both));
  EXPECT_TRUE(gps_window_open(500.0, 500.0, both));
  const GpsWindows entry_only{15.0, 0.0};
  EXPECT_TRUE(gps_window_open(10.0, 500.0, entry_only));
  EXPECT_FALSE(gps_window_open(499.0, 500.0, entry_only));
  EXPECT_FALSE(gps_window_open(500.0, 500.0, entry_only));
}

TEST(GpsFix, RtkInsideTheWindowNoFixOutside) {
  const geo::LocalFrame frame(GeodeticPoint{48.0, 11.5, 500.0});
  GpsConfig c;
  NoiseStream noise(3, 0, NoiseSource::kGps);
  const GpsFix good = make_gps_fix(101.0, {30.0, -40.0}, true, c, frame, noise);
  EXPECT_EQ(good.quality, 4);
  EXPECT_EQ(good.satellites, 12);
  EXPECT_NEAR(good.hdop, 0.8, 1e-12);
  EXPECT_NEAR(good.timestamp_s, 101.0, 1e-12);
  EXPECT_NEAR(good.utc_s, 101.0, 1e-12);
  EXPECT_NEAR(good.latitude_resolution_deg, 1e-5 / 60.0, 1e-15);  // 5 minute decimals
  const Eigen::Vector3d enu = frame.to_enu({good.latitude_deg, good.longitude_deg, good.altitude_m});
  EXPECT_LT(std::hypot(enu.x() - 30.0, enu.y() + 40.0), 5.0 * 0.02 * std::sqrt(2.0));
  EXPECT_LT(std::abs(enu.z()), 5.0 * 0.03);
  EXPECT_GT(std::hypot(enu.x() - 30.0, enu.y() + 40.0), 0.0);  // noise was added

  const GpsFix blocked = make_gps_fix(102.0, {30.0, -40.0}, false, c, frame, noise);
  EXPECT_EQ(blocked.quality, 0);
  EXPECT_EQ(blocked.satellites, 2);
  EXPECT_NEAR(blocked.hdop, 99.9, 1e-12);
  EXPECT_NEAR(blocked.latitude_deg, 0.0, 1e-15);
  EXPECT_NEAR(blocked.longitude_deg, 0.0, 1e-15);
}

TEST(GpsFix, NoiseStatisticsAndConfiguredCodes) {
  const geo::LocalFrame frame(GeodeticPoint{31.0, 121.4, 10.0});
  GpsConfig c;
  c.sigma_horizontal_m = 0.5;
  c.fix = {5, 9, 1.4};  // RTK float
  NoiseStream noise(9, 0, NoiseSource::kGps);
  double e2 = 0.0, n2 = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const GpsFix f = make_gps_fix(k, {100.0, 200.0}, true, c, frame, noise);
    ASSERT_EQ(f.quality, 5);
    ASSERT_EQ(f.satellites, 9);
    const Eigen::Vector3d enu = frame.to_enu({f.latitude_deg, f.longitude_deg, f.altitude_m});
    e2 += (enu.x() - 100.0) * (enu.x() - 100.0);
    n2 += (enu.y() - 200.0) * (enu.y() - 200.0);
  }
  EXPECT_NEAR(std::sqrt(e2 / n), 0.5, 0.04);
  EXPECT_NEAR(std::sqrt(n2 / n), 0.5, 0.04);
}

TEST(NoiseStream, SeedsAndSourcesAreIndependent) {
  NoiseStream a(1, 0, NoiseSource::kRange), b(1, 0, NoiseSource::kRange);
  NoiseStream other_source(1, 0, NoiseSource::kGps), other_drive(1, 1, NoiseSource::kRange), other_seed(2, 0, NoiseSource::kRange);
  int differ_source = 0, differ_drive = 0, differ_seed = 0;
  for (int k = 0; k < 100; ++k) {
    const double x = a.gaussian(1.0);
    ASSERT_EQ(bits(x), bits(b.gaussian(1.0)));  // bit-identical for the same seed
    differ_source += x != other_source.gaussian(1.0);
    differ_drive += x != other_drive.gaussian(1.0);
    differ_seed += x != other_seed.gaussian(1.0);
  }
  EXPECT_EQ(differ_source, 100);
  EXPECT_EQ(differ_drive, 100);
  EXPECT_EQ(differ_seed, 100);
  // Moments of the normal and exponential variates.
  NoiseStream s(77, 0, NoiseSource::kOdometry);
  double m1 = 0.0, m2 = 0.0, e1 = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double g = s.gaussian(2.0);
    m1 += g, m2 += g * g, e1 += s.exponential(4.0);
  }
  EXPECT_NEAR(m1 / n, 0.0, 0.03);
  EXPECT_NEAR(m2 / n, 4.0, 0.06);
  EXPECT_NEAR(e1 / n, 0.25, 0.004);
}

}  // namespace
}  // namespace umbra::sim
