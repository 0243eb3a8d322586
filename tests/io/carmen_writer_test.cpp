#include "io/carmen_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "io/carmen_reader.hpp"
#include "io/error.hpp"
#include "io_test_util.hpp"

namespace umbra::io {
namespace {

using test::test_dir;

LaserScan make_scan(std::size_t n, double t, double angle_min, double increment, bool remissions) {
  LaserScan s;
  s.timestamp_s = t;
  s.angle_min_rad = angle_min;
  s.angle_increment_rad = increment;
  s.max_range_m = 50.0;
  for (std::size_t i = 0; i < n; ++i) {
    s.ranges_m.push_back(static_cast<float>(0.5 + 0.0137 * static_cast<double>(i)));
    if (remissions) s.remissions.push_back(static_cast<float>(i % 7) * 0.125f);
  }
  s.has_odometry_pose = true;
  s.odometry_pose = Pose2(123.456789, -98.7654321, 2.5);
  s.laser_in_robot = Pose2(0.35, -0.05, 0.03);
  return s;
}

OdometryReading make_odom(double t) {
  OdometryReading o;
  o.timestamp_s = t;
  o.pose = Pose2(-3.1234567, 4.25, -3.0);
  o.velocity_mps = 1.234567;
  o.turn_rate_radps = -0.314159;
  return o;
}

GpsFix make_fix(double t, double lat, double lon) {
  GpsFix f;
  f.timestamp_s = t;
  f.utc_s = 12 * 3600 + 35 * 60 + 19.25;
  f.latitude_deg = lat;
  f.longitude_deg = lon;
  f.altitude_m = 281.125;
  f.quality = 4;
  f.satellites = 11;
  f.hdop = 0.7;
  return f;
}

/// The log read back with no range limit (the writer must keep any range).
std::vector<CarmenMessage> read_all(const std::string& path, CarmenReadStats* stats = nullptr) {
  CarmenReadOptions o;
  o.max_range_limit_m = std::numeric_limits<double>::infinity();
  return test::read_all(path, o, stats);
}

void expect_pose_near(const Pose2& a, const Pose2& b, double tol) {
  EXPECT_LT(translation_distance(a, b), tol) << a.x << " " << a.y << " vs " << b.x << " " << b.y;
  EXPECT_LT(heading_distance(a, b), tol) << a.heading << " vs " << b.heading;
}

void expect_scan_near(const LaserScan& got, const LaserScan& want) {
  EXPECT_NEAR(got.timestamp_s, want.timestamp_s, 1e-6);
  EXPECT_NEAR(got.angle_min_rad, want.angle_min_rad, 1e-15);
  EXPECT_NEAR(got.angle_increment_rad, want.angle_increment_rad, 1e-15);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got.ranges_m[i], want.ranges_m[i], 5.1e-4f) << i;
  EXPECT_TRUE(got.has_odometry_pose);
  expect_pose_near(got.odometry_pose, want.odometry_pose, 1e-6);
  // laser pose written to 1e-6 at 160 m from the odometry origin: the mounting
  // comes back to a few 1e-6.
  expect_pose_near(got.laser_in_robot, want.laser_in_robot, 5e-6);
}

class WriteThenRead : public ::testing::TestWithParam<const char*> {};

TEST_P(WriteThenRead, EveryMessageTypeRoundTrips) {
  const std::string path = test_dir() + "drive" + GetParam();
  const LaserScan rl = make_scan(541, 10.25, -2.356194490192345, 0.008726646259971648, true);
  LaserScan fl = make_scan(361, 10.5, -kPi / 2, kPi / 360, false);
  fl.max_range_m = 80.0;
  const OdometryReading odom = make_odom(10.125);
  const GpsFix north_west = make_fix(10.0, 45.3561966667, -118.5758783333);
  const GpsFix south_east = make_fix(11.0, -33.8688197, 151.2092955);
  SensorMounting mount;
  mount.laser_in_robot = Pose2(1.2345678901234, -0.1, 0.0123456789);
  {
    CarmenWriter w(path);
    w.comment("made by a test\nsecond line");
    w.mounting(mount);
    w.param("robot_length", "4.5");
    w.gps(north_west);
    w.odometry(odom);
    w.robotlaser(rl);
    w.flaser(fl);
    w.gps(south_east, 6);
    w.close();
  }
  CarmenReadStats stats;
  const auto msgs = read_all(path, &stats);
  EXPECT_EQ(stats.comments, 2u);
  EXPECT_EQ(stats.params, 4u);
  EXPECT_EQ(stats.malformed, 0u);
  ASSERT_EQ(msgs.size(), 9u);

  CarmenReader reader(path);
  CarmenMessage m;
  while (reader.next(&m)) {
  }
  const Pose2 mount_back = reader.mounting().laser_in_robot;  // written exactly
  EXPECT_NEAR(mount_back.x, mount.laser_in_robot.x, 1e-15);
  EXPECT_NEAR(mount_back.heading, mount.laser_in_robot.heading, 1e-15);
  EXPECT_EQ(std::get<CarmenParam>(msgs[3]).value, "4.5");

  const auto& g = std::get<GpsFix>(msgs[4]);
  EXPECT_NEAR(g.timestamp_s, 10.0, 1e-6);
  EXPECT_NEAR(g.utc_s, north_west.utc_s, 1e-3);
  EXPECT_NEAR(g.latitude_deg, north_west.latitude_deg, 0.5e-4 / 60 + 1e-12);
  EXPECT_NEAR(g.longitude_deg, north_west.longitude_deg, 0.5e-4 / 60 + 1e-12);
  EXPECT_NEAR(g.latitude_resolution_deg, 1e-4 / 60, 1e-18);
  EXPECT_NEAR(g.altitude_m, 281.125, 1e-9);
  EXPECT_EQ(g.quality, 4);
  EXPECT_EQ(g.satellites, 11);
  EXPECT_NEAR(g.hdop, 0.7, 1e-15);

  const auto& o = std::get<OdometryReading>(msgs[5]);
  EXPECT_NEAR(o.timestamp_s, odom.timestamp_s, 1e-6);
  expect_pose_near(o.pose, odom.pose, 1e-6);
  EXPECT_NEAR(o.velocity_mps, odom.velocity_mps, 1e-6);
  EXPECT_NEAR(o.turn_rate_radps, odom.turn_rate_radps, 1e-6);

  const auto& s = std::get<LaserScan>(msgs[6]);
  expect_scan_near(s, rl);
  EXPECT_NEAR(s.max_range_m, 50.0, 1e-12);
  ASSERT_EQ(s.remissions.size(), rl.remissions.size());
  for (std::size_t i = 0; i < s.remissions.size(); ++i) EXPECT_NEAR(s.remissions[i], rl.remissions[i], 1e-7f);

  const auto& f = std::get<LaserScan>(msgs[7]);
  expect_scan_near(f, fl);
  EXPECT_NEAR(f.max_range_m, 80.0, 1e-12);

  const auto& g2 = std::get<GpsFix>(msgs[8]);
  EXPECT_NEAR(g2.latitude_deg, south_east.latitude_deg, 0.5e-6 / 60 + 1e-12);
  EXPECT_NEAR(g2.longitude_deg, south_east.longitude_deg, 0.5e-6 / 60 + 1e-12);
  EXPECT_NEAR(g2.longitude_resolution_deg, 1e-6 / 60, 1e-20);
}

INSTANTIATE_TEST_SUITE_P(PlainAndGzip, WriteThenRead, ::testing::Values(".log", ".log.gz"));

TEST(CarmenWriter, GzipOnlyWhenThePathEndsInGz) {
  const std::string dir = test_dir();
  for (const std::string name : {"a.log", "a.log.gz"}) {
    CarmenWriter w(dir + name);
    w.odometry(make_odom(1.0));
    w.close();
  }
  const std::string plain = test::read_bytes(dir + "a.log");
  const std::string gz = test::read_bytes(dir + "a.log.gz");
  EXPECT_EQ(plain.substr(0, 5), "ODOM ");
  ASSERT_GE(gz.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1fu);
  EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8bu);
  EXPECT_EQ(test::read_gzip(dir + "a.log.gz"), plain);
}

