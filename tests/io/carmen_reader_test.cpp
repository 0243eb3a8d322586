#include "io/carmen_reader.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "io/error.hpp"
#include "io_test_util.hpp"

namespace umbra::io {
namespace {

using test::read_all;
using test::test_dir;
using test::write_gzip;
using test::write_text;

// robot (1, 2, pi/2), laser mounted at (0.2, 0.1, 0.05) in the robot frame:
// laser pose = (1 - 0.1, 2 + 0.2, pi/2 + 0.05).
const char* kRobotLaser =
    "ROBOTLASER1 0 -0.5 1.0 0.5 50.0 0.01 0 3 1.0 2.5 3.25 3 10 20 30 "
    "0.9 2.2 1.6207963267948966 1.0 2.0 1.5707963267948966 0.5 0.1 0 0 0 12.5 laser 12.6\n";
const char* kGga =
    "NMEAGGA 0 100.000 4521.3718 N 11834.5527 W 4 12 0.8 52.31 52.31 0.0 0.0 0 100.000000 gps 100.000000\n";

std::string flaser_line(int n, double t, const std::string& poses = "0 0 0 0 0 0") {
  std::string s = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) s += " " + std::to_string(1.0 + 0.001 * i);
  return s + " " + poses + " " + std::to_string(t) + " host " + std::to_string(t) + "\n";
}

std::string odom_line(double t) {
  return "ODOM 0 0 0 0 0 0 " + std::to_string(t) + " robot " + std::to_string(t) + "\n";
}


/// The ParseError's message for a log holding one line.
std::string error_of(const std::string& dir, const std::string& line) {
  const std::string path = write_text(dir + "bad.log", line);
  try {
    read_all(path);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CarmenReader, ReadsOdometry) {
  const std::string dir = test_dir();
  const auto msgs = read_all(write_text(dir + "a.log", "ODOM 1.5 -2.25 0.5 0.3 -0.1 0 10.000000 robot 10.000001\n"));
  ASSERT_EQ(msgs.size(), 1u);
  const auto& o = std::get<OdometryReading>(msgs[0]);
  EXPECT_NEAR(o.pose.x, 1.5, 1e-15);
  EXPECT_NEAR(o.pose.y, -2.25, 1e-15);
  EXPECT_NEAR(o.pose.heading, 0.5, 1e-15);
  EXPECT_NEAR(o.velocity_mps, 0.3, 1e-15);
  EXPECT_NEAR(o.turn_rate_radps, -0.1, 1e-15);
  EXPECT_NEAR(o.timestamp_s, 10.0, 1e-12);  // the ipc timestamp, not the logger's
  EXPECT_EQ(o.source.line, 1u);
}

TEST(CarmenReader, OdometryHeadingIsWrapped) {
  const std::string dir = test_dir();
  const auto msgs = read_all(write_text(dir + "a.log", "ODOM 0 0 7.0 0 0 0 1 robot 1\n"));
  EXPECT_NEAR(std::get<OdometryReading>(msgs.at(0)).pose.heading, 7.0 - 2.0 * kPi, 1e-12);
}

TEST(CarmenReader, ReadsRobotLaserGeometryPosesAndRemissions) {
  const std::string dir = test_dir();
  CarmenReadStats stats;
  const auto msgs = read_all(write_text(dir + "a.log", std::string("# comment\n") + kRobotLaser), {}, &stats);
  ASSERT_EQ(msgs.size(), 1u);
  const auto& s = std::get<LaserScan>(msgs[0]);
  EXPECT_NEAR(s.timestamp_s, 12.5, 1e-12);
  EXPECT_NEAR(s.angle_min_rad, -0.5, 1e-15);
  EXPECT_NEAR(s.angle_increment_rad, 0.5, 1e-15);
  EXPECT_NEAR(s.max_range_m, 50.0, 1e-12);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s.ranges_m[0], 1.0f, 1e-6f);
  EXPECT_NEAR(s.ranges_m[1], 2.5f, 1e-6f);
  EXPECT_NEAR(s.ranges_m[2], 3.25f, 1e-6f);
  ASSERT_EQ(s.remissions.size(), 3u);
  EXPECT_NEAR(s.remissions[2], 30.0f, 1e-6f);
  EXPECT_TRUE(s.has_odometry_pose);
  EXPECT_NEAR(s.odometry_pose.x, 1.0, 1e-15);
  EXPECT_NEAR(s.odometry_pose.heading, kPi / 2, 1e-15);
  EXPECT_LT(translation_distance(s.laser_in_robot, Pose2(0.2, 0.1, 0.05)), 1e-12);
  EXPECT_LT(heading_distance(s.laser_in_robot, Pose2(0.2, 0.1, 0.05)), 1e-12);
  EXPECT_EQ(s.source.line, 2u);
  EXPECT_EQ(stats.robotlaser, 1u);
  EXPECT_EQ(stats.comments, 1u);
  EXPECT_EQ(stats.lines, 2u);
}

TEST(CarmenReader, MaxRangeIsCappedAtTheLimit) {
  const std::string dir = test_dir();
  std::string line = kRobotLaser;
  line.replace(line.find(" 50.0 "), 6, " 81.9 ");
  const std::string path = write_text(dir + "a.log", line);
  EXPECT_NEAR(std::get<LaserScan>(read_all(path).at(0)).max_range_m, 80.0, 1e-12);
  CarmenReadOptions keep;
  keep.max_range_limit_m = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(std::get<LaserScan>(read_all(path, keep).at(0)).max_range_m, 81.9, 1e-12);
}

TEST(CarmenReader, FlaserImplicitGeometryOfSickBeamCounts) {
  const std::string dir = test_dir();
  struct Case {
    int n;
    double last_rad;
  };
  // 181/361 beams: -90 .. +90 degrees; 180/360: the +90 degree beam left out.
  for (const Case& c :
       {Case{180, kPi / 2 - kPi / 180}, Case{181, kPi / 2}, Case{360, kPi / 2 - kPi / 360}, Case{361, kPi / 2}}) {
    const auto msgs = read_all(write_text(dir + "f.log", flaser_line(c.n, 5.0)));
    const auto& s = std::get<LaserScan>(msgs.at(0));
    ASSERT_EQ(s.size(), static_cast<std::size_t>(c.n));
    EXPECT_NEAR(s.beam_angle_rad(0), -kPi / 2, 1e-15) << c.n;
    EXPECT_NEAR(s.beam_angle_rad(s.size() - 1), c.last_rad, 1e-14) << c.n;
    EXPECT_NEAR(s.angle_increment_rad, c.n <= 181 ? kPi / 180 : kPi / 360, 1e-17) << c.n;
    EXPECT_NEAR(s.max_range_m, 80.0, 1e-12);
    EXPECT_TRUE(s.remissions.empty());
    EXPECT_NEAR(s.ranges_m[10], 1.010f, 1e-6f);
  }
}

TEST(CarmenReader, FlaserPosesGiveOdometryAndMounting) {
  const std::string dir = test_dir();
  const auto msgs =
      read_all(write_text(dir + "f.log", flaser_line(181, 5.0, "0.9 2.2 1.6207963267948966 1 2 1.5707963267948966")));
  const auto& s = std::get<LaserScan>(msgs.at(0));
  EXPECT_TRUE(s.has_odometry_pose);
  EXPECT_LT(translation_distance(s.odometry_pose, Pose2(1, 2, kPi / 2)), 1e-12);
  EXPECT_LT(translation_distance(s.laser_in_robot, Pose2(0.2, 0.1, 0.05)), 1e-12);
  EXPECT_LT(heading_distance(s.laser_in_robot, Pose2(0.2, 0.1, 0.05)), 1e-12);
}

TEST(CarmenReader, FlaserMaxRangeFromParam) {
  const std::string dir = test_dir();
  const auto msgs =
      read_all(write_text(dir + "f.log", "PARAM robot_front_laser_max 50 nohost 0\n" + flaser_line(180, 1.0) +
                                             "PARAM robot_front_laser_max 120 nohost 0\n" + flaser_line(180, 2.0)));
  ASSERT_EQ(msgs.size(), 4u);
  EXPECT_NEAR(std::get<LaserScan>(msgs[1]).max_range_m, 50.0, 1e-12);
  EXPECT_NEAR(std::get<LaserScan>(msgs[3]).max_range_m, 80.0, 1e-12);  // capped by max_range_limit_m
}

TEST(CarmenReader, ReadsGgaFix) {
  const std::string dir = test_dir();
  const auto msgs = read_all(write_text(dir + "g.log", kGga));
  const auto& g = std::get<GpsFix>(msgs.at(0));
  EXPECT_NEAR(g.timestamp_s, 100.0, 1e-12);
  EXPECT_NEAR(g.utc_s, 60.0, 1e-12);  // "100.000" = 00:01:00
  EXPECT_NEAR(g.latitude_deg, 45.0 + 21.3718 / 60.0, 1e-12);
  EXPECT_NEAR(g.longitude_deg, -(118.0 + 34.5527 / 60.0), 1e-12);
  EXPECT_NEAR(g.latitude_resolution_deg, 1e-4 / 60.0, 1e-18);
  EXPECT_NEAR(g.longitude_resolution_deg, 1e-4 / 60.0, 1e-18);
  EXPECT_NEAR(g.altitude_m, 52.31, 1e-12);
  EXPECT_EQ(g.quality, 4);
  EXPECT_EQ(g.satellites, 12);
  EXPECT_NEAR(g.hdop, 0.8, 1e-15);
}

TEST(CarmenReader, GgaUtcThatIsNoTimeOfDayBecomesNanAndIsCounted) {
  const std::string dir = test_dir();
  CarmenReadStats stats;
  // The datasets write the log time as utc: 1099.000 would be 00:10:99.
  const auto msgs =
      read_all(write_text(dir + "g.log",
                          "NMEAGGA 0 1099.000 0.0 N 0.0 E 0 2 99.9 0.0 0.0 0.0 0.0 0 1099.000000 gps 1099.000000\n"),
               {}, &stats);
  const auto& g = std::get<GpsFix>(msgs.at(0));
  EXPECT_TRUE(std::isnan(g.utc_s));
  EXPECT_EQ(g.quality, 0);
  EXPECT_EQ(stats.invalid_utc, 1u);
}

TEST(CarmenReader, ParamsGiveMountingAndMessages) {
  const std::string dir = test_dir();
  const std::string path = write_text(dir + "p.log",
                                      "PARAM robot_frontlaser_offset 0.3 nohost 0\n"
                                      "PARAM robot_frontlaser_side_offset -0.1 nohost 0\n"
                                      "PARAM robot_frontlaser_angular_offset 0.02 nohost 0\n"
                                      "PARAM robot_length 4.5 nohost 0\n");
  CarmenReader r(path);
  EXPECT_LT(translation_distance(r.mounting().laser_in_robot, Pose2()), 1e-15);
  CarmenMessage m;
  std::vector<CarmenParam> params;
  while (r.next(&m)) params.push_back(std::get<CarmenParam>(m));
  ASSERT_EQ(params.size(), 4u);
  EXPECT_EQ(params[3].name, "robot_length");
  EXPECT_EQ(params[3].value, "4.5");
  EXPECT_EQ(params[3].source.line, 4u);
  const Pose2 mount = r.mounting().laser_in_robot;
  EXPECT_NEAR(mount.x, 0.3, 1e-15);
  EXPECT_NEAR(mount.y, -0.1, 1e-15);
  EXPECT_NEAR(mount.heading, 0.02, 1e-15);
  EXPECT_EQ(r.stats().params, 4u);
}

TEST(CarmenReader, MalformedLineNamesFileLineAndField) {
  const std::string dir = test_dir();
  const std::string path = write_text(
      dir + "intel.log", odom_line(1.0) + odom_line(2.0) + "ROBOTLASER1 0 -1.57 3.14 0.0174 81.9 0.01 0 x 1 2\n");
  try {
    read_all(path);
    FAIL() << "no ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: ROBOTLASER1 field 'num_ranges': expected an integer, got 'x'");
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.field(), "ROBOTLASER1 field 'num_ranges'");
  }
}

