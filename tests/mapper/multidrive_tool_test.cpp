// mapper with several --log and with --update (issue 11), end to end on CARMEN logs of
// the synthetic city block: the drive of every frame goes through the map file, umbra-map
// info and the drive column of --poses; a drive that shares no place with the others is
// an error naming its log; --update keeps the old map's frames and adds the new drive.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "io/map_file.hpp"
#include "io/pose_file.hpp"
#include "mapper/block_drive_log.hpp"
#include "support/synthetic_world.hpp"
#include "support/tool_run.hpp"

namespace umbra {
namespace {

namespace fs = std::filesystem;
const std::string kBin = UMBRA_BIN_DIR;

using testing::slurp;

struct Exit {
  int code = -1;
  std::string err;
};

/// A drive once round the block and 50 m again, 1 m per scan; odometry with a scale
/// error in its own frame; RTK fixes over the first and last 12 m when `gps`.
void write_log(const fs::path& path, unsigned seed, double scale, const Pose2& odometry_start, bool gps) {
  testing::BlockDriveLog spec;
  spec.poses = 230;
  spec.noise_seed = seed;
  spec.scan_seed = seed * 1000u;
  spec.odometry_scale = scale;
  spec.odometry_start = odometry_start;
  spec.gps = gps;
  spec.comment = "synthetic city block drive";
  testing::write_block_drive_log(path, spec);
}

class MultiDrive : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("umbra_multidrive_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write_log(dir_ / "a.log", 17, 1.02, Pose2(), true);
    write_log(dir_ / "b.log", 29, 0.985, Pose2(-40.0, 25.0, 2.0), true);
    write_log(dir_ / "far.log", 31, 1.0, Pose2(3000.0, 3000.0, 0.0), false);  // no GPS, far away
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static Exit run(const std::string& program, const std::string& args) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd =
        kBin + "/" + program + " " + args + " >" + (dir_ / "stdout.txt").string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
  }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }
  static std::string mapper(const std::string& args) { return "--quiet --no-picture " + args; }

  /// The drive column of a --poses file, one entry per row.
  static std::vector<int> drive_column(const std::string& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
    const auto col = std::find(header.begin(), header.end(), "drive") - header.begin();
    EXPECT_EQ(static_cast<std::size_t>(col), header.size() - 1) << "drive is the last column";
    std::vector<int> out;
    for (std::string row; std::getline(in, row);) {
      std::vector<std::string> cells;
      for (std::stringstream r(row); std::getline(r, line, ',');) cells.push_back(line);
      out.push_back(std::stoi(cells.at(static_cast<std::size_t>(col))));
    }
    return out;
  }

  static fs::path dir_;
};
fs::path MultiDrive::dir_;

TEST_F(MultiDrive, TwoLogsMakeOneMapThatKnowsItsDrives) {
  // Every frame a map frame: with the frame budget the second drive over the same place
  // only revisits it (its frames refine the first drive's and are no map frames).
  const Exit e = run("mapper", mapper("--log " + p("a.log") + " --log " + p("b.log") + " --out " + p("ab.map") +
                                      " --poses " + p("ab.csv") + " --set network.budget.enabled=false"));
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.err.find("links between drives"), std::string::npos) << e.err;
  io::MapInfo info;
  const Map map = io::read_map(p("ab.map"), &info);
  EXPECT_EQ(info.format_version, 2u);
  ASSERT_EQ(map.drives.size(), 2u);
  EXPECT_EQ(map.drives[1], p("b.log"));
  std::size_t of_drive[2] = {0, 0};
  for (const MapFrame& f : map.frames) ++of_drive[f.drive];
  EXPECT_GT(of_drive[0], 200u);
  EXPECT_GT(of_drive[1], 100u);  // its odometry is short by 1.5 %: a frame every 2 m of it
  const std::vector<int> column = drive_column(p("ab.csv"));
  ASSERT_EQ(column.size(), map.frames.size());
  for (std::size_t k = 0; k < column.size(); ++k) EXPECT_EQ(column[k], static_cast<int>(map.frames[k].drive)) << k;
  const Exit i = run("umbra-map", "info " + p("ab.map"));
  ASSERT_EQ(i.code, 0) << i.err;
  EXPECT_NE(slurp(dir_ / "stdout.txt").find("drives         2"), std::string::npos);
}

