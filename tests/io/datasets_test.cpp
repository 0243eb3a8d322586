// End-to-end reading of the real benchmark drives in UMBRA_DATASETS (skipped when
// the folder is absent). Counts are those of the datasets' README and of the logs
// themselves (zcat LOG | awk '{print $1}' | sort | uniq -c).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/angles.hpp"
#include "geo/local_frame.hpp"
#include "io/carmen_reader.hpp"
#include "io/error.hpp"
#include "io/pose_file.hpp"
#include "io_test_util.hpp"

namespace umbra::io {
namespace {

struct DatasetCase {
  const char* name;    // log file name without ".log.gz"
  const char* origin;  // origin file
  std::size_t scans, beams, gps, rtk_fixes;
  double increment_rad;
};

class Dataset : public ::testing::TestWithParam<DatasetCase> {
 protected:
  std::string file(const std::string& name) const { return test::datasets() + "/" + name; }
  void SetUp() override {
    if (!test::exists(file(std::string(GetParam().name) + ".log.gz")))
      GTEST_SKIP() << "dataset " << GetParam().name << " not found in " << test::datasets();
  }
};

TEST_P(Dataset, CountsGeometryAndMounting) {
  const DatasetCase& c = GetParam();
  CarmenReadStats stats;
  const Drive d = read_drive(file(std::string(c.name) + ".log.gz"), {}, &stats);
  EXPECT_EQ(d.scans.size(), c.scans);
  EXPECT_EQ(stats.robotlaser, c.scans);
  EXPECT_EQ(stats.flaser, 0u);
  EXPECT_EQ(d.odometry.size(), c.scans);  // one ODOM per scan
  EXPECT_EQ(d.gps.size(), c.gps);
  EXPECT_EQ(stats.params, 3u);
  EXPECT_EQ(stats.comments, 2u);
  EXPECT_EQ(stats.unknown, 0u);
  EXPECT_EQ(stats.malformed, 0u);
  EXPECT_EQ(stats.non_increasing, 0u);
  EXPECT_EQ(stats.lines, 5u + 2u * c.scans + c.gps);
  EXPECT_LT(translation_distance(d.mounting.laser_in_robot, Pose2()), 1e-12);
  EXPECT_LT(heading_distance(d.mounting.laser_in_robot, Pose2()), 1e-12);
  std::size_t rtk = 0;
  for (const GpsFix& g : d.gps) rtk += g.quality == 4;
  EXPECT_EQ(rtk, c.rtk_fixes);
  for (const LaserScan& s : d.scans) {
    ASSERT_EQ(s.size(), c.beams);
    EXPECT_NEAR(s.angle_min_rad, -kPi / 2, 1e-6);
    EXPECT_NEAR(s.angle_increment_rad, c.increment_rad, 1e-6);
    EXPECT_NEAR(s.max_range_m, 80.0, 1e-12);  // logged 81.9, capped
    EXPECT_TRUE(s.has_odometry_pose);
    EXPECT_LT(translation_distance(s.laser_in_robot, Pose2()), 1e-9);
  }
}

TEST_P(Dataset, FirstRtkFixAgreesWithTheGroundTruthAtTheOrigin) {
  const DatasetCase& c = GetParam();
  const Drive d = read_drive(file(std::string(c.name) + ".log.gz"));
  const Trajectory gt = read_tum(file(std::string(c.name) + ".gt.tum"));
  ASSERT_EQ(gt.size(), c.scans);
  const geo::LocalFrame frame(read_origin(file(c.origin)));
  ASSERT_FALSE(d.gps.empty());
  const GpsFix& g = d.gps.front();
  ASSERT_EQ(g.quality, 4);
  // The antenna is at the robot origin; the first fix and the first pose share a
  // timestamp. RTK (2 cm) plus the 1e-4 minute quantisation (0.19 m north, 0.13 m east).
  EXPECT_NEAR(g.timestamp_s, gt.front().timestamp_s, 1e-6);
  const Eigen::Vector3d enu = frame.to_enu({g.latitude_deg, g.longitude_deg, g.altitude_m});
  EXPECT_NEAR(enu.x(), gt.front().pose.x, 0.1);
  EXPECT_NEAR(enu.y(), gt.front().pose.y, 0.15);
}

INSTANTIATE_TEST_SUITE_P(
    Drives, Dataset,
    ::testing::Values(DatasetCase{"intel-map", "intel.origin", 455, 180, 853, 44, kPi / 180},
                      DatasetCase{"intel-loc", "intel.origin", 455, 180, 853, 25, kPi / 180},
                      DatasetCase{"freiburg-campus-map", "freiburg-campus.origin", 1004, 360, 1927, 34, kPi / 360},
                      DatasetCase{"freiburg-campus-loc", "freiburg-campus.origin", 1004, 360, 1927, 16, kPi / 360}),
    [](const auto& test_info) {
      std::string n = test_info.param.name;
      for (char& ch : n)
        if (ch == '-') ch = '_';
      return n;
    });

TEST(DatasetLogWithoutScans, ReadDriveThrows) {
  // A GGA and an ODOM line, without any scan.
  const std::string path = test::write_text(
      test::test_dir() + "no_scans.log",
      "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
      "NMEAGGA 0 100.000 4521.3718 N 11834.5527 W 4 12 0.8 52.31 52.31 0.0 0.0 0 100.000000 gps 100.000000\n"
      "ODOM 0.000000 0.000000 0.000000 0 0 0 100.000000 robot 100.000000\n");
  CarmenReadStats stats;
  try {
    read_drive(path, {}, &stats);
    FAIL() << "no ParseError";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("contains no laser scans"), std::string::npos) << e.what();
  }
  EXPECT_EQ(stats.scans(), 0u);
  EXPECT_EQ(stats.gps, 1u);
}

}  // namespace
}  // namespace umbra::io
