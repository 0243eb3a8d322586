#include "io/pose_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/angles.hpp"
#include "io/error.hpp"
#include "io_test_util.hpp"

namespace umbra::io {
namespace {

using test::read_bytes;
using test::test_dir;
using test::write_text;

PoseTable sample_table() {
  PoseTable t;
  t.extra_columns = {"sigma_x", "status"};
  PoseRow a;
  a.timestamp_s = 100.123456;
  a.pose = Pose2(12.34567, -8.76543, 3.1);
  a.latitude_deg = 45.356196123;
  a.longitude_deg = -118.575878456;
  a.extra = {"0.05", "tracking"};
  PoseRow b;
  b.timestamp_s = 101.5;
  b.pose = Pose2(-0.00004, 1e3, -3.1);
  b.extra = {"0.5", "lost"};  // latitude/longitude unknown
  t.rows = {a, b};
  return t;
}

template <typename F>
std::string parse_error(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PoseCsv, WriteThenReadRoundTrip) {
  const std::string path = test_dir() + "poses.csv";
  const PoseTable t = sample_table();
  write_pose_csv(path, t);
  EXPECT_EQ(read_bytes(path).substr(0, 58), "timestamp,x,y,heading,latitude,longitude,sigma_x,status\n10");
  const PoseTable back = read_pose_csv(path);
  EXPECT_EQ(back.extra_columns, t.extra_columns);
  ASSERT_EQ(back.rows.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const PoseRow& r = back.rows[k];
    EXPECT_NEAR(r.timestamp_s, t.rows[k].timestamp_s, 5e-7);
    EXPECT_LT(translation_distance(r.pose, t.rows[k].pose), 1e-4);  // x, y to 0.1 mm
    EXPECT_LT(heading_distance(r.pose, t.rows[k].pose), 5e-7);
    EXPECT_EQ(r.extra, t.rows[k].extra);
  }
  EXPECT_NEAR(back.rows[0].latitude_deg, 45.356196123, 5e-10);
  EXPECT_NEAR(back.rows[0].longitude_deg, -118.575878456, 5e-10);
  EXPECT_TRUE(std::isnan(back.rows[1].latitude_deg));
  EXPECT_TRUE(std::isnan(back.rows[1].longitude_deg));
}

TEST(PoseCsv, EmptyOrNanLatitudeIsUnknownAndHeadingIsWrapped) {
  const std::string path = write_text(test_dir() + "p.csv",
                                      "timestamp,x,y,heading,latitude,longitude\n"
                                      "1,2,3,7.0,,\n"
                                      "2,2,3,0.5,NaN,nan\r\n"
                                      "\n");
  const PoseTable t = read_pose_csv(path);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_NEAR(t.rows[0].pose.heading, 7.0 - 2 * kPi, 1e-12);
  EXPECT_TRUE(std::isnan(t.rows[0].latitude_deg));
  EXPECT_TRUE(std::isnan(t.rows[1].longitude_deg));
}

TEST(PoseCsv, MalformedFilesNameFileLineAndColumn) {
  const std::string dir = test_dir();
  const std::string p1 = write_text(dir + "1.csv", "time,x,y,heading,latitude,longitude\n1,2,3,4,,\n");
  EXPECT_EQ(parse_error([&] { read_pose_csv(p1); }),
            p1 + ":1: header: expected the columns 'timestamp,x,y,heading,latitude,longitude' first, got "
                 "'time,x,y,heading,latitude,longitude'");
  const std::string p2 = write_text(dir + "2.csv", "timestamp,x,y,heading,latitude,longitude,s\n1,2,3,4,,,a\n1,2,3\n");
  EXPECT_EQ(parse_error([&] { read_pose_csv(p2); }), p2 + ":3: expected 7 columns as in the header, got 3");
  const std::string p3 = write_text(dir + "3.csv", "timestamp,x,y,heading,latitude,longitude\n1,abc,3,4,,\n");
  EXPECT_EQ(parse_error([&] { read_pose_csv(p3); }), p3 + ":2: column 'x': expected a finite number, got 'abc'");
  const std::string p4 = write_text(dir + "4.csv", "timestamp,x,y,heading,latitude,longitude\n1,2,3,4,95,0\n");
  EXPECT_EQ(parse_error([&] { read_pose_csv(p4); }), p4 + ":2: column 'latitude': out of range [-90, 90]");
  const std::string p5 = write_text(dir + "5.csv", "timestamp,x,y,heading\n");
  EXPECT_NE(parse_error([&] { read_pose_csv(p5); }).find(":1: header:"), std::string::npos);
  const std::string p6 = write_text(dir + "6.csv", "");
  EXPECT_EQ(parse_error([&] { read_pose_csv(p6); }), p6 + ": header: empty file, expected a header");
  const std::string p7 = write_text(dir + "7.csv", "timestamp,x,y,heading,latitude,longitude\n1,2,3,inf,,\n");
  EXPECT_EQ(parse_error([&] { read_pose_csv(p7); }), p7 + ":2: column 'heading': expected a finite number, got 'inf'");
}

TEST(PoseCsvWriter, RejectsRowsItCouldNotReadBack) {
  const std::string dir = test_dir();
  PoseCsvWriter w(dir + "p.csv", {"status"});
  PoseRow r;
  EXPECT_THROW(w.write(r), std::invalid_argument);  // no extra value
  r.extra = {"a,b"};
  EXPECT_THROW(w.write(r), std::invalid_argument);  // a comma inside a value
  r.extra = {"ok"};
  r.pose.x = std::nan("");
  EXPECT_THROW(w.write(r), std::invalid_argument);
  EXPECT_THROW(PoseCsvWriter(dir + "q.csv", {"bad\ncolumn"}), std::invalid_argument);
  EXPECT_THROW(PoseCsvWriter(dir + "no/such/dir.csv", {}), FileError);
}

TEST(PoseCsvWriter, LineBufferedRowsReachTheFileImmediately) {
  const std::string path = test_dir() + "live.csv";
  PoseCsvWriter w(path, {"status"}, true);
  PoseRow r;
  r.timestamp_s = 5.0;
  r.extra = {"ok"};
  w.write(r);
  // Not closed yet: the row is already on disk.
  EXPECT_EQ(read_bytes(path),
            "timestamp,x,y,heading,latitude,longitude,status\n5.000000,0.0000,0.0000,0.000000,nan,nan,ok\n");
  w.close();
}

TEST(PoseCsvWriter, DashIsStandardOutput) {
  ::testing::internal::CaptureStdout();
  {
    PoseCsvWriter w("-", {}, true);
    PoseRow r;
    r.timestamp_s = 1.0;
    r.pose = Pose2(1.0, 2.0, 0.5);
    w.write(r);
    w.close();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout(),
            "timestamp,x,y,heading,latitude,longitude\n1.000000,1.0000,2.0000,0.500000,nan,nan\n");
}

TEST(Tum, WriteThenReadRoundTripAcrossPi) {
  const std::string path = test_dir() + "t.tum";
  Trajectory traj;
  const double headings[] = {0.0, 1.0, kPi - 1e-7, -kPi + 1e-7, kPi, -2.5};
  for (int k = 0; k < 6; ++k) traj.push_back({100.0 + k, Pose2(k * 1.5, -k * 0.25, headings[k])});
  write_tum(path, traj);
  const Trajectory back = read_tum(path);
  ASSERT_EQ(back.size(), traj.size());
  for (std::size_t k = 0; k < traj.size(); ++k) {
    EXPECT_NEAR(back[k].timestamp_s, traj[k].timestamp_s, 5e-7);
    EXPECT_LT(translation_distance(back[k].pose, traj[k].pose), 1e-4);
    EXPECT_LT(heading_distance(back[k].pose, traj[k].pose), 5e-9) << k;
  }
}

TEST(Tum, YawOfGeneralQuaternions) {
  // q = q_yaw(0.7) * q_roll(0.3): yaw (Z-Y-X convention) stays 0.7.
  const double cy = std::cos(0.35), sy = std::sin(0.35), cr = std::cos(0.15), sr = std::sin(0.15);
  const double qw = cy * cr, qx = cy * sr, qy = sy * sr, qz = sy * cr;
  char line[256];
  std::snprintf(line, sizeof(line), "# timestamp x y z qx qy qz qw\n1 0 0 0 %.17g %.17g %.17g %.17g\n", qx, qy, qz, qw);
  // Not normalised (scaled by 2): the yaw is the same.
  std::snprintf(line + std::strlen(line), sizeof(line) - std::strlen(line), "2 0 0 0 0 0 %.17g %.17g\n",
                2 * std::sin(-1.2), 2 * std::cos(-1.2));
  const Trajectory t = read_tum(write_text(test_dir() + "q.tum", line));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0].pose.heading, 0.7, 1e-12);
  EXPECT_NEAR(t[1].pose.heading, -2.4, 1e-12);
}