TEST(CarmenReader, MalformedLinesOfEveryKind) {
  const std::string dir = test_dir();
  struct Case {
    std::string line, expected;
  };
  const std::vector<Case> cases = {
      {"ODOM 1 2\n", "ODOM field 'theta': missing field"},
      {"ODOM 1 abc 0 0 0 0 10 h 10\n", "ODOM field 'y': expected a number, got 'abc'"},
      {"ODOM 1 2 nan 0 0 0 10 h 10\n", "ODOM field 'theta': expected a finite number, got 'nan'"},
      {"ODOM 1 2 0 0 0 0 10\n", "ODOM field 'host': missing field"},
      {"ODOM 1 2 0 0 0 0 10 h 10 extra\n", "ODOM field 'end of line': unexpected extra field 'extra'"},
      {"ODOM 1 2 0 0 0 0 10 h ten\n", "ODOM field 'logger_timestamp': expected a number, got 'ten'"},
      {"FLASER -1 1 2\n", "FLASER field 'num_readings': expected a count in [2, 100000], got -1"},
      {"FLASER 3 1 2 0 0 0 0 0 0 10 h 10\n",
       "FLASER field 'timestamp': expected a number, got 'h'"},  // one range short
      {"FLASER 3 1 2.5 x 0 0 0 0 0 0 10 h 10\n", "FLASER field 'range 2': expected a number, got 'x'"},
      {"ROBOTLASER1 0 -0.5 1 0.5 50 0.01 0 3 1 2 3 2 1 1 0 0 0 0 0 0 0 0 0 0 0 1 h 1\n",
       "ROBOTLASER1 field 'num_remissions': expected 0 or num_ranges (3), got 2"},
      {"ROBOTLASER1 0 -0.5 1 0 50 0.01 0 3 1 2 3 0 0 0 0 0 0 0 0 0 0 0 0 1 h 1\n",
       "ROBOTLASER1 field 'angular_resolution': must not be zero"},
      {"ROBOTLASER1 0 -0.5 1 0.5 50 0.01 0 180.0 1\n",
       "ROBOTLASER1 field 'num_ranges': expected an integer, got '180.0'"},
      {"NMEAGGA 0 100.000 4521.3718 X 11834.5527 W 4 12 0.8 52.31 52.31 0.0 0.0 0 100 gps 100\n",
       "NMEAGGA field 'lat_orient': expected N or S, got 'X'"},
      {"NMEAGGA 0 100.000 4560.0000 N 11834.5527 W 4 12 0.8 52.31 52.31 0.0 0.0 0 100 gps 100\n",
       "NMEAGGA field 'latitude': expected ddmm.mmmm with minutes < 60, got '4560.0000'"},
      {"NMEAGGA 0 100.000 4521.3718 N 11834.5527 N 4 12 0.8 52.31 52.31 0.0 0.0 0 100 gps 100\n",
       "NMEAGGA field 'long_orient': expected E or W, got 'N'"},
      {"NMEAGGA 0 100.000 4521.3718 N 11834.5527 W a 12 0.8 52.31 52.31 0.0 0.0 0 100 gps 100\n",
       "NMEAGGA field 'quality': expected an integer, got 'a'"},
      {"NMEAGGA 0 1:00 4521.3718 N 11834.5527 W 4 12 0.8 52.31 52.31 0.0 0.0 0 100 gps 100\n",
       "NMEAGGA field 'utc': expected hhmmss.ss, got '1:00'"},
      {"PARAM robot_frontlaser_offset abc nohost 0\n",
       "PARAM field 'value': expected a number for robot_frontlaser_offset, got 'abc'"},
      {"PARAM robot_frontlaser_offset\n", "PARAM field 'value': missing field"},
  };
  for (const Case& c : cases) {
    const std::string what = error_of(dir, c.line);
    EXPECT_EQ(what, dir + "bad.log:1: " + c.expected) << c.line;
  }
}