TEST(CarmenWriter, WritesTheDocumentedLayout) {
  const std::string dir = test_dir();
  {
    CarmenWriter w(dir + "a.log");
    OdometryReading o;
    o.timestamp_s = 100.0;
    o.pose = Pose2(1.5, -2.0, 0.25);
    w.odometry(o);
    GpsFix g = make_fix(100.0, 45.3561966667, -118.5758783333);
    g.utc_s = 60.0;
    w.gps(g);
    w.close();
  }
  EXPECT_EQ(test::read_bytes(dir + "a.log"),
            "ODOM 1.500000 -2.000000 0.250000 0.000000 0.000000 0 100.000000 umbra 100.000000\n"
            "NMEAGGA 0 000100.000 4521.3718 N 11834.5527 W 4 11 0.7 281.125 281.125 0 0 0 100.000000 umbra "
            "100.000000\n");
}

TEST(CarmenWriter, FlaserAcceptsOnlyTheImplicitGeometry) {
  const std::string dir = test_dir();
  CarmenWriter w(dir + "a.log");
  for (std::size_t n : {180u, 181u, 360u, 361u}) {
    const double inc = (n == 180 || n == 360) ? kPi / static_cast<double>(n) : kPi / static_cast<double>(n - 1);
    EXPECT_NO_THROW(w.flaser(make_scan(n, 1.0 + static_cast<double>(n), -kPi / 2, inc, false))) << n;
    // The datasets' logged 0.017453 (pi/180 to 6 decimals) is close enough.
  }
  EXPECT_NO_THROW(w.flaser(make_scan(180, 1000.0, -1.570796, 0.017453, false)));
  EXPECT_THROW(w.flaser(make_scan(100, 2000.0, -kPi / 2, kPi / 99, false)), std::invalid_argument);
  EXPECT_THROW(w.flaser(make_scan(181, 2001.0, 0.0, kPi / 180, false)), std::invalid_argument);
  EXPECT_THROW(w.flaser(make_scan(181, 2002.0, -kPi / 2, kPi / 360, false)), std::invalid_argument);
  w.close();
  CarmenReadStats stats;
  read_all(dir + "a.log", &stats);
  EXPECT_EQ(stats.flaser, 5u);
}

