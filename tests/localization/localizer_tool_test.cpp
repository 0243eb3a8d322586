// End to end: the localizer program on a synthetic map and drive written as files, its
// outputs, its standard-input streaming mode, bad input, and config/*.yaml.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "geo/local_frame.hpp"
#include "io/carmen_writer.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"
#include "loc_fixture.hpp"
#include "support/tool_run.hpp"

namespace umbra {
namespace {

namespace fs = std::filesystem;

const std::string kBin = UMBRA_BIN_DIR;

using testing::slurp;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Exit {
  int code = -1;
  std::string err;
};

Exit run(const std::string& program, const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = kBin + "/" + program + " " + args + " >" + (dir / "stdout.txt").string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

// A synthetic georeferenced map and a drive through it, written once for the suite.
class LocalizerTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("umbra_localizer_tool_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto world = loctest::loop_world();
    const Map map = loctest::make_map(world, loctest::polyline_path(loctest::loop_corners(), 1.0));
    io::write_map((dir_ / "loop.map").string(), map);
    drive_ = new loctest::SimDrive(loctest::make_drive(world, loctest::polyline_path(loctest::loop_corners(0.6), 0.6), 21));
    Drive d;
    const geo::LocalFrame frame(map.origin);
    for (std::size_t k = 0; k < drive_->scans.size(); ++k) {
      d.scans.push_back(drive_->scans[k]);
      OdometryReading o;
      o.timestamp_s = drive_->scans[k].timestamp_s;
      o.pose = drive_->odometry[k];
      d.odometry.push_back(o);
      if (k < 12) {  // RTK fixes over the first 7 m, then none
        GpsFix f;
        f.timestamp_s = o.timestamp_s;
        const GeodeticPoint g = frame.to_geodetic(drive_->truth[k].translation());
        f.latitude_deg = g.latitude_deg, f.longitude_deg = g.longitude_deg, f.altitude_m = 14.0;
        f.quality = 4, f.satellites = 12, f.hdop = 0.8;
        d.gps.push_back(f);
      }
    }
    io::write_drive((dir_ / "drive.log").string(), d, "synthetic loop drive", 6);
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    delete drive_;
  }
  void SetUp() override {
    out_ = dir_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(out_);
  }
  std::string map() const { return (dir_ / "loop.map").string(); }
  std::string log() const { return (dir_ / "drive.log").string(); }
  std::string start() const {
    const Pose2& p = drive_->truth[0];
    return "--initial-pose-xy=" + std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.heading);
  }
  /// Truth at a scan time (scans are 0.2 s apart from 0.2 s).
  static const Pose2& truth_at(double t) {
    const auto k = static_cast<std::size_t>(std::lround(t / 0.2)) - 1;
    return drive_->truth.at(k);
  }