TEST(CarmenReader, LenientModeSkipsCountsAndKeepsTheFirstWarnings) {
  const std::string dir = test_dir();
  std::string log = odom_line(1.0);
  for (int k = 0; k < 5; ++k) log += "ODOM 1 2\n";
  log += odom_line(2.0);
  const std::string path = write_text(dir + "a.log", log);
  CarmenReadOptions o;
  o.lenient = true;
  o.max_warnings = 2;
  CarmenReadStats stats;
  const auto msgs = read_all(path, o, &stats);
  EXPECT_EQ(msgs.size(), 2u);
  EXPECT_EQ(stats.malformed, 5u);
  EXPECT_EQ(stats.odometry, 2u);
  ASSERT_EQ(stats.warnings.size(), 2u);
  EXPECT_EQ(stats.warnings[0], path + ":2: ODOM field 'theta': missing field");
  EXPECT_EQ(stats.warnings[1], path + ":3: ODOM field 'theta': missing field");
  EXPECT_THROW(read_all(path), ParseError);  // strict by default
}

TEST(CarmenReader, InvalidRangesBecomeNanAndAreCounted) {
  const std::string dir = test_dir();
  CarmenReadStats stats;
  const auto msgs = read_all(
      write_text(dir + "a.log",
                 "ROBOTLASER1 0 -0.5 1 0.2 50 0.01 0 6 nan -1.0 inf 2.0 -inf NaN 0 0 0 0 0 0 0 0 0 0 0 0 1 h 1\n"),
      {}, &stats);
  const auto& s = std::get<LaserScan>(msgs.at(0));
  ASSERT_EQ(s.size(), 6u);
  for (std::size_t i : {0u, 1u, 2u, 4u, 5u}) EXPECT_TRUE(std::isnan(s.ranges_m[i])) << i;
  EXPECT_NEAR(s.ranges_m[3], 2.0f, 1e-6f);
  EXPECT_EQ(stats.invalid_ranges, 5u);
}