TEST(Tum, MalformedFiles) {
  const std::string dir = test_dir();
  const std::string p1 = write_text(dir + "1.tum", "# header\n1 2 3 0 0 0 0 1\n1 2 3 0 0 0 1\n");
  EXPECT_EQ(parse_error([&] { read_tum(p1); }), p1 + ":3: expected 8 numbers (timestamp x y z qx qy qz qw), got 7");
  const std::string p2 = write_text(dir + "2.tum", "1 2 3 0 0 0 x 1\n");
  EXPECT_EQ(parse_error([&] { read_tum(p2); }), p2 + ":1: column 'qz': expected a finite number, got 'x'");
  const std::string p3 = write_text(dir + "3.tum", "1 2 3 0 0 0 0 0\n");
  EXPECT_EQ(parse_error([&] { read_tum(p3); }), p3 + ":1: column 'qw': the quaternion is zero");
}

TEST(ReadPoses, SniffsCsvAndTum) {
  const std::string dir = test_dir();
  write_pose_csv(dir + "a.csv", sample_table());
  const PoseTable csv = read_poses(dir + "a.csv");
  EXPECT_EQ(csv.extra_columns.size(), 2u);
  EXPECT_EQ(csv.rows.size(), 2u);
  const PoseTable tum = read_poses(write_text(dir + "a.tum", "# comment\n\n1 2 3 0 0 0 0 1\n2 4 5 0 0 0 1 0\n"));
  EXPECT_TRUE(tum.extra_columns.empty());
  ASSERT_EQ(tum.rows.size(), 2u);
  EXPECT_NEAR(tum.rows[1].pose.x, 4.0, 1e-15);
  EXPECT_NEAR(std::abs(tum.rows[1].pose.heading), kPi, 1e-12);
  EXPECT_TRUE(std::isnan(tum.rows[1].latitude_deg));
}