  static fs::path dir_;
  static loctest::SimDrive* drive_;
  fs::path out_;
};
fs::path LocalizerTool::dir_;
loctest::SimDrive* LocalizerTool::drive_ = nullptr;

TEST_F(LocalizerTool, ConfigFilesAreThePrintConfigOutput) {
  for (const std::string program : {"localizer", "mapper"}) {
    const Exit e = run(program, "--print-config", out_);
    ASSERT_EQ(e.code, 0) << program << ": " << e.err;
    const std::string printed = slurp(out_ / "stdout.txt");
    const std::string file = slurp(fs::path(UMBRA_SOURCE_DIR) / "config" / (program + ".yaml"));
    EXPECT_FALSE(printed.empty());
    EXPECT_EQ(printed, file) << "config/" << program << ".yaml differs from `" << program
                             << " --print-config`: regenerate it";
  }
}

TEST_F(LocalizerTool, StartsFromGpsAndWritesEveryOutput) {
  const fs::path poses = out_ / "poses.csv", tum = out_ / "poses.tum", nmea = out_ / "gga.nmea",
                 dr = out_ / "dr.csv", mm = out_ / "mm.csv";
  const Exit e = run("localizer", "--map " + map() + " --log " + log() + " --poses " + poses.string() + " --tum " +
                                      tum.string() + " --nmea " + nmea.string() + " --compare-dead-reckoning " +
                                      dr.string() + " --compare-map-matching " + mm.string(),
                     out_);
  ASSERT_EQ(e.code, 0) << e.err;
  // Summary on stderr.
  for (const char* key : {"localizer summary", "matched", "odometry", "lost", "latency", "median", "p99",
                          "real time", "loaded in", "GPS:"})
    EXPECT_NE(e.err.find(key), std::string::npos) << key << "\n" << e.err;
  // The odometry calibration estimated on the way: the drive's odometry reads 2 % long.
  const auto at = e.err.find("estimated scale ");
  ASSERT_NE(at, std::string::npos) << e.err;
  double scale_percent = 0.0, sigma_percent = 0.0;
  ASSERT_EQ(std::sscanf(e.err.c_str() + at, "estimated scale %lf %% +- %lf %%", &scale_percent, &sigma_percent), 2)
      << e.err;
  EXPECT_NEAR(scale_percent, 100.0 * (1.0 / 1.02 - 1.0), 3.0 * sigma_percent) << e.err;
  EXPECT_LT(sigma_percent, 1.0);

  const io::PoseTable t = io::read_pose_csv(poses.string());
  const std::vector<std::string> extra = {"sigma_x", "sigma_y", "sigma_heading", "status", "frame_id", "icp_inliers",
                                          "latency_ms"};
  EXPECT_EQ(t.extra_columns, extra);
  // Every scan from the first fix on has a pose (the first fix is at the first scan);
  // until the GPS fit (3 m of track) or a heading from the map, `initializing`.
  ASSERT_EQ(t.rows.size(), drive_->scans.size());
  EXPECT_EQ(t.rows.front().extra[3], "initializing");
  const geo::LocalFrame frame(GeodeticPoint{31.2005, 121.4310, 14.0});
  std::size_t matched = 0;
  double sum2 = 0.0;
  std::vector<std::string> statuses;
  for (const io::PoseRow& r : t.rows) {
    const std::string& status = r.extra[3];
    statuses.push_back(status);
    EXPECT_TRUE(status == "matched" || status == "odometry" || status == "lost" || status == "initializing") << status;
    matched += status == "matched";
    // lat/lon agree with x/y through the map's origin.
    const Eigen::Vector3d en = frame.to_enu({r.latitude_deg, r.longitude_deg, 14.0});
    EXPECT_NEAR(en.x(), r.pose.x, 3e-4);  // 4 decimals of x, 9 of the degrees
    EXPECT_NEAR(en.y(), r.pose.y, 3e-4);
    const double err = translation_distance(r.pose, truth_at(r.timestamp_s));
    sum2 += err * err;
    EXPECT_GE(std::stod(r.extra[6]), 0.0);
  }
  EXPECT_GT(matched, t.rows.size() * 9 / 10);
  EXPECT_LT(std::sqrt(sum2 / t.rows.size()), 0.05);

  // TUM: one row per pose row. The comparisons start with the heading known: one row
  // per pose row from the first that is not initializing, same times.
  const Trajectory tt = io::read_tum(tum.string());
  ASSERT_EQ(tt.size(), t.rows.size());
  std::size_t started = 0;
  while (started < statuses.size() && statuses[started] == "initializing") ++started;
  ASSERT_LT(started, 15u);
  for (std::size_t k = started; k < statuses.size(); ++k) EXPECT_NE(statuses[k], "initializing") << k;
  const io::PoseTable dr_t = io::read_pose_csv(dr.string()), mm_t = io::read_pose_csv(mm.string());
  ASSERT_EQ(dr_t.rows.size(), t.rows.size() - started);
  ASSERT_EQ(mm_t.rows.size(), t.rows.size() - started);
  EXPECT_EQ(mm_t.extra_columns, std::vector<std::string>{"matched"});
  for (std::size_t k = 0; k < dr_t.rows.size(); ++k) {
    EXPECT_NEAR(dr_t.rows[k].timestamp_s, t.rows[started + k].timestamp_s, 1e-6);
    EXPECT_NEAR(mm_t.rows[k].timestamp_s, t.rows[started + k].timestamp_s, 1e-6);
  }
  // Dead reckoning drifts, map matching without the UKF stays near the truth.
  EXPECT_GT(translation_distance(dr_t.rows.back().pose, truth_at(dr_t.rows.back().timestamp_s)), 0.3);
  EXPECT_LT(translation_distance(mm_t.rows.back().pose, truth_at(mm_t.rows.back().timestamp_s)), 0.1);

  // GGA: one per pose, valid checksums, quality 2 / 6 / 0 from the status.
  const std::vector<std::string> gga = lines_of(slurp(nmea));
  ASSERT_EQ(gga.size(), t.rows.size());
  for (std::size_t k = 0; k < gga.size(); ++k) {
    std::string line = gga[k];
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ASSERT_EQ(line.rfind("$GPGGA,", 0), 0u) << line;
    const auto star = line.find('*');
    ASSERT_NE(star, std::string::npos);
    unsigned char x = 0;
    for (std::size_t i = 1; i < star; ++i) x = static_cast<unsigned char>(x ^ static_cast<unsigned char>(line[i]));
    char cs[3];
    std::snprintf(cs, sizeof(cs), "%02X", x);
    EXPECT_EQ(line.substr(star + 1), cs) << line;
    std::vector<std::string> f;
    std::stringstream ss(line.substr(0, star));
    for (std::string s; std::getline(ss, s, ',');) f.push_back(s);
    ASSERT_GE(f.size(), 7u) << line;
    const std::string expected = statuses[k] == "matched" ? "2" : statuses[k] == "lost" ? "0" : "6";
    EXPECT_EQ(f[6], expected) << line;
  }
}

// The start paths without a ready heading: GPS fixes whose fit is never ready, and an
// explicit position without heading (map frame, WGS84). Every scan from the start on has
// a pose; the heading comes from the map within 20 scans, and the poses then track.
TEST_F(LocalizerTool, StartsWithoutAHeadingAndFindsItInTheMap) {
  const geo::LocalFrame frame(GeodeticPoint{31.2005, 121.4310, 14.0});
  const Pose2& p0 = drive_->truth[0];
  const GeodeticPoint g0 = frame.to_geodetic(p0.translation() + Eigen::Vector2d(0.3, 0.2));
  char xy[96], ll[96];
  std::snprintf(xy, sizeof(xy), "--initial-pose-xy=%.3f,%.3f", p0.x - 0.3, p0.y + 0.2);
  std::snprintf(ll, sizeof(ll), "--initial-pose=%.9f,%.9f", g0.latitude_deg, g0.longitude_deg);
  for (const std::string& how : {std::string("--set gps_init.min_extent_m=1000"), std::string(xy), std::string(ll)}) {
    const fs::path poses = out_ / "poses.csv";
    const Exit e = run("localizer", "--map " + map() + " --log " + log() + " --poses " + poses.string() + " " + how,
                       out_);
    ASSERT_EQ(e.code, 0) << how << ": " << e.err;
    EXPECT_NE(e.err.find("heading from the map after"), std::string::npos) << how << ": " << e.err;
    const io::PoseTable t = io::read_pose_csv(poses.string());
    ASSERT_EQ(t.rows.size(), drive_->scans.size()) << how;
    // Initializing: a wide heading sigma until a hit, then the hit's on probation.
    std::size_t first = 0;
    while (first < t.rows.size() && t.rows[first].extra[3] == "initializing") ++first;
    EXPECT_GT(std::stod(t.rows.front().extra[2]), 1.0) << how << ": heading sigma while initializing";
    EXPECT_GE(first, 1u) << how;
    EXPECT_LE(first, 20u) << how;
    ASSERT_LT(first, t.rows.size()) << how;
    EXPECT_EQ(t.rows[first].extra[3], "matched") << how;
    for (std::size_t k = first; k < t.rows.size(); ++k) {
      EXPECT_LT(translation_distance(t.rows[k].pose, truth_at(t.rows[k].timestamp_s)), 0.1) << how << " row " << k;
      EXPECT_LT(std::abs(angle_diff(t.rows[k].pose.heading, truth_at(t.rows[k].timestamp_s).heading)), 0.03)
          << how << " row " << k;
    }
  }
}

TEST_F(LocalizerTool, StreamsPosesFromStandardInputAsScansArrive) {
  int in_pipe[2], out_pipe[2];
  ASSERT_EQ(pipe(in_pipe), 0);
  ASSERT_EQ(pipe(out_pipe), 0);
  const std::string program = kBin + "/localizer";
  const std::string start_arg = start();
  const std::string map_path = map();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(in_pipe[0], STDIN_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    close(in_pipe[1]), close(out_pipe[0]);
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, STDERR_FILENO);
    execl(program.c_str(), program.c_str(), "--map", map_path.c_str(), "--log", "-", "--poses", "-",
          start_arg.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in_pipe[0]), close(out_pipe[1]);
  signal(SIGPIPE, SIG_IGN);
  // Feed the log up to its 10th scan and keep the pipe open.
  const std::vector<std::string> log_lines = lines_of(slurp(log()));
  std::size_t fed = 0;
  int scans = 0;
  std::string chunk;
  while (fed < log_lines.size() && scans < 10) {
    chunk += log_lines[fed] + "\n";
    scans += log_lines[fed].rfind("ROBOTLASER1", 0) == 0;
    ++fed;
  }
  ASSERT_EQ(write(in_pipe[1], chunk.data(), chunk.size()), static_cast<ssize_t>(chunk.size()));
  // Ten pose rows (and the header) must come out while the input is still open.
  std::string got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::count(got.begin(), got.end(), '\n') < 11 && std::chrono::steady_clock::now() < deadline) {
    pollfd p{out_pipe[0], POLLIN, 0};
    if (poll(&p, 1, 200) <= 0) continue;
    char buf[4096];
    const ssize_t n = read(out_pipe[0], buf, sizeof(buf));
    if (n <= 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  EXPECT_EQ(std::count(got.begin(), got.end(), '\n'), 11) << got;
  EXPECT_EQ(got.rfind("timestamp,x,y,heading,latitude,longitude,sigma_x", 0), 0u);
  // The rest of the log, then the end of input: every scan gets its row.
  std::string rest;
  for (; fed < log_lines.size(); ++fed) rest += log_lines[fed] + "\n";
  ASSERT_EQ(write(in_pipe[1], rest.data(), rest.size()), static_cast<ssize_t>(rest.size()));
  close(in_pipe[1]);
  for (;;) {
    char buf[4096];
    const ssize_t n = read(out_pipe[0], buf, sizeof(buf));
    if (n <= 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  close(out_pipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(static_cast<std::size_t>(std::count(got.begin(), got.end(), '\n')), drive_->scans.size() + 1);
}

TEST_F(LocalizerTool, BadMapsStopWithExitTwoBeforeAnyWork) {
  const std::string good = slurp(map());
  std::string truncated = good.substr(0, good.size() / 2);
  std::string version = good;
  version.replace(0, std::string("UMBRA-MAP 1").size(), "UMBRA-MAP 7");
  std::string corrupted = good;
  corrupted[good.size() / 2] = static_cast<char>(corrupted[good.size() / 2] ^ 0x5a);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"missing", ""}, {"truncated", truncated}, {"version", version}, {"corrupted", corrupted}, {"not a map", "hello\n"}};
  for (const auto& [name, bytes] : cases) {
    const fs::path bad = out_ / ("bad_" + std::to_string(&name - &cases[0].first) + ".map");
    if (name != "missing") std::ofstream(bad, std::ios::binary) << bytes;
    const fs::path poses = out_ / "poses.csv";
    const Exit e = run("localizer", "--map " + bad.string() + " --log " + log() + " --poses " + poses.string(), out_);
    EXPECT_EQ(e.code, 2) << name << ": " << e.err;
    EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << name << ": " << e.err;
    EXPECT_NE(e.err.find(bad.string()), std::string::npos) << name << ": " << e.err;
    EXPECT_FALSE(fs::exists(poses)) << name << ": outputs were opened before the map was checked";
  }
}

TEST_F(LocalizerTool, MalformedLogLineNamesFileAndLineOrIsSkippedWhenLenient) {
  std::vector<std::string> l = lines_of(slurp(log()));
  std::size_t at = 0;
  for (std::size_t k = 0, odom = 0; k < l.size(); ++k)
    if (l[k].rfind("ODOM", 0) == 0 && ++odom == 40) at = k;
  ASSERT_GT(at, 0u);
  l[at] = "ODOM 1.0 2.0 not-a-number 0 0 0 8.0 robot 8.0";
  const fs::path bad = out_ / "bad.log";
  {
    std::ofstream o(bad);
    for (const auto& s : l) o << s << "\n";
  }
  const Exit strict = run("localizer", "--map " + map() + " --log " + bad.string() + " " + start(), out_);
  EXPECT_EQ(strict.code, 2) << strict.err;
  EXPECT_NE(strict.err.find(bad.string() + ":" + std::to_string(at + 1)), std::string::npos) << strict.err;
  const Exit lenient = run("localizer", "--map " + map() + " --log " + bad.string() + " --lenient " + start(), out_);
  EXPECT_EQ(lenient.code, 0) << lenient.err;
  EXPECT_NE(lenient.err.find("skipped 1 malformed"), std::string::npos) << lenient.err;
}

TEST_F(LocalizerTool, BadUsageExitsTwo) {
  for (const std::string& args :
       {std::string("--log x.log"), "--map " + map() + " --log " + log() + " --initial-pose-xy=1",
        "--map " + map() + " --log " + log() + " --initial-pose-xy=1,2,3,4",
        "--map " + map() + " --log " + log() + " --initial-pose-xy=1,2,3 --initial-pose=1,2,3",
        "--map " + map() + " --log " + log() + " --set fusion.lost_sigma_m=-1",
        "--map " + map() + " --log " + log() + " --poses - --tum -", std::string("--no-such-option")}) {
    const Exit e = run("localizer", args, out_);
    EXPECT_EQ(e.code, 2) << args << ": " << e.err;
    EXPECT_EQ(e.err.rfind("localizer: ", 0), 0u) << args << ": " << e.err;
  }
}

TEST_F(LocalizerTool, MapNotGeoreferencedNeedsAnExplicitStartAndWritesNoLatitude) {
  Map m = io::read_map(map());
  m.georeferenced = false;
  const fs::path local = out_ / "local.map";
  io::write_map(local.string(), m);
  const Exit gps = run("localizer", "--map " + local.string() + " --log " + log(), out_);
  EXPECT_EQ(gps.code, 2) << gps.err;
  EXPECT_NE(gps.err.find("not georeferenced"), std::string::npos) << gps.err;
  const Exit nmea = run("localizer", "--map " + local.string() + " --log " + log() + " --nmea " +
                                         (out_ / "x.nmea").string() + " " + start(), out_);
  EXPECT_EQ(nmea.code, 2) << nmea.err;
  const fs::path poses = out_ / "poses.csv";
  const Exit ok = run("localizer", "--map " + local.string() + " --log " + log() + " --poses " + poses.string() + " " +
                                       start(), out_);
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.err.find("NOT georeferenced"), std::string::npos) << ok.err;
  const io::PoseTable t = io::read_pose_csv(poses.string());
  ASSERT_EQ(t.rows.size(), drive_->scans.size());
  for (const io::PoseRow& r : t.rows) {
    EXPECT_TRUE(std::isnan(r.latitude_deg));
    EXPECT_TRUE(std::isnan(r.longitude_deg));
  }
  EXPECT_LT(translation_distance(t.rows.back().pose, truth_at(t.rows.back().timestamp_s)), 0.05);
}

// Real data: a map from the intel-map ground truth, the intel-loc drive localized in it.
TEST(LocalizerReplay, IntelLocInAMapFromGroundTruth) {
  const fs::path data = UMBRA_DATASETS;
  for (const char* f : {"intel-map.log.gz", "intel-map.gt.tum", "intel-loc.log.gz", "intel-loc.gt.tum", "intel.origin"})
    if (!fs::exists(data / f)) GTEST_SKIP() << "dataset file " << (data / f) << " is absent";
  const fs::path dir = fs::temp_directory_path() / ("umbra_intel_replay_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const GeodeticPoint o = io::read_origin((data / "intel.origin").string());
  char origin[128];
  std::snprintf(origin, sizeof(origin), "%.9f,%.9f,%.3f", o.latitude_deg, o.longitude_deg, o.altitude_m);
  const Exit m = run("mapper", "--log " + (data / "intel-map.log.gz").string() + " --out " + (dir / "gt.map").string() +
                                   " --trajectory " + (data / "intel-map.gt.tum").string() +
                                   " --trajectory-origin " + origin + " --no-picture --quiet",
                     dir);
  ASSERT_EQ(m.code, 0) << m.err;
  const Exit l = run("localizer", "--map " + (dir / "gt.map").string() + " --log " +
                                      (data / "intel-loc.log.gz").string() + " --poses " + (dir / "poses.csv").string(),
                     dir);
  ASSERT_EQ(l.code, 0) << l.err;
  const io::PoseTable t = io::read_pose_csv((dir / "poses.csv").string());
  const Trajectory gt = io::read_tum((data / "intel-loc.gt.tum").string());
  const geo::LocalFrame frame(o);
  double sum2 = 0.0, worst = 0.0;
  std::size_t n = 0, matched = 0;
  for (const io::PoseRow& r : t.rows) {
    const auto it = std::lower_bound(gt.begin(), gt.end(), r.timestamp_s - 1e-3,
                                     [](const TimedPose& p, double s) { return p.timestamp_s < s; });
    if (it == gt.end() || std::abs(it->timestamp_s - r.timestamp_s) > 1e-3) continue;
    const Eigen::Vector3d en = frame.to_enu({r.latitude_deg, r.longitude_deg, o.altitude_m});
    const double e = (en.head<2>() - it->pose.translation()).norm();
    sum2 += e * e, worst = std::max(worst, e), ++n;
    matched += r.extra[3] == "matched";
  }
  fs::remove_all(dir);
  ASSERT_GT(n, 400u);
  // Looser than the benchmark's targets (0.04 m RMS in a ground-truth map).
  EXPECT_LT(std::sqrt(sum2 / n), 0.08);
  EXPECT_LT(worst, 1.0);
  EXPECT_GT(matched, n * 9 / 10);
}

}  // namespace
}  // namespace umbra
