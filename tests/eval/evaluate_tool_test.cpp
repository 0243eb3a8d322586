// End to end: the evaluate program on files written here, and on the real drives.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include "core/angles.hpp"
#include "geo/local_frame.hpp"
#include "io/pose_file.hpp"
#include "support/tool_run.hpp"

namespace umbra {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int rc = -1;
  std::string out, err;
};

using testing::slurp;

class EvaluateTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("umbra_evaluate_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  Outcome evaluate(const std::string& args) const {
    const std::string cmd = std::string(UMBRA_BIN_DIR) + "/evaluate " + args + " >" + path("out.txt") + " 2>" +
                            path("err.txt");
    Outcome r;
    const int status = std::system(cmd.c_str());
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(path("out.txt"));
    r.err = slurp(path("err.txt"));
    return r;
  }

  fs::path dir_;
};

/// The number after the last of `keys`, each searched for after the previous one
/// (a key in quotes already is used as is, e.g. "\"label\": \"raw\"").
double json_number(const std::string& json, std::initializer_list<std::string> keys) {
  std::size_t at = 0;
  for (const std::string& k : keys) {
    const std::string needle = k.front() == '"' ? k : "\"" + k + "\"";
    at = json.find(needle, at);
    if (at == std::string::npos) {
      ADD_FAILURE() << "no key " << needle;
      return NAN;
    }
    at += needle.size();
  }
  at = json.find(':', at);
  return std::strtod(json.c_str() + at + 1, nullptr);
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

const GeodeticPoint kOrigin{47.0, 8.0, 300.0};
const Eigen::Vector2d kOffset(0.3, -0.4);
constexpr double kHeadingOffset_rad = 0.01;

/// Ground truth on a curve at 5 Hz, written as TUM and read back (so the test uses
/// exactly the values the tool will read).
Trajectory write_ground_truth(const std::string& file) {
  Trajectory gt;
  for (int k = 0; k < 60; ++k) {
    const double a = 0.08 * k;
    gt.push_back({100.0 + 0.2 * k, Pose2(20.0 * std::sin(a), 12.0 * (1.0 - std::cos(a)), wrap_angle(a))});
  }
  io::write_tum(file, gt);
  return io::read_tum(file);
}

void write_origin_file(const std::string& file) {
  std::ofstream(file) << "47.000000000 8.000000000 300.00\n";
}

/// The estimate as a mapper would write it: x,y in its own map frame (origin 170 m
/// away), latitude/longitude the true geodetic position; GT + offset everywhere.
void write_geodetic_estimate(const std::string& file, const Trajectory& gt) {
  const geo::LocalFrame truth(kOrigin);
  const geo::LocalFrame map(truth.to_geodetic(Eigen::Vector2d(150.0, -80.0)));
  io::PoseTable table;
  const auto add = [&](double t, const Pose2& p) {
    const GeodeticPoint g = truth.to_geodetic(Eigen::Vector2d(p.translation() + kOffset));
    const Eigen::Vector3d in_map = map.to_enu(g);
    io::PoseRow row;
    row.timestamp_s = t;
    row.pose = Pose2(in_map.x(), in_map.y(), wrap_angle(p.heading + kHeadingOffset_rad));
    row.latitude_deg = g.latitude_deg, row.longitude_deg = g.longitude_deg;
    table.rows.push_back(row);
  };
  add(50.0, gt[0].pose);  // before the ground truth: skipped
  for (const auto& p : gt) add(p.timestamp_s, p.pose);
  add(0.5 * (gt[0].timestamp_s + gt[1].timestamp_s), interpolate(gt[0].pose, gt[1].pose, 0.5));
  io::PoseRow lost;  // no geodetic position: must be left out, not scored by its x,y
  lost.timestamp_s = gt[5].timestamp_s;
  lost.pose = Pose2(1000.0, 1000.0, 0.0);
  table.rows.push_back(lost);
  io::write_pose_csv(file, table);
}

TEST_F(EvaluateTool, GeodeticCsvAgainstTumGroundTruth) {
  const Trajectory gt = write_ground_truth(path("gt.tum"));
  write_origin_file(path("o.origin"));
  write_geodetic_estimate(path("est.csv"), gt);
  Trajectory shifted = gt;  // the same offset without geodetic columns
  for (auto& p : shifted) p.pose = Pose2(p.pose.x + kOffset.x(), p.pose.y + kOffset.y(), p.pose.heading);
  io::write_tum(path("raw.tum"), shifted);

  const Outcome r = evaluate(path("gt.tum") + " " + path("o.origin") + " " + path("est.csv") +
                         " --label mapper --compare raw=" + path("raw.tum") + " --json --plot " + path("p.png"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string& j = r.out;
  EXPECT_NE(j.find("\"position_source\": \"latitude_longitude\""), std::string::npos) << j;
  EXPECT_NEAR(json_number(j, {"estimates", "poses"}), 63, 0);
  EXPECT_NEAR(json_number(j, {"estimates", "rows_without_latitude_longitude"}), 1, 0);
  EXPECT_NEAR(json_number(j, {"estimates", "matched"}), 61, 0);
  EXPECT_NEAR(json_number(j, {"estimates", "exact"}), 60, 0);
  EXPECT_NEAR(json_number(j, {"estimates", "interpolated"}), 1, 0);
  EXPECT_NEAR(json_number(j, {"estimates", "skipped_outside_span"}), 1, 0);
  EXPECT_NEAR(json_number(j, {"estimates", "absolute", "position_m", "rmse"}), 0.5, 2e-4);
  EXPECT_NEAR(json_number(j, {"estimates", "absolute", "position_m", "median"}), 0.5, 2e-4);
  EXPECT_NEAR(json_number(j, {"estimates", "absolute", "position_m", "max"}), 0.5, 3e-4);
  EXPECT_NEAR(json_number(j, {"estimates", "absolute", "heading_deg", "rmse"}), 0.5729578, 1e-4);
  EXPECT_NEAR(json_number(j, {"estimates", "aligned", "translation_east_m"}), -0.3, 2e-4);
  EXPECT_NEAR(json_number(j, {"estimates", "aligned", "translation_north_m"}), 0.4, 2e-4);
  EXPECT_NEAR(json_number(j, {"estimates", "aligned", "rotation_deg"}), 0.0, 1e-3);
  EXPECT_NEAR(json_number(j, {"estimates", "aligned", "position_m", "rmse"}), 0.0, 3e-4);
  // The heading offset turns each relative motion d by 0.01 rad: error 2 sin(0.005) |d|.
  std::vector<Eigen::Vector2d> path_points = {gt[0].pose.translation(),
                                              interpolate(gt[0].pose, gt[1].pose, 0.5).translation()};
  for (std::size_t k = 1; k < gt.size(); ++k) path_points.push_back(gt[k].pose.translation());
  double longest = 0.0;
  for (std::size_t k = 1; k < path_points.size(); ++k)
    longest = std::max(longest, (path_points[k] - path_points[k - 1]).norm());
  EXPECT_NEAR(json_number(j, {"estimates", "relative", "translation_m", "max"}),
              2.0 * std::sin(kHeadingOffset_rad / 2) * longest, 5e-4);
  EXPECT_NEAR(json_number(j, {"estimates", "relative", "rotation_deg", "max"}), 0.0, 1e-3);

  // The second estimate: x,y used as they are.
  EXPECT_NE(j.find("\"position_source\": \"xy\""), std::string::npos);
  EXPECT_NEAR(json_number(j, {"\"label\": \"raw\"", "matched"}), 60, 0);
  EXPECT_NEAR(json_number(j, {"\"label\": \"raw\"", "absolute", "position_m", "rmse"}), 0.5, 1e-4);
  EXPECT_NEAR(json_number(j, {"\"label\": \"raw\"", "absolute", "heading_deg", "max"}), 0.0, 1e-5);

  const std::string png = slurp(path("p.png"));
  ASSERT_GT(png.size(), 1000U);
  EXPECT_EQ(png.substr(1, 3), "PNG");

  const Outcome table = evaluate(path("gt.tum") + " " + path("o.origin") + " " + path("raw.tum"));
  ASSERT_EQ(table.rc, 0) << table.err;
  EXPECT_NE(table.out.find("no latitude/longitude"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("position RMSE [m]"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("0.500"), std::string::npos) << table.out;
}

// A localizer's rows before it found its heading (status initializing, heading written
// as 0) count for position only: a heading error of 90 deg on them must not show.
TEST_F(EvaluateTool, InitializingRowsCountForPositionOnly) {
  const Trajectory gt = write_ground_truth(path("gt.tum"));
  write_origin_file(path("o.origin"));
  const geo::LocalFrame truth(kOrigin);
  io::PoseTable table;
  table.extra_columns = {"status"};
  for (std::size_t k = 0; k < gt.size(); ++k) {
    const bool initializing = k < 5;
    io::PoseRow row;
    row.timestamp_s = gt[k].timestamp_s;
    row.pose = Pose2(gt[k].pose.x, gt[k].pose.y, initializing ? wrap_angle(gt[k].pose.heading + kPi / 2) : gt[k].pose.heading);
    const GeodeticPoint g = truth.to_geodetic(gt[k].pose.translation() + (initializing ? kOffset : Eigen::Vector2d::Zero()));
    row.latitude_deg = g.latitude_deg, row.longitude_deg = g.longitude_deg;
    row.extra = {initializing ? "initializing" : "matched"};
    table.rows.push_back(row);
  }
  io::write_pose_csv(path("loc.csv"), table);
  const Outcome r = evaluate(path("gt.tum") + " " + path("o.origin") + " " + path("loc.csv") + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NEAR(json_number(r.out, {"estimates", "rows_without_heading"}), 5, 0);
  EXPECT_NEAR(json_number(r.out, {"estimates", "absolute", "position_m", "count"}), 60, 0);
  EXPECT_NEAR(json_number(r.out, {"estimates", "absolute", "position_m", "max"}), 0.5, 3e-4);  // still scored
  EXPECT_NEAR(json_number(r.out, {"estimates", "absolute", "heading_deg", "count"}), 55, 0);
  EXPECT_NEAR(json_number(r.out, {"estimates", "absolute", "heading_deg", "max"}), 0.0, 1e-4);
  EXPECT_NEAR(json_number(r.out, {"estimates", "relative", "rotation_deg", "max"}), 0.0, 1e-3);
  const Outcome text = evaluate(path("gt.tum") + " " + path("o.origin") + " " + path("loc.csv"));
  ASSERT_EQ(text.rc, 0) << text.err;
  EXPECT_NE(text.out.find("5 rows with status initializing"), std::string::npos) << text.out;
}

TEST_F(EvaluateTool, BadInputExitsTwoWithOneLine) {
  const Trajectory gt = write_ground_truth(path("gt.tum"));
  write_origin_file(path("o.origin"));
  const std::string base = path("gt.tum") + " " + path("o.origin") + " ";

  Outcome r = evaluate(base + path("nothing.csv"));
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find("nothing.csv"), std::string::npos) << r.err;

  Trajectory late = gt;
  for (auto& p : late) p.timestamp_s += 1000.0;
  io::write_tum(path("late.tum"), late);
  r = evaluate(base + path("late.tum"));
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find("no overlap in time"), std::string::npos) << r.err;

  std::ofstream(path("bad.tum")) << "# header\n1.0 0 0 0 0 0 0 1\n2.0 0 zero 0 0 0 0 1\n";
  r = evaluate(path("bad.tum") + " " + path("o.origin") + " " + path("gt.tum"));
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find("bad.tum:3"), std::string::npos) << r.err;

  r = evaluate(base + "--compare nolabel");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("LABEL=POSES"), std::string::npos) << r.err;

  r = evaluate(base + path("gt.tum") + " --max-gap -1");
  EXPECT_EQ(r.rc, 2);

  EXPECT_EQ(evaluate("--help").rc, 0);
}

TEST_F(EvaluateTool, RealGroundTruthAgainstItselfIsAllZero) {
  const fs::path data(UMBRA_DATASETS);
  const fs::path gt = data / "intel-map.gt.tum", origin = data / "intel.origin";
  if (!fs::exists(gt) || !fs::exists(origin)) GTEST_SKIP() << "no " << gt << " (datasets absent)";
  const Outcome r = evaluate(gt.string() + " " + origin.string() + " " + gt.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const double poses = static_cast<double>(io::read_tum(gt.string()).size());
  EXPECT_NEAR(json_number(r.out, {"estimates", "matched"}), poses, 0);
  EXPECT_NEAR(json_number(r.out, {"estimates", "exact"}), poses, 0);
  for (const char* block : {"absolute", "aligned"}) {
    EXPECT_NEAR(json_number(r.out, {"estimates", block, "position_m", "max"}), 0.0, 1e-9) << block;
    EXPECT_NEAR(json_number(r.out, {"estimates", block, "heading_deg", "max"}), 0.0, 1e-9) << block;
  }
  EXPECT_NEAR(json_number(r.out, {"estimates", "relative", "translation_m", "max"}), 0.0, 1e-9);
}

}  // namespace
}  // namespace umbra