TEST(CarmenReader, NonIncreasingTimestampsAreDroppedPerMessageKind) {
  const std::string dir = test_dir();
  // odometry 10, 10, 9, 11 and a scan at 5 (another kind: kept).
  const std::string path =
      write_text(dir + "a.log", odom_line(10) + odom_line(10) + odom_line(9) + flaser_line(181, 5) + odom_line(11));
  CarmenReadStats stats;
  const auto msgs = read_all(path, {}, &stats);
  ASSERT_EQ(msgs.size(), 3u);
  EXPECT_NEAR(std::get<OdometryReading>(msgs[0]).timestamp_s, 10.0, 1e-12);
  EXPECT_NEAR(std::get<LaserScan>(msgs[1]).timestamp_s, 5.0, 1e-12);
  EXPECT_NEAR(std::get<OdometryReading>(msgs[2]).timestamp_s, 11.0, 1e-12);
  EXPECT_EQ(stats.non_increasing, 2u);
  EXPECT_EQ(stats.odometry, 2u);
  ASSERT_EQ(stats.warnings.size(), 2u);
  EXPECT_EQ(stats.warnings[0], path +
                                   ":2: ODOM timestamp 10.000000 does not increase over the previous odometry "
                                   "message's 10.000000 (line 1); dropped");
  CarmenReadOptions keep;
  keep.drop_non_increasing_timestamps = false;
  EXPECT_EQ(read_all(path, keep).size(), 5u);
}

