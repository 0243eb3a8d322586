// The world file loader: a minimal file, defaults, and errors naming key and line.
#include <gtest/gtest.h>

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