// --all-poses: one row per frame of both drives; its map-frame rows are the --poses rows
// (same pose, sigmas, points and drive), a revisit's sigmas and points 0.
TEST_F(MultiDrive, AllPosesHoldEveryFrameAndTheMapFramesAsPosesHasThem) {
  const Exit e = run("mapper", mapper("--log " + p("a.log") + " --log " + p("b.log") + " --out " + p("all.map") +
                                      " --poses " + p("all-map.csv") + " --all-poses " + p("all-frames.csv")));
  ASSERT_EQ(e.code, 0) << e.err;
  const io::PoseTable map_rows = io::read_pose_csv(p("all-map.csv"));
  const io::PoseTable every = io::read_pose_csv(p("all-frames.csv"));
  ASSERT_EQ(every.extra_columns.size(), map_rows.extra_columns.size() + 1);
  EXPECT_EQ(every.extra_columns.back(), "map_frame");
  const std::size_t points = 4, drive = 5;  // frame_id, sigma_x, sigma_y, sigma_heading, points, drive
  ASSERT_EQ(map_rows.extra_columns.at(points), "points");
  std::size_t slot = 0, of_drive[2] = {0, 0};
  for (const io::PoseRow& row : every.rows) {
    ++of_drive[std::stoi(row.extra.at(drive)) == 0 ? 0 : 1];
    if (row.extra.back() == "0") {
      EXPECT_EQ(row.extra.at(1), "0.0000");
      EXPECT_EQ(row.extra.at(points), "0");
      continue;
    }
    ASSERT_LT(slot, map_rows.rows.size());
    const io::PoseRow& m = map_rows.rows[slot++];
    EXPECT_NEAR(row.timestamp_s, m.timestamp_s, 1e-6);
    EXPECT_LT(std::hypot(row.pose.x - m.pose.x, row.pose.y - m.pose.y), 1e-4);
    for (std::size_t c = 1; c < m.extra.size(); ++c) EXPECT_EQ(row.extra.at(c), m.extra.at(c)) << "column " << c;
  }
  EXPECT_EQ(slot, map_rows.rows.size());
  EXPECT_GT(of_drive[0], 200u);
  EXPECT_GT(of_drive[1], 100u);  // the second drive is there even where it only revisits
}

TEST_F(MultiDrive, OneLogWritesAVersion1MapWithDriveZeroInThePoses) {
  const Exit e = run("mapper", mapper("--log " + p("a.log") + " --out " + p("a.map") + " --poses " + p("a.csv")));
  ASSERT_EQ(e.code, 0) << e.err;
  io::MapInfo info;
  const Map map = io::read_map(p("a.map"), &info);
  EXPECT_EQ(info.format_version, 1u);
  EXPECT_TRUE(map.drives.empty());
  for (int d : drive_column(p("a.csv"))) EXPECT_EQ(d, 0);
}

TEST_F(MultiDrive, ADriveThatSharesNoPlaceIsAnErrorNamingItsLog) {
  const Exit e = run("mapper", mapper("--log " + p("a.log") + " --log " + p("far.log") + " --out " + p("far.map")));
  EXPECT_EQ(e.code, 2) << e.err;
  EXPECT_NE(e.err.find("drive 1 (" + p("far.log") + ") shares no place with drive 0 (" + p("a.log") + ")"),
            std::string::npos)
      << e.err;
  EXPECT_FALSE(fs::exists(p("far.map")));
}