TEST(CarmenWriter, InvalidRangesAreWrittenAsNanAndReadBackAsInvalid) {
  const std::string dir = test_dir();
  LaserScan s = make_scan(4, 1.0, -1.0, 0.5, false);
  s.ranges_m[1] = std::numeric_limits<float>::quiet_NaN();
  {
    CarmenWriter w(dir + "a.log");
    w.robotlaser(s);
    w.close();
  }
  CarmenReadStats stats;
  const auto msgs = read_all(dir + "a.log", &stats);
  EXPECT_TRUE(std::isnan(std::get<LaserScan>(msgs.at(0)).ranges_m[1]));
  EXPECT_EQ(stats.invalid_ranges, 1u);
}

TEST(CarmenWriter, RejectsWhatCannotBeReadBack) {
  const std::string dir = test_dir();
  CarmenWriter w(dir + "a.log");
  OdometryReading o = make_odom(1.0);
  o.pose.x = std::nan("");
  EXPECT_THROW(w.odometry(o), std::invalid_argument);
  EXPECT_THROW(w.param("two words", "1"), std::invalid_argument);
  EXPECT_THROW(w.param("name", ""), std::invalid_argument);
  LaserScan s = make_scan(3, 1.0, 0.0, 0.1, true);
  s.remissions.pop_back();
  EXPECT_THROW(w.robotlaser(s), std::invalid_argument);
  EXPECT_THROW(w.gps(make_fix(1.0, 91.0, 0.0)), std::invalid_argument);
}

TEST(CarmenWriter, UnwritablePathIsAFileError) {
  const std::string dir = test_dir();
  EXPECT_THROW(CarmenWriter(dir + "missing/dir/a.log"), FileError);
}

TEST(WriteDrive, MergesMessagesInTimestampOrderGpsOdomLaserOnTies) {
  const std::string path = test_dir() + "drive.log.gz";
  Drive d;
  d.mounting.laser_in_robot = Pose2(0.5, 0.0, 0.0);
  for (double t : {1.0, 2.0, 3.0}) d.scans.push_back(make_scan(10, t, -0.5, 0.1, false));
  for (double t : {0.5, 2.0, 2.5}) d.odometry.push_back(make_odom(t));
  for (double t : {2.0, 3.5}) d.gps.push_back(make_fix(t, 48.0, 7.8));
  write_drive(path, d, "test drive");
  const auto msgs = read_all(path);
  // (timestamp, variant index: 0 ODOM, 1 scan, 2 GPS)
  std::vector<std::pair<double, std::size_t>> got;
  for (const auto& m : msgs) {
    if (std::holds_alternative<CarmenParam>(m)) continue;
    double t = 0;
    std::visit(
        [&t](const auto& v) {
          if constexpr (!std::is_same_v<std::decay_t<decltype(v)>, CarmenParam>) t = v.timestamp_s;
        },
        m);
    got.push_back({t, m.index()});
  }
  const std::vector<std::pair<double, std::size_t>> want = {{0.5, 0}, {1.0, 1}, {2.0, 2}, {2.0, 0},
                                                            {2.0, 1}, {2.5, 0}, {3.0, 1}, {3.5, 2}};
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_NEAR(got[k].first, want[k].first, 1e-9) << k;
    EXPECT_EQ(got[k].second, want[k].second) << k;
  }
  const Drive back = read_drive(path);
  EXPECT_NEAR(back.mounting.laser_in_robot.x, 0.5, 1e-15);
  EXPECT_EQ(back.scans.size(), 3u);
}

}  // namespace
}  // namespace umbra::io
