// The laser mounting of a log that declares one (CARMEN PARAM lines) against the
// configuration's (mounting.*): the log's wins by default, mounting.source=config makes
// the configuration's win (a log that declares its mounting wrongly), and either way the
// programs say on stderr which one they use when the two differ. The synthetic city
// block (tests/mapper/block_drive_log.hpp), whose log declares a laser at the robot origin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"
#include "mapper/block_drive_log.hpp"
#include "support/tool_run.hpp"

namespace umbra {
namespace {

namespace fs = std::filesystem;
const std::string kBin = UMBRA_BIN_DIR;

/// Headings of a pose CSV's rows (io/pose_file.hpp's reader).
std::vector<double> headings(const fs::path& csv) {
  std::vector<double> h;
  for (const io::PoseRow& r : io::read_pose_csv(csv.string()).rows) h.push_back(r.pose.heading);
  return h;
}

class MountingSource : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("umbra_mounting_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    testing::BlockDriveLog spec;
    spec.poses = 120;  // most of the first lap
    testing::write_block_drive_log(dir_ / "block.log", spec);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static int run(const std::string& cmd, std::string* err) {
    return testing::run_keeping_stderr(cmd, dir_ / "stderr.txt", err);
  }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path MountingSource::dir_;

constexpr double kYaw = 0.05;  // rad: the configuration's laser yaw; the log says 0
const std::string kSetYaw = " --set mounting.laser_heading_rad=0.05";

TEST_F(MountingSource, TheLogsMountingWinsByDefaultAndTheConfigurationsWithSourceConfig) {
  const std::string log = kBin + "/mapper --no-picture --quiet --log " + p("block.log");
  std::string err;
  ASSERT_EQ(run(log + " --out " + p("log.map"), &err), 0) << err;
  EXPECT_EQ(err.find("places the laser"), std::string::npos) << "they agree: no note\n" << err;
  ASSERT_EQ(run(log + " --out " + p("default.map") + kSetYaw, &err), 0) << err;
  EXPECT_NE(err.find("the log's is used"), std::string::npos) << err;
  ASSERT_EQ(run(log + " --out " + p("config.map") + kSetYaw + " --set mounting.source=config", &err), 0) << err;
  EXPECT_NE(err.find("the configuration's is used"), std::string::npos) << err;
  EXPECT_NEAR(io::read_map(p("default.map")).mounting.laser_in_robot.heading, 0.0, 1e-12);
  EXPECT_NEAR(io::read_map(p("config.map")).mounting.laser_in_robot.heading, kYaw, 1e-12);
}

TEST_F(MountingSource, TheLocalizerTurnsItsHeadingByTheConfiguredYawOnlyWithSourceConfig) {
  std::string err;
  ASSERT_EQ(run(kBin + "/mapper --no-picture --quiet --log " + p("block.log") + " --out " + p("loc.map"), &err), 0)
      << err;
  const std::string loc = kBin + "/localizer --quiet --map " + p("loc.map") + " --log " + p("block.log");
  ASSERT_EQ(run(loc + " --poses " + p("log.csv") + kSetYaw, &err), 0) << err;
  EXPECT_NE(err.find("the log's is used"), std::string::npos) << err;
  ASSERT_EQ(run(loc + " --poses " + p("config.csv") + kSetYaw + " --set mounting.source=config", &err), 0) << err;
  EXPECT_NE(err.find("the configuration's is used"), std::string::npos) << err;
  // A laser yawed by +kYaw on the robot sees the map turned: the robot's heading in the
  // map comes out kYaw less. The median over the drive (the first scans start alike).
  const std::vector<double> a = headings(p("log.csv")), b = headings(p("config.csv"));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 50u);
  std::vector<double> d;
  for (std::size_t k = 0; k < a.size(); ++k) d.push_back(wrap_angle(b[k] - a[k]));
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  EXPECT_NEAR(d[d.size() / 2], -kYaw, 0.01);
}

}  // namespace
}  // namespace umbra
