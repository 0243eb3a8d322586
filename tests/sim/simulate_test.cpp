// End to end: the simulate program on config/worlds/street.yaml, read back with the
// log and pose readers.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/carmen_reader.hpp"
#include "io/pose_file.hpp"
#include "support/tool_run.hpp"

namespace umbra {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("umbra_simulate_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

int run(const std::string& args, const fs::path& stderr_file) {
  const std::string cmd = std::string(UMBRA_BIN_DIR) + "/simulate " + args + " >/dev/null 2>" + stderr_file.string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using testing::slurp;

const std::string kStreet = std::string(UMBRA_SOURCE_DIR) + "/config/worlds/street.yaml";

class Simulate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = temp_dir("a");
    status_ = run("--world " + kStreet + " --out " + dir_.string() + " --seed 3", dir_.string() + ".err");
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    fs::remove(dir_.string() + ".err");
  }
  static fs::path dir_;
  static int status_;
};
fs::path Simulate::dir_;
int Simulate::status_ = -1;

TEST_F(Simulate, WritesTheDatasetLayout) {
  ASSERT_EQ(status_, 0) << slurp(dir_.string() + ".err");
  for (const char* f : {"street-map.log.gz", "street-loc.log.gz", "street-map.gt.tum", "street-loc.gt.tum",
                        "street.origin"})
    EXPECT_TRUE(fs::is_regular_file(dir_ / f)) << f;
  const std::string err = slurp(dir_.string() + ".err");
  EXPECT_NE(err.find("street-map.log.gz"), std::string::npos) << err;
  EXPECT_NE(err.find("scans"), std::string::npos) << err;
  const geo::GeodeticPoint origin = io::read_origin((dir_ / "street.origin").string());
  EXPECT_NEAR(origin.latitude_deg, 31.2005, 1e-9);
  EXPECT_NEAR(origin.longitude_deg, 121.4310, 1e-9);
}

TEST_F(Simulate, LogsAndGroundTruthAgree) {
  ASSERT_EQ(status_, 0);
  for (const std::string drive : {"map", "loc"}) {
    io::CarmenReadStats stats;
    const Drive d = io::read_drive((dir_ / ("street-" + drive + ".log.gz")).string(), {}, &stats);
    const Trajectory gt = io::read_tum((dir_ / ("street-" + drive + ".gt.tum")).string());
    EXPECT_EQ(stats.malformed, 0u);
    EXPECT_EQ(stats.invalid_ranges, 0u);
    ASSERT_GT(d.scans.size(), 500u) << drive;
    EXPECT_EQ(d.scans.size(), gt.size()) << drive;
    EXPECT_EQ(d.odometry.size(), gt.size()) << drive;
    EXPECT_EQ(stats.params, 3u);  // the mounting
    for (std::size_t i = 0; i < gt.size(); ++i) {
      ASSERT_NEAR(d.scans[i].timestamp_s, gt[i].timestamp_s, 1e-5) << drive << " scan " << i;
      ASSERT_EQ(d.scans[i].size(), 361u);
      ASSERT_TRUE(d.scans[i].has_odometry_pose);
    }
    EXPECT_NEAR(d.scans.front().angle_min_rad, -kPi / 2, 1e-9);
    EXPECT_NEAR(d.scans.front().max_range_m, 80.0, 1e-9);
    // The path is about 1 km, and dead reckoning has drifted off the truth.
    double length = 0.0;
    for (std::size_t i = 1; i < gt.size(); ++i) length += translation_distance(gt[i - 1].pose, gt[i].pose);
    EXPECT_GT(length, 950.0) << drive;
    EXPECT_LT(length, 1100.0) << drive;
    const Pose2 dead_reckoned = gt.front().pose.compose(d.odometry.back().pose);
    EXPECT_GT(translation_distance(dead_reckoned, gt.back().pose), 2.0) << drive;
    // GPS: a fix a second; RTK at the entry, and at the exit for the mapping drive only.
    ASSERT_GT(d.gps.size(), 200u);
    EXPECT_EQ(d.gps.front().quality, 4);
    EXPECT_EQ(d.gps[d.gps.size() / 2].quality, 0);
    EXPECT_EQ(d.gps.back().quality, drive == "map" ? 4 : 0) << drive;
  }
}

TEST_F(Simulate, SameSeedSameFilesOtherSeedOtherNoise) {
  ASSERT_EQ(status_, 0);
  const fs::path same = temp_dir("b"), other = temp_dir("c");
  ASSERT_EQ(run("--world " + kStreet + " --out " + same.string() + " --seed 3", same.string() + ".err"), 0);
  ASSERT_EQ(run("--world " + kStreet + " --out " + other.string() + " --seed=4", other.string() + ".err"), 0);
  EXPECT_EQ(slurp(dir_ / "street-map.log.gz"), slurp(same / "street-map.log.gz"));
  EXPECT_EQ(slurp(dir_ / "street-loc.log.gz"), slurp(same / "street-loc.log.gz"));
  EXPECT_NE(slurp(dir_ / "street-map.log.gz"), slurp(other / "street-map.log.gz"));
  EXPECT_EQ(slurp(dir_ / "street-map.gt.tum"), slurp(other / "street-map.gt.tum"));  // the truth does not depend on the seed
  for (const auto& p : {same, other}) {
    fs::remove_all(p);
    fs::remove(p.string() + ".err");
  }
}

TEST(SimulateWorlds, FaultsAndMoversAreReported) {
  const fs::path dir = temp_dir("e");
  const std::string worlds = std::string(UMBRA_SOURCE_DIR) + "/config/worlds/";
  const fs::path err = dir.string() + ".err";
  ASSERT_EQ(run("--world " + worlds + "street-gps-faults.yaml --out " + dir.string(), err), 0) << slurp(err);
  std::string report = slurp(err);
  EXPECT_NE(report.find("13 good, 15 float, 2 multipath, 0 dropout, 276 blocked"), std::string::npos) << report;
  EXPECT_TRUE(fs::is_regular_file(dir / "street-gps-faults-map.log.gz"));
  io::CarmenReadStats stats;
  const Drive d = io::read_drive((dir / "street-gps-faults-map.log.gz").string(), {}, &stats);
  EXPECT_EQ(stats.malformed, 0u);
  std::size_t floats = 0;
  for (const GpsFix& f : d.gps) floats += f.quality == 5;
  EXPECT_EQ(floats, 15u);
  ASSERT_EQ(run("--world " + worlds + "street-movers.yaml --out " + dir.string(), err), 0) << slurp(err);
  report = slurp(err);
  EXPECT_NE(report.find("45 movers"), std::string::npos) << report;
  EXPECT_NE(report.find("% movers, "), std::string::npos) << report;
  fs::remove_all(dir);
  fs::remove(err);
}

TEST(SimulateUsage, BadInputExitsTwoWithAReason) {
  const fs::path dir = temp_dir("d");
  fs::create_directories(dir);
  const fs::path err = dir / "err.txt";
  EXPECT_EQ(run("--out " + dir.string(), err), 2);
  EXPECT_NE(slurp(err).find("--world"), std::string::npos) << slurp(err);
  EXPECT_EQ(run("--world " + kStreet + " --out " + dir.string() + " --seed -1", err), 2);
  EXPECT_NE(slurp(err).find("--seed"), std::string::npos) << slurp(err);
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "name: bad\norigin: {latitude_deg: 95, longitude_deg: 0}\n";
  EXPECT_EQ(run("--world " + bad.string() + " --out " + dir.string(), err), 2);
  EXPECT_NE(slurp(err).find("bad.yaml:2: origin.latitude_deg"), std::string::npos) << slurp(err);
  EXPECT_EQ(run("--help", err), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace umbra
