// The mapper and the localizer on the same drive as CARMEN log and as ROS 1 bag (written
// in the setup by python3-rosbag): the same map frames (positions within 1 cm) and the
// same localization; and the documented exit 2 on bad bags. Drives: the simulated
// street (simulate) and, when ../shared/datasets is there, the intel drives.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "rosbag/bag_support.hpp"

namespace umbra::rosbag_test {
namespace {

namespace fs = std::filesystem;
using faults::bin;

constexpr double kSameMap_m = 0.01;         // the bound on the frames
constexpr double kSameLocalization_m = 0.01;

struct Drives {
  std::string map_log, loc_log;
  std::vector<std::string> config;  // extra mapper / localizer options
  std::vector<std::string> localizer_config = {};  // extra localizer options
};

void report(const std::string& what, const PoseDiff& d) {
  std::printf("[ measured ] %s: %zu rows, max %.2e m, %.2e rad apart\n", what.c_str(), d.rows, d.max_translation_m,
              d.max_heading_rad);
  std::fflush(stdout);
}

/// Maps and localizes `d` once from the CARMEN logs and once from their bags.
void expect_same_results(const std::string& name, const Drives& d) {
  const std::string dir = faults::test_dir();
  const std::string sigmas = default_fix_sigmas();
  const std::string map_bag = dir + name + "-map.bag", loc_bag = dir + name + "-loc.bag";
  to_bag(d.map_log, map_bag, {"--fix-sigmas", sigmas});
  to_bag(d.loc_log, loc_bag, {"--fix-sigmas", sigmas});
  for (const char* kind : {"carmen", "bag"}) {
    const bool is_bag = std::string(kind) == "bag";
    const std::string prefix = dir + kind;
    std::vector<std::string> m = {bin("mapper"), "--log", is_bag ? map_bag : d.map_log, "--out", prefix + ".map",
                                  "--poses", prefix + "-frames.csv", "--no-picture", "--quiet"};
    m.insert(m.end(), d.config.begin(), d.config.end());
    faults::expect_success(run(m));
    std::vector<std::string> l = {bin("localizer"), "--map", prefix + ".map", "--log", is_bag ? loc_bag : d.loc_log,
                                  "--poses", prefix + "-poses.csv", "--quiet"};
    l.insert(l.end(), d.config.begin(), d.config.end());
    l.insert(l.end(), d.localizer_config.begin(), d.localizer_config.end());
    faults::expect_success(run(l));
  }
  const PoseDiff frames = compare_poses(dir + "carmen-frames.csv", dir + "bag-frames.csv");
  report(name + " map frames, CARMEN vs bag", frames);
  EXPECT_TRUE(frames.same_rows) << "the bag gives other map frames";
  EXPECT_LE(frames.max_translation_m, kSameMap_m);
  const PoseDiff poses = compare_poses(dir + "carmen-poses.csv", dir + "bag-poses.csv");
  report(name + " localization, CARMEN vs bag", poses);
  EXPECT_TRUE(poses.same_rows) << "the bag gives poses for other scans";
  EXPECT_LE(poses.max_translation_m, kSameLocalization_m);
}

/// The simulated street drive, made once per test process.
const std::string& street_dir() {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "umbra_rosbag_street_" + std::to_string(::getpid()) + "/";
    fs::create_directories(d);
    faults::made_dirs().push_back(d);
    const RunResult r = run({bin("simulate"), "--world", faults::source("config/worlds/street.yaml"), "--out", d,
                             "--seed", "1"});
    return r.exited() && r.exit_code == 0 ? d : std::string();
  }();
  return dir;
}

// The street with the paper's equal weights: with the simulated laser's per-point noise
// model (its sensor config) the street maps 0.38 m apart from the bag, whose scan angles
// are float32: the street's map is that sensitive to its input (a 0.01 % change of
// icp.gate_sigmas moves it by 0.16 m; README, "What the street's links say"), which is the
// mapper's, not the reader's. Here the reader is checked; with equal weights the two read
// as the same drive (0.1 mm apart).
std::vector<std::string> street_config() {
  return {"--config", faults::sensor_config(), "--set", "icp.point_range_noise_m=0", "--set",
          "icp.point_bearing_noise_deg=0"};
}

// The localizer matches each map frame with its neighbours along the drive (its submap).
// On the street the neighbours' frames disagree along the street's weak axis by a few
// centimetres, so which frame is nearest decides the match there by as much: at one scan
// (t 392.0 s) the two frames' scan centres tie to within the bag's float32 angles, and
// the CARMEN run picks frame 788 where the bag's picks 787, 4.3 cm apart along the axis
// for two scans. That is the localizer's choice at a tie, not the reader: here each frame
// is matched alone (the frames' own poses agree to 0.1 mm either way).
std::vector<std::string> street_localizer_config() { return {"--set", "matching.submap_neighbours=0"}; }

TEST(BagPrograms, SimulatedStreetGivesTheSameMapAndLocalization) {
  UMBRA_REQUIRE_BAG_WRITER();
  ASSERT_FALSE(street_dir().empty()) << "simulate failed";
  expect_same_results("street", {street_dir() + "street-map.log.gz", street_dir() + "street-loc.log.gz",
                                 street_config(), street_localizer_config()});
}

TEST(BagPrograms, IntelDriveGivesTheSameMapAndLocalization) {
  UMBRA_REQUIRE_BAG_WRITER();
  const std::string data = std::string(UMBRA_DATASETS) + "/";
  if (!fs::exists(data + "intel-map.log.gz") || !fs::exists(data + "intel-loc.log.gz"))
    GTEST_SKIP() << "no intel drives in " << UMBRA_DATASETS << " (this check needs them)";
  expect_same_results("intel", {data + "intel-map.log.gz", data + "intel-loc.log.gz", {}});
}

/// The street map drive with the laser 0.4 m ahead, 0.1 m left and turned 0.05 rad:
/// /tf_static carries it into the bag; a bag without /tf_static maps differently.
TEST(BagPrograms, LaserMountingComesFromTfStatic) {
  UMBRA_REQUIRE_BAG_WRITER();
  ASSERT_FALSE(street_dir().empty()) << "simulate failed";
  const std::string dir = faults::test_dir();
  faults::Lines lines = faults::read_lines(street_dir() + "street-map.log.gz");
  for (auto& l : lines) {
    if (l.rfind("PARAM robot_frontlaser_offset ", 0) == 0) l = "PARAM robot_frontlaser_offset 0.4 nohost 0";
    if (l.rfind("PARAM robot_frontlaser_side_offset ", 0) == 0) l = "PARAM robot_frontlaser_side_offset 0.1 nohost 0";
    if (l.rfind("PARAM robot_frontlaser_angular_offset ", 0) == 0)
      l = "PARAM robot_frontlaser_angular_offset 0.05 nohost 0";
  }
  const std::string log = dir + "mounted.log.gz";
  faults::write_lines(log, lines);
  to_bag(log, dir + "mounted.bag", {"--fix-sigmas", default_fix_sigmas()});
  to_bag(log, dir + "no-tf.bag", {"--fix-sigmas", default_fix_sigmas(), "--no-tf"});
  for (const char* name : {"mounted.log.gz", "mounted.bag", "no-tf.bag"})
    faults::expect_success(run({bin("mapper"), "--log", dir + name, "--out", dir + name + ".map", "--poses",
                                dir + name + ".csv", "--no-picture", "--quiet", "--config", faults::sensor_config()}));
  const PoseDiff same = compare_poses(dir + "mounted.log.gz.csv", dir + "mounted.bag.csv");
  report("street, laser mounted off-centre: map frames, CARMEN vs bag", same);
  EXPECT_TRUE(same.same_rows);
  EXPECT_LE(same.max_translation_m, kSameMap_m);
  const PoseDiff without = compare_poses(dir + "mounted.log.gz.csv", dir + "no-tf.bag.csv");
  report("street, laser mounted off-centre: map frames, CARMEN vs bag without /tf_static", without);
  EXPECT_FALSE(without.same_rows && without.max_translation_m <= kSameMap_m)
      << "the mounting makes no difference: this test cannot see whether /tf_static is read";
}

class BadBags : public ::testing::Test {
 protected:
  void SetUp() override {
    UMBRA_REQUIRE_BAG_WRITER();
    ASSERT_FALSE(street_dir().empty()) << "simulate failed";
    dir_ = faults::test_dir();
  }
  std::string bag(const std::string& name, std::vector<std::string> extra = {}) {
    to_bag(street_dir() + "street-map.log.gz", dir_ + name, std::move(extra));
    return dir_ + name;
  }
  RunResult map(const std::string& log, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {bin("mapper"), "--log", log, "--out", dir_ + "out.map", "--no-picture", "--quiet",
                                     "--config", faults::sensor_config()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return run(argv);
  }
  std::string dir_;
};

TEST_F(BadBags, AmbiguousScanTopicIsExit2NamingTheTopicsAndTheOption) {
  const std::string b = bag("two.bag", {"--duplicate-scan-topic", "/scan_front"});
  const RunResult r = map(b);
  faults::expect_clear_error(r, "mapper", b);
  EXPECT_NE(r.err.find("/scan_front"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--scan-topic"), std::string::npos) << r.err;
  const RunResult l = run({bin("localizer"), "--map", faults::source("maps/street.map"), "--log", b, "--quiet"});
  faults::expect_clear_error(l, "localizer", b);
  faults::expect_success(map(b, {"--scan-topic", "/scan_front"}));
}

TEST_F(BadBags, TruncatedBagIsExit2NamingTheBag) {
  const std::string b = bag("cut.bag");
  fs::resize_file(b, fs::file_size(b) / 2);
  faults::expect_clear_error(map(b), "mapper", b);
}

TEST_F(BadBags, UndecodableScanIsExit2NamingTopicAndIndexAndLenientSkipsIt) {
  const std::string b = bag("bad.bag", {"--bad-scan", "7"});
  const RunResult r = map(b);
  faults::expect_clear_error(r, "mapper", b);
  EXPECT_NE(r.err.find("topic '/scan' message 7"), std::string::npos) << r.err;
  const RunResult lenient = map(b, {"--lenient"});
  faults::expect_success(lenient);
}

TEST_F(BadBags, MissingNamedTopicIsExit2) {
  const std::string b = bag("drive.bag");
  const RunResult r = map(b, {"--fix-topic", "/gps/fix"});
  faults::expect_clear_error(r, "mapper", b);
  EXPECT_NE(r.err.find("/gps/fix"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace umbra::rosbag_test