TEST(CarmenReader, UnknownTypesAreSkippedAndCountedPerType) {
  const std::string dir = test_dir();
  CarmenReadStats stats;
  const auto msgs =
      read_all(write_text(dir + "a.log",
                          "RAWLASER1 0 1 2\n\n# note\nTRUEPOS 0 0 0 0 0 0 1 h 1\n   \nRAWLASER1 x\n" + odom_line(1)),
               {}, &stats);
  EXPECT_EQ(msgs.size(), 1u);
  EXPECT_EQ(stats.unknown, 3u);
  ASSERT_EQ(stats.unknown_by_type.size(), 2u);
  EXPECT_EQ(stats.unknown_by_type.at("RAWLASER1"), 2u);
  EXPECT_EQ(stats.unknown_by_type.at("TRUEPOS"), 1u);
  EXPECT_EQ(stats.comments, 3u);  // blank, "# note", whitespace only
  EXPECT_EQ(stats.lines, 7u);
}

TEST(CarmenReader, GzipAndPlainGiveTheSameMessages) {
  const std::string dir = test_dir();
  const std::string log = std::string(kGga) + odom_line(100.5) + kRobotLaser;
  for (const std::string& path : {write_text(dir + "a.log", log), write_gzip(dir + "a.log.gz", log),
                                  write_gzip(dir + "gzip_without_suffix", log)}) {
    CarmenReadStats stats;
    const auto msgs = read_all(path, {}, &stats);
    ASSERT_EQ(msgs.size(), 3u) << path;
    EXPECT_NEAR(std::get<GpsFix>(msgs[0]).latitude_deg, 45.0 + 21.3718 / 60.0, 1e-12);
    EXPECT_NEAR(std::get<OdometryReading>(msgs[1]).timestamp_s, 100.5, 1e-12);
    EXPECT_NEAR(std::get<LaserScan>(msgs[2]).ranges_m[2], 3.25f, 1e-6f);
    EXPECT_EQ(stats.scans(), 1u);
  }
}