TEST_F(MultiDrive, UpdateAddsADriveToAnExistingMap) {
  const std::string every_frame = " --set network.budget.enabled=false";  // as above
  ASSERT_EQ(run("mapper", mapper("--log " + p("a.log") + " --keep-fixes --out " + p("old.map") + every_frame)).code, 0);
  const Map old = io::read_map(p("old.map"));
  EXPECT_EQ(old.fixes.size(), 24u);  // kept: the update anchors the old frames by them again
  const Exit e = run("mapper", mapper("--update " + p("old.map") + " --log " + p("b.log") + " --out " + p("new.map") +
                                      " --poses " + p("new.csv") + every_frame));
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.err.find("drive 0  " + std::to_string(old.frames.size()) + " frames, 24 GPS fixes"), std::string::npos)
      << e.err;
  const Map updated = io::read_map(p("new.map"));
  EXPECT_EQ(updated.fixes.size(), 48u);  // several drives: the fixes of both, for the next update
  ASSERT_EQ(updated.drives.size(), 2u);
  EXPECT_EQ(updated.drives[0], p("old.map"));
  EXPECT_EQ(updated.drives[1], p("b.log"));
  ASSERT_GT(updated.frames.size(), old.frames.size());
  std::size_t moved_far = 0;
  for (std::size_t k = 0; k < old.frames.size(); ++k) {
    const MapFrame& a = old.frames[k];
    const MapFrame& b = updated.frames[k];
    ASSERT_EQ(b.drive, 0u);
    EXPECT_DOUBLE_EQ(a.timestamp_s, b.timestamp_s);
    EXPECT_EQ(a.scan.size(), b.scan.size());
    const double sigma = std::sqrt(a.covariance(0, 0) + a.covariance(1, 1) + b.covariance(0, 0) + b.covariance(1, 1));
    moved_far += translation_distance(a.pose, b.pose) > 3.0 * sigma;
  }
  EXPECT_LE(moved_far, old.frames.size() / 20) << "old frames move within their uncertainty";
  bool updated_from = false;
  for (const auto& [key, value] : updated.provenance) updated_from = updated_from || (key == "updated_from" && value == p("old.map"));
  EXPECT_TRUE(updated_from);
  const std::vector<int> column = drive_column(p("new.csv"));
  EXPECT_EQ(std::count(column.begin(), column.end(), 1), static_cast<long>(updated.frames.size() - old.frames.size()));
}

// A map written for updates stores its network (visitor nodes and links, GRPH): the
// update solves the old drive's links with the new drive's as one run over both logs does,
// so its frames lie within their own 3 sigma of that run's.
TEST_F(MultiDrive, AnUpdateFromTheStoredNetworkMatchesMappingBothLogsTogether) {
  ASSERT_EQ(run("mapper", mapper("--log " + p("a.log") + " --log " + p("b.log") + " --out " + p("jab.map"))).code, 0);
  ASSERT_EQ(run("mapper", mapper("--log " + p("a.log") + " --keep-fixes --out " + p("sa.map"))).code, 0);
  const Map old = io::read_map(p("sa.map"));
  EXPECT_GT(old.links.size(), old.frames.size()) << "the network: at least one link per frame";
  const Exit e = run("mapper", mapper("--update " + p("sa.map") + " --log " + p("b.log") + " --out " + p("sab.map")));
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.err.find("held by the " + std::to_string(old.links.size()) + " links it stored"), std::string::npos) << e.err;
  const Map joint = io::read_map(p("jab.map")), updated = io::read_map(p("sab.map"));
  EXPECT_GT(updated.links.size(), old.links.size()) << "stored again, with the new drive's";
  std::size_t matched = 0, inside = 0;
  for (const MapFrame& u : updated.frames)
    for (const MapFrame& j : joint.frames) {
      if (u.drive != j.drive || std::abs(u.timestamp_s - j.timestamp_s) > 1e-6) continue;
      const Eigen::Vector2d d(u.pose.x - j.pose.x, u.pose.y - j.pose.y);
      const Eigen::Matrix2d c = u.covariance.topLeftCorner<2, 2>();
      ++matched;
      inside += d.dot(c.ldlt().solve(d)) <= 9.0;
    }
  EXPECT_GE(matched, old.frames.size());
  EXPECT_GE(static_cast<double>(inside), 0.95 * static_cast<double>(matched)) << inside << " of " << matched;
}

TEST_F(MultiDrive, TrajectoryModeTakesOneLog) {
  const Exit e = run("mapper", mapper("--log " + p("a.log") + " --log " + p("b.log") + " --out " + p("t.map") +
                                      " --trajectory x.tum --trajectory-origin 1,2,3"));
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("--trajectory maps one drive"), std::string::npos) << e.err;
}

}  // namespace
}  // namespace umbra