TEST(Origin, WriteThenReadAndTheDatasetsFormat) {
  const std::string dir = test_dir();
  write_origin(dir + "o.origin", {45.356196123, -118.575878456, 40.25});
  EXPECT_EQ(read_bytes(dir + "o.origin"), "45.356196123 -118.575878456 40.250\n");
  const auto o = read_origin(dir + "o.origin");
  EXPECT_NEAR(o.latitude_deg, 45.356196123, 1e-12);
  EXPECT_NEAR(o.longitude_deg, -118.575878456, 1e-12);
  EXPECT_NEAR(o.altitude_m, 40.25, 1e-12);
  const auto d = read_origin(write_text(dir + "site.origin", "45.35620000 -118.57588000 40.00\n"));
  EXPECT_NEAR(d.longitude_deg, -118.57588, 1e-12);
}

TEST(Origin, MalformedFiles) {
  const std::string dir = test_dir();
  const std::string p1 = write_text(dir + "1", "45.3 -118.5\n");
  EXPECT_EQ(parse_error([&] { read_origin(p1); }), p1 + ":1: expected 'latitude longitude altitude', got 2 fields");
  const std::string p2 = write_text(dir + "2", "91 0 0\n");
  EXPECT_EQ(parse_error([&] { read_origin(p2); }), p2 + ":1: column 'latitude': out of range [-90, 90]");
  const std::string p3 = write_text(dir + "3", "47 8 280\n48 8 280\n");
  EXPECT_EQ(parse_error([&] { read_origin(p3); }), p3 + ":2: unexpected second line; an origin file holds one point");
  const std::string p4 = write_text(dir + "4", "47 east 280\n");
  EXPECT_EQ(parse_error([&] { read_origin(p4); }), p4 + ":1: column 'longitude': expected a finite number, got 'east'");
  EXPECT_THROW(read_origin(dir + "missing"), FileError);
}

}  // namespace
}  // namespace umbra::io