TEST(CarmenReader, ReadsStandardInput) {
  const std::string dir = test_dir();
  const std::string path = write_gzip(dir + "in.log.gz", odom_line(1) + odom_line(2));
  const int saved = dup(STDIN_FILENO);
  const int fd = open(path.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  dup2(fd, STDIN_FILENO);
  close(fd);
  std::size_t n = 0;
  std::string name;
  try {
    CarmenReader r("-");
    CarmenMessage m;
    while (r.next(&m)) ++n;
    name = r.path();
  } catch (...) {
    dup2(saved, STDIN_FILENO);
    throw;
  }
  dup2(saved, STDIN_FILENO);
  close(saved);
  EXPECT_EQ(n, 2u);
  EXPECT_EQ(name, "-");
}

TEST(CarmenReader, EmptyFileHasNoMessagesAndReadDriveSaysNoScans) {
  const std::string dir = test_dir();
  const std::string path = write_text(dir + "empty.log", "");
  CarmenReadStats stats;
  EXPECT_TRUE(read_all(path, {}, &stats).empty());
  EXPECT_EQ(stats.lines, 0u);
  try {
    read_drive(path);
    FAIL() << "no ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": contains no laser scans");
  }
}

TEST(CarmenReader, ReadDriveCollectsEveryKind) {
  const std::string dir = test_dir();
  CarmenReadStats stats;
  const Drive d = read_drive(write_text(dir + "a.log", "PARAM robot_frontlaser_offset 0.25 nohost 0\n" +
                                                           std::string(kGga) + odom_line(100.5) + kRobotLaser),
                             {}, &stats);
  EXPECT_EQ(d.scans.size(), 1u);
  EXPECT_EQ(d.odometry.size(), 1u);
  EXPECT_EQ(d.gps.size(), 1u);
  EXPECT_NEAR(d.mounting.laser_in_robot.x, 0.25, 1e-15);
  EXPECT_EQ(stats.params, 1u);
}

TEST(CarmenReader, TruncatedGzipIsAFileErrorNamingTheFile) {
  const std::string dir = test_dir();
  std::string log;
  for (int k = 0; k < 2000; ++k) log += flaser_line(181, k + 1.0);
  const std::string whole = test::read_bytes(write_gzip(dir + "whole.log.gz", log));
  const std::string path = write_text(dir + "cut.log.gz", whole.substr(0, whole.size() / 2));
  CarmenReader r(path);
  CarmenMessage m;
  double last_t = 0.0;
  std::uint64_t n = 0;
  try {
    while (r.next(&m)) last_t = std::get<LaserScan>(m).timestamp_s, ++n;
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("truncated gzip stream"), std::string::npos) << e.what();
  }
  // The complete lines before the cut were delivered, in order; the cut one was not.
  EXPECT_GT(n, 500u);
  EXPECT_LT(n, 2000u);
  EXPECT_NEAR(last_t, static_cast<double>(n), 1e-9);
}

