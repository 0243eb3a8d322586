// The world file loader: a minimal file, defaults, errors naming key and line; closed
// paths, movers, GPS faults and worlds built on a base file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "io/error.hpp"
#include "io/world_file.hpp"

namespace umbra::io {
namespace {

const char* kMinimal = R"(name: tiny
origin: {latitude_deg: 48.0, longitude_deg: 11.0}
drives:
  map:
    path: {waypoints: [[0, 0], [100, 0]]}
  loc:
    path:
      waypoints: [[0, 0], [100, 0]]
      lateral_offset_m: 1.0
geometry:
  polygons:
    - {points: [[0, 10], [100, 10], [100, 20]]}
    - {closed: false, points: [[0, -10], [100, -10]]}
  circles:
    - {center: [50, 5], radius_m: 0.3}
  foliage:
    - {center: [20, -5], radius_m: 2.0}
    - {points: [[60, -6], [70, -6], [70, -5]], return_rate_per_m: 0.8}
)";

std::string error_of(const std::string& text) {
  try {
    (void)parse_world_file(text, "w.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "test text lacks '" << from << "'";
  else text.replace(at, from.size(), to);
  return text;
}

TEST(WorldFile, MinimalFileWithDefaults) {
  const sim::SimulationSpec s = parse_world_file(kMinimal, "w.yaml");
  EXPECT_EQ(s.world.name, "tiny");
  EXPECT_NEAR(s.world.origin.latitude_deg, 48.0, 1e-12);
  EXPECT_NEAR(s.world.origin.altitude_m, 0.0, 1e-12);
  ASSERT_EQ(s.world.polygons.size(), 2u);
  EXPECT_TRUE(s.world.polygons[0].closed);
  EXPECT_FALSE(s.world.polygons[1].closed);
  ASSERT_EQ(s.world.circles.size(), 1u);
  EXPECT_NEAR(s.world.circles[0].radius_m, 0.3, 1e-12);
  ASSERT_EQ(s.world.foliage.size(), 2u);
  EXPECT_EQ(s.world.foliage[0].shape, sim::FoliagePatch::Shape::kCircle);
  EXPECT_NEAR(s.world.foliage[0].return_rate_per_m, 0.5, 1e-12);
  EXPECT_EQ(s.world.foliage[1].shape, sim::FoliagePatch::Shape::kPolygon);
  EXPECT_NEAR(s.world.foliage[1].return_rate_per_m, 0.8, 1e-12);
  // Sensor defaults (the paper's laser) reach both drives; the drives differ in role.
  EXPECT_NEAR(s.map_drive.laser.max_range_m, 80.0, 1e-12);
  EXPECT_NEAR(s.loc_drive.laser.resolution_deg, 0.5, 1e-12);
  EXPECT_EQ(s.map_drive.gps.minute_decimals, 5);
  EXPECT_EQ(s.map_drive.name, "map");
  EXPECT_EQ(s.loc_drive.name, "loc");
  EXPECT_NE(s.map_drive.seed_stream, s.loc_drive.seed_stream);
  EXPECT_NEAR(s.map_drive.gps_windows.exit_m, 15.0, 1e-12);
  EXPECT_NEAR(s.loc_drive.gps_windows.exit_m, 0.0, 1e-12);
  EXPECT_NEAR(s.loc_drive.path.lateral_offset_m, 1.0, 1e-12);
}

TEST(WorldFile, SensorBlocksAndUnits) {
  const std::string text = std::string(kMinimal) +
                           "laser: {max_range_m: 30, fov_deg: 270, resolution_deg: 0.25}\n"
                           "mounting: {x_m: 1.5, yaw_deg: 90}\n"
                           "gps: {fix: {quality: 5}, minute_decimals: 4}\n"
                           "odometry: {scale_error: -0.02}\n";
  const sim::SimulationSpec s = parse_world_file(text, "w.yaml");
  EXPECT_NEAR(s.map_drive.laser.max_range_m, 30.0, 1e-12);
  EXPECT_NEAR(s.loc_drive.laser.fov_deg, 270.0, 1e-12);
  EXPECT_NEAR(s.map_drive.mounting.laser_in_robot.x, 1.5, 1e-12);
  EXPECT_NEAR(s.map_drive.mounting.laser_in_robot.heading, kPi / 2, 1e-12);
  EXPECT_EQ(s.loc_drive.gps.fix.quality, 5);
  EXPECT_EQ(s.loc_drive.gps.minute_decimals, 4);
  EXPECT_NEAR(s.map_drive.odometry.scale_error, -0.02, 1e-12);
}

TEST(WorldFile, UnknownKeyNamesKeyAndLine) {
  std::string msg = error_of(replaced(kMinimal, "      lateral_offset_m: 1.0", "      lateral_ofset_m: 1.0"));
  EXPECT_NE(msg.find("w.yaml:9"), std::string::npos) << msg;
  EXPECT_NE(msg.find("drives.loc.path.lateral_ofset_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
  msg = error_of(std::string(kMinimal) + "colour: blue\n");
  EXPECT_NE(msg.find("w.yaml:19: colour: unknown key"), std::string::npos) << msg;
  msg = error_of(replaced(kMinimal, "{center: [50, 5], radius_m: 0.3}", "{center: [50, 5], radius: 0.3}"));
  EXPECT_NE(msg.find("w.yaml:15"), std::string::npos) << msg;
  EXPECT_NE(msg.find("geometry.circles[0]"), std::string::npos) << msg;
}

TEST(WorldFile, OutOfRangeAndMalformedValuesNameKeyAndLine) {
  std::string msg = error_of(std::string(kMinimal) + "laser:\n  max_range_m: -3\n");
  EXPECT_NE(msg.find("w.yaml:20: laser.max_range_m: value -3 is out of range"), std::string::npos) << msg;
  msg = error_of(replaced(kMinimal, "radius_m: 0.3", "radius_m: 0"));
  EXPECT_NE(msg.find("w.yaml:15: geometry.circles[0].radius_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  msg = error_of(replaced(kMinimal, "latitude_deg: 48.0", "latitude_deg: north"));
  EXPECT_NE(msg.find("w.yaml:2: origin.latitude_deg: expected a number"), std::string::npos) << msg;
  msg = error_of(std::string(kMinimal) + "gps: {minute_decimals: 4.5}\n");
  EXPECT_NE(msg.find("gps.minute_decimals: expected an integer"), std::string::npos) << msg;
  msg = error_of(std::string(kMinimal) + "laser: {fov_deg: 100, resolution_deg: 0.3}\n");
  EXPECT_NE(msg.find("laser.resolution_deg"), std::string::npos) << msg;
  msg = error_of(replaced(kMinimal, "[[0, 10], [100, 10], [100, 20]]", "[[0, 10], [100, 10]]"));
  EXPECT_NE(msg.find("w.yaml:12: geometry.polygons[0].points: expected at least 3 points"), std::string::npos)
      << msg;
}

TEST(WorldFile, InconsistentPathsAndMissingKeys) {
  std::string msg = error_of(
      replaced(kMinimal, "path: {waypoints: [[0, 0], [100, 0]]}",
               "path: {waypoints: [[0, 0], [10, 0], [10, 10]], corner_radius_m: 50}"));
  EXPECT_NE(msg.find("w.yaml:5: drives.map.path.waypoints"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not fit"), std::string::npos) << msg;
  msg = error_of(replaced(kMinimal, "name: tiny\n", ""));
  EXPECT_NE(msg.find("name: missing"), std::string::npos) << msg;
  msg = error_of(replaced(kMinimal, "name: tiny", "name: a/b"));
  EXPECT_NE(msg.find("w.yaml:1: name"), std::string::npos) << msg;
  msg = error_of(replaced(kMinimal, "drives:\n  map:", "drives:\n  mapping:"));
  EXPECT_NE(msg.find("drives.map: missing"), std::string::npos) << msg;
  msg = error_of("name: [unclosed\n");
  EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << msg;
  msg = error_of(std::string(kMinimal) + "name: again\n");
  EXPECT_NE(msg.find("duplicate key"), std::string::npos) << msg;
}

// The minimal file with a looping mover, a walker, a car and GPS faults.
const char* kMoving = R"(name: busy
origin: {latitude_deg: 48.0, longitude_deg: 11.0}
drives:
  map:
    path: {waypoints: [[0, 0], [100, 0], [100, 100], [0, 100]], closed: true, laps: 1.5}
    gps_faults:
      - {kind: multipath, fixes: [2, -1], offset_m: 25.0, direction_deg: 90}
      - {kind: multipath, from_m: 30, to_m: 40, offset_m: 12.0}
      - {kind: float, from_m: -50, sigma_horizontal_m: 0.4, hdop: 1.2}
      - {kind: dropout, from_s: 10, to_s: 20}
  loc:
    path: {waypoints: [[0, 0], [100, 0]]}
movers:
  - shape: circle
    path: {waypoints: [[10, 5], [90, 5]]}
    speed_profile: [[0, 1.3]]
    start_time_s: 20
    repeat: back_and_forth
  - {shape: box, length_m: 4.0, width_m: 1.7, path: {waypoints: [[0, 2], [100, 2]], lateral_offset_m: -0.5}}
  - shape: circle
    radius_m: 0.25
    path: {waypoints: [[20, 20], [80, 20], [80, 80], [20, 80]], closed: true, corner_radius_m: 5}
    repeat: loop
)";

TEST(WorldFile, ClosedPathsMoversAndFaults) {
  const sim::SimulationSpec s = parse_world_file(kMoving, "w.yaml");
  EXPECT_TRUE(s.map_drive.path.closed);
  EXPECT_NEAR(s.map_drive.path.laps, 1.5, 1e-12);
  EXPECT_FALSE(s.loc_drive.path.closed);
  ASSERT_EQ(s.map_drive.gps_faults.size(), 4u);
  EXPECT_TRUE(s.loc_drive.gps_faults.empty());
  const auto& f = s.map_drive.gps_faults;
  EXPECT_EQ(f[0].kind, sim::GpsFaultKind::kMultipath);
  EXPECT_EQ(f[0].span.by, sim::GpsFaultSpan::By::kFixes);
  ASSERT_EQ(f[0].span.fixes.size(), 2u);
  EXPECT_EQ(f[0].span.fixes[1], -1);
  EXPECT_NEAR(f[0].offset_m, 25.0, 1e-12);
  ASSERT_TRUE(f[0].direction_rad.has_value());
  EXPECT_NEAR(*f[0].direction_rad, kPi / 2, 1e-12);
  EXPECT_FALSE(f[1].direction_rad.has_value());
  EXPECT_EQ(f[1].span.by, sim::GpsFaultSpan::By::kArcLength);
  EXPECT_NEAR(f[1].span.to, 40.0, 1e-12);
  EXPECT_EQ(f[2].kind, sim::GpsFaultKind::kFloat);
  EXPECT_NEAR(f[2].span.from, -50.0, 1e-12);
  EXPECT_TRUE(std::isinf(f[2].span.to));
  EXPECT_EQ(f[2].reported.quality, 5);
  EXPECT_NEAR(f[2].reported.hdop, 1.2, 1e-12);
  EXPECT_NEAR(f[2].sigma_horizontal_m, 0.4, 1e-12);
  EXPECT_EQ(f[3].kind, sim::GpsFaultKind::kDropout);
  EXPECT_EQ(f[3].span.by, sim::GpsFaultSpan::By::kTime);
  ASSERT_EQ(s.world.movers.size(), 3u);
  const auto& m = s.world.movers;
  EXPECT_EQ(m[0].shape, sim::Mover::Shape::kCircle);
  EXPECT_NEAR(m[0].radius_m, 0.3, 1e-12);
  EXPECT_NEAR(m[0].speed_profile.front().speed_mps, 1.3, 1e-12);
  EXPECT_NEAR(m[0].start_time_s, 20.0, 1e-12);
  EXPECT_EQ(m[0].repeat, sim::MoverRepeat::kBackAndForth);
  EXPECT_EQ(m[1].shape, sim::Mover::Shape::kBox);
  EXPECT_NEAR(m[1].length_m, 4.0, 1e-12);
  EXPECT_NEAR(m[1].width_m, 1.7, 1e-12);
  EXPECT_NEAR(m[1].speed_profile.front().speed_mps, 8.0, 1e-12);  // a car's default
  EXPECT_EQ(m[1].repeat, sim::MoverRepeat::kOnce);
  EXPECT_NEAR(m[1].path.lateral_offset_m, -0.5, 1e-12);
  EXPECT_EQ(m[2].repeat, sim::MoverRepeat::kLoop);
  EXPECT_TRUE(m[2].path.closed);
  // And it simulates.
  const sim::SimulatedDrive d = sim::simulate_drive(s.world, s.map_drive, 1);
  EXPECT_GT(d.stats.path_length_m, 1.4 * 320.0);
  EXPECT_EQ(d.stats.gps_fixes, d.stats.gps_good + d.stats.gps_float + d.stats.gps_multipath + d.stats.gps_dropout +
                                   d.stats.gps_blocked);
  // Later faults win: the dropout (10-20 s at 3 m/s: s = 30-60 m) hides the second
  // jump, the float stretch over the last 50 m the last fix's jump.
  EXPECT_EQ(d.stats.gps_multipath, 1u);
  EXPECT_EQ(d.stats.gps_dropout, 11u);
  EXPECT_EQ(d.drive.gps[2].quality, 4);
  EXPECT_EQ(d.drive.gps.back().quality, 5);
  EXPECT_GT(d.stats.gps_float, 10u);
}

TEST(WorldFile, RejectsBadMoversAndFaultsWithFileAndLine) {
  struct Case {
    const char* from;
    const char* to;
    const char* expect;
  };
  const Case cases[] = {
      {"  - shape: circle\n    path:", "  - shape: circle\n    radius: 0.3\n    path:", "w.yaml:15: movers[0].radius: unknown key"},
      {"{shape: box, length_m: 4.0,", "{shape: box, radius_m: 0.3, length_m: 4.0,", "w.yaml:19: movers[1].radius_m: unknown key"},
      {"{shape: box,", "{shape: bus,", "w.yaml:19: movers[1].shape: 'bus' is not one of circle, box"},
      {"length_m: 4.0", "length_m: 45", "w.yaml:19: movers[1].length_m: value 45 is out of range [0.1, 30] m"},
      {"    radius_m: 0.25", "    radius_m: -1", "w.yaml:21: movers[2].radius_m: value -1 is out of range"},
      {"[20, 80]], closed: true, corner_radius_m: 5}", "[20, 80]], corner_radius_m: 5}",
       "w.yaml:23: movers[2].repeat: loop needs a closed path"},
      {"    repeat: back_and_forth", "    repeat: sometimes", "w.yaml:18: movers[0].repeat: 'sometimes' is not one of"},
      {"    start_time_s: 20", "    start_time_s: -2", "w.yaml:17: movers[0].start_time_s: value -2 is out of range"},
      {"[[10, 5], [90, 5]]}", "[[10, 5], [90, 5]], wave: {amplitude_m: 1}}", "w.yaml:15: movers[0].path.wave: unknown key"},
      {"offset_m: 25.0", "offset_m: 0.5", "w.yaml:7: drives.map.gps_faults[0].offset_m: value 0.5 is out of range [1, 1000] m"},
      {"{kind: multipath, from_m: 30, to_m: 40, offset_m: 12.0}", "{kind: multipath, from_m: 30, to_m: 40}",
       "w.yaml:8: drives.map.gps_faults[1].offset_m: missing"},
      {"from_m: 30, to_m: 40", "from_m: 30, to_m: 20", "w.yaml:8: drives.map.gps_faults[1].to_m: the interval ends before"},
      {"from_m: 30, to_m: 40", "fixes: [1], to_m: 40", "drives.map.gps_faults[1].fixes: a fault needs exactly one of"},
      {"{kind: dropout,", "{kind: jam,", "w.yaml:10: drives.map.gps_faults[3].kind: 'jam' is not one of float, multipath, dropout"},
      {"{kind: dropout, from_s: 10, to_s: 20}", "{kind: dropout, from_s: 10, to_s: 20, offset_m: 3}",
       "w.yaml:10: drives.map.gps_faults[3].offset_m: unknown key"},
      {"{kind: float, from_m: -50,", "{kind: float, from_m: -50, direction_deg: 3,", "gps_faults[2].direction_deg: unknown key"},
      {"fixes: [2, -1]", "fixes: [2.5]", "w.yaml:7: drives.map.gps_faults[0].fixes[0]: expected an integer"},
      {"fixes: [2, -1]", "fixes: []", "drives.map.gps_faults[0].fixes: expected a list of fix indices"},
      {"sigma_horizontal_m: 0.4", "sigma_horizontal_m: 400", "gps_faults[2].sigma_horizontal_m: value 400 is out of range"},
      {"closed: true, laps: 1.5}", "laps: 1.5}", "w.yaml:5: drives.map.path.laps: laps needs closed: true"},
      {"laps: 1.5}", "laps: 0}", "w.yaml:5: drives.map.path.laps: value 0 is out of range"},
      {"closed: true, laps", "closed: yes, laps", "w.yaml:5: drives.map.path.closed: expected true or false"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(replaced(kMoving, c.from, c.to));
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "case '" << c.to << "': " << msg;
  }
  // A closed path whose corners do not fit: the loader names the waypoints.
  const std::string msg =
      error_of(replaced(kMoving, "closed: true, laps: 1.5}", "closed: true, laps: 1.5, corner_radius_m: 60}"));
  EXPECT_NE(msg.find("w.yaml:5: drives.map.path.waypoints: the corner arcs at waypoints"), std::string::npos) << msg;
}

namespace fs = std::filesystem;

class BaseFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("umbra_world_base_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "sub");
    std::ofstream(dir_ / "sub" / "base.yaml") << kMinimal;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string error_reading(const std::string& path) {
    try {
      (void)read_world_file(path);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(BaseFiles, ADerivedWorldReplacesAndAddsKeys) {
  const std::string derived = write("derived.yaml", R"(base: sub/base.yaml
name: derived
laser: {max_range_m: 30}
drives:
  map:
    gps_faults:
      - {kind: dropout, from_m: -10}
movers:
  - {shape: circle, path: {waypoints: [[10, 0], [20, 0]]}}
)");
  const sim::SimulationSpec d = read_world_file(derived);
  const sim::SimulationSpec b = read_world_file((dir_ / "sub" / "base.yaml").string());
  EXPECT_EQ(d.world.name, "derived");
  EXPECT_NEAR(d.world.origin.latitude_deg, 48.0, 1e-12);
  // The base's geometry and drives, the derived file's additions.
  ASSERT_EQ(d.world.polygons.size(), b.world.polygons.size());
  EXPECT_LT((d.world.polygons[0].points[2] - b.world.polygons[0].points[2]).norm(), 1e-12);
  EXPECT_EQ(d.world.circles.size(), b.world.circles.size());
  EXPECT_EQ(d.world.foliage.size(), b.world.foliage.size());
  EXPECT_EQ(d.world.movers.size(), 1u);
  EXPECT_EQ(d.map_drive.gps_faults.size(), 1u);
  ASSERT_EQ(d.map_drive.path.waypoints.size(), 2u);  // merged into drives.map: the base's path stays
  EXPECT_NEAR(d.loc_drive.path.lateral_offset_m, 1.0, 1e-12);
  // laser merged key by key: max range replaced, the rest the defaults.
  EXPECT_NEAR(d.map_drive.laser.max_range_m, 30.0, 1e-12);
  EXPECT_NEAR(d.map_drive.laser.fov_deg, 180.0, 1e-12);
  EXPECT_NEAR(b.map_drive.laser.max_range_m, 80.0, 1e-12);
}

TEST_F(BaseFiles, ErrorsNameTheFileTheValueCameFrom) {
  // In the derived file: its own name and line.
  const std::string typo = write("typo.yaml", "base: sub/base.yaml\nname: typo\ndrives:\n  map:\n    gps_fault: []\n");
  std::string msg = error_reading(typo);
  EXPECT_NE(msg.find("typo.yaml:5: drives.map.gps_fault: unknown key"), std::string::npos) << msg;
  // In the base file: the base's name and line.
  std::ofstream(dir_ / "sub" / "bad.yaml") << replaced(kMinimal, "radius_m: 0.3", "radius_m: -0.3");
  const std::string on_bad = write("on_bad.yaml", "base: sub/bad.yaml\nname: on_bad\n");
  msg = error_reading(on_bad);
  EXPECT_NE(msg.find("bad.yaml:15: geometry.circles[0].radius_m"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("on_bad.yaml"), std::string::npos) << msg;
  // A derived value that breaks the base's path: named where it was written.
  const std::string tight = write("tight.yaml", "base: sub/base.yaml\nname: tight\ndrives:\n  loc:\n    path:\n"
                                                "      lateral_offset_m: 150\n");
  msg = error_reading(tight);
  EXPECT_NE(msg.find("tight.yaml:6: drives.loc.path.lateral_offset_m: value 150 is out of range"), std::string::npos)
      << msg;
  // A missing base, a cycle.
  msg = error_reading(write("lost.yaml", "name: lost\nbase: nowhere.yaml\n"));
  EXPECT_NE(msg.find("lost.yaml:2: base: cannot read the base world file"), std::string::npos) << msg;
  write("a.yaml", "base: b.yaml\nname: a\n");
  msg = error_reading(write("b.yaml", "base: a.yaml\nname: b\n"));
  EXPECT_NE(msg.find("base: base files nest deeper than 8"), std::string::npos) << msg;
}

TEST(WorldFile, StreetWorldLoads) {
  const sim::SimulationSpec s = read_world_file(std::string(UMBRA_SOURCE_DIR) + "/config/worlds/street.yaml");
  EXPECT_EQ(s.world.name, "street");
  EXPECT_GT(s.world.polygons.size(), 40u);
  EXPECT_GT(s.world.circles.size(), 50u);
  EXPECT_GT(s.world.foliage.size(), 20u);
  EXPECT_THROW(read_world_file("/nonexistent/world.yaml"), FileError);
}

}  // namespace
}  // namespace umbra::io