TEST(CarmenReader, DirectoryIsAFileError) {
  const std::string dir = test_dir();
  EXPECT_THROW(read_all(dir), FileError);
}

TEST(CarmenReader, MissingFileIsAFileError) {
  const std::string dir = test_dir();
  try {
    CarmenReader r(dir + "nope.log");
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), dir + "nope.log");
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
}

TEST(CarmenReader, CrLfTabsAndALastLineWithoutNewline) {
  const std::string dir = test_dir();
  const auto msgs = read_all(write_text(dir + "a.log", "ODOM\t1 2 0 0 0 0 1 h 1\r\nODOM 1 2 0 0 0 0 2 h 2"));
  ASSERT_EQ(msgs.size(), 2u);
  EXPECT_NEAR(std::get<OdometryReading>(msgs[1]).timestamp_s, 2.0, 1e-12);
}

TEST(CarmenReader, LongLogAcrossBufferBoundaries) {
  // 4 MB of text: lines straddle the reader's 256 KiB chunks many times.
  const std::string dir = test_dir();
  std::string log;
  const int kScans = 2000;
  for (int k = 0; k < kScans; ++k) {
    std::string line = "ROBOTLASER1 0 -1.5707963 3.1415926 0.0087266 81.9 0.01 0 361";
    for (int i = 0; i < 361; ++i) line += " " + std::to_string(k) + "." + std::to_string(i % 1000);
    line += " 0 0 0 0 0 0 0 0 0 0 0 0 " + std::to_string(k + 1) + " laser " + std::to_string(k + 1) + "\n";
    log += line;
  }
  for (const std::string& path : {write_text(dir + "big.log", log), write_gzip(dir + "big.log.gz", log)}) {
    CarmenReader r(path);
    CarmenMessage m;
    int k = 0;
    while (r.next(&m)) {
      const auto& s = std::get<LaserScan>(m);
      ASSERT_EQ(s.size(), 361u);
      ASSERT_NEAR(s.ranges_m[0], static_cast<float>(k), 1e-3f);
      ASSERT_NEAR(s.ranges_m[360], static_cast<float>(k + 0.36), 1e-3f);
      ASSERT_NEAR(s.timestamp_s, k + 1.0, 1e-9);
      ASSERT_EQ(s.source.line, static_cast<std::uint64_t>(k + 1));
      ++k;
    }
    EXPECT_EQ(k, kScans);
  }
}

TEST(CarmenReader, ReusesScanBuffersWhenTheMessageIsReused) {
  const std::string dir = test_dir();
  CarmenReader r(write_text(dir + "a.log", flaser_line(361, 1) + odom_line(1) + flaser_line(361, 2) +
                                               flaser_line(361, 3) + flaser_line(361, 4)));
  CarmenMessage m;
  auto ranges = [&m]() { return std::get<LaserScan>(m).ranges_m.data(); };
  ASSERT_TRUE(r.next(&m));
  const float* a = ranges();
  ASSERT_TRUE(r.next(&m));  // ODOM: the scan's buffer goes back to the reader
  ASSERT_TRUE(r.next(&m));
  EXPECT_EQ(ranges(), a);   // ... and carries the next scan
  ASSERT_TRUE(r.next(&m));  // a second buffer: one in the message, one in the reader
  EXPECT_NE(ranges(), a);
  ASSERT_TRUE(r.next(&m));
  EXPECT_EQ(ranges(), a);  // they alternate, no new allocation
  EXPECT_NEAR(std::get<LaserScan>(m).timestamp_s, 4.0, 1e-12);
}

}  // namespace
}  // namespace umbra::io
