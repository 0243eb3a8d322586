// Simulator world files: YAML parsed with yaml-cpp, every value checked with its line;
// the sensors, the drives, the static geometry and the `base:` stack.
#include "io/world_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"
#include "io/error.hpp"
#include "io/world_file_block.hpp"
#include "sim/laser_model.hpp"

namespace umbra::io {
namespace {

using namespace detail;

GeodeticPoint read_origin(Block b) {
  GeodeticPoint o;
  for (const char* k : {"latitude_deg", "longitude_deg"})
    if (!b.has(k)) b.where(k).fail("missing (required)");
  b.number("latitude_deg", &o.latitude_deg, {-90.0, 90.0}, "deg");
  b.number("longitude_deg", &o.longitude_deg, {-180.0, 180.0}, "deg");
  b.number("altitude_m", &o.altitude_m, {-1000.0, 10000.0}, "m");
  b.finish();
  return o;
}

sim::LaserConfig read_laser(Block b) {
  sim::LaserConfig c;
  b.number("max_range_m", &c.max_range_m, {0.1, 1000.0}, "m");
  b.number("fov_deg", &c.fov_deg, {0.1, 360.0}, "deg");
  b.number("resolution_deg", &c.resolution_deg, {0.01, 10.0}, "deg");
  b.number("range_noise_m", &c.range_noise_m, {0.0, 1.0}, "m");
  b.number("angle_noise_deg", &c.angle_noise_deg, {0.0, 5.0}, "deg");
  b.number("no_return_margin_m", &c.no_return_margin_m, {0.0, 100.0}, "m");
  b.finish();
  try {
    (void)sim::beam_geometry(c);
  } catch (const std::invalid_argument&) {
    b.where("resolution_deg").fail("fov_deg (" + number_text(c.fov_deg) + ") is not a whole number of resolution_deg");
  }
  return c;
}

SensorMounting read_mounting(Block b) {
  SensorMounting m;
  double yaw_deg = 0.0;
  b.number("x_m", &m.laser_in_robot.x, {-20.0, 20.0}, "m");
  b.number("y_m", &m.laser_in_robot.y, {-20.0, 20.0}, "m");
  b.number("yaw_deg", &yaw_deg, {-180.0, 180.0}, "deg");
  m.laser_in_robot.heading = wrap_angle(deg_to_rad(yaw_deg));
  b.finish();
  return m;
}

sim::OdometryConfig read_odometry(Block b) {
  sim::OdometryConfig c;
  b.number("scale_error", &c.scale_error, {-0.5, 0.5}, "");
  b.number("turn_bias_rad_per_m", &c.turn_bias_rad_per_m, {-0.1, 0.1}, "rad/m");
  b.number("ds_variance_m2_per_m", &c.ds_variance_m2_per_m, {0.0, 1.0}, "m^2/m");
  b.number("ds_variance_m2_per_rad", &c.ds_variance_m2_per_rad, {0.0, 1.0}, "m^2/rad");
  b.number("dr_variance_rad2_per_m", &c.dr_variance_rad2_per_m, {0.0, 1.0}, "rad^2/m");
  b.number("dr_variance_rad2_per_rad", &c.dr_variance_rad2_per_rad, {0.0, 1.0}, "rad^2/rad");
  b.number("step_m", &c.step_m, {0.001, 1.0}, "m");
  b.finish();
  return c;
}

sim::GpsConfig read_gps(Block b) {
  sim::GpsConfig c;
  b.number("rate_hz", &c.rate_hz, {0.01, 100.0}, "Hz");
  b.number("sigma_horizontal_m", &c.sigma_horizontal_m, {0.0, 100.0}, "m");
  b.number("sigma_vertical_m", &c.sigma_vertical_m, {0.0, 100.0}, "m");
  b.integer("minute_decimals", &c.minute_decimals, {1, 8});
  Block fix = b.child("fix");
  fix.integer("quality", &c.fix.quality, {1, 8});
  fix.integer("satellites", &c.fix.satellites, {0, 99});
  fix.number("hdop", &c.fix.hdop, {0.0, 99.9}, "");
  fix.finish();
  Block blocked = b.child("blocked");  // quality 0: no fix
  blocked.integer("satellites", &c.blocked.satellites, {0, 99});
  blocked.number("hdop", &c.blocked.hdop, {0.0, 99.9}, "");
  blocked.finish();
  b.finish();
  return c;
}

struct Sensors {
  sim::LaserConfig laser;
  SensorMounting mounting;
  sim::OdometryConfig odometry;
  sim::GpsConfig gps;
};

sim::DriveScenario read_drive(Block b, const Sensors& sensors, const std::string& name, std::uint64_t stream,
                              double default_exit_m) {
  sim::DriveScenario d;
  d.name = name;
  d.seed_stream = stream;
  d.laser = sensors.laser, d.mounting = sensors.mounting, d.odometry = sensors.odometry, d.gps = sensors.gps;
  d.gps_windows.exit_m = default_exit_m;
  b.number("start_time_s", &d.start_time_s, {0.0, 1e10}, "s");
  b.number("laser_rate_hz", &d.laser_rate_hz, {0.01, 100.0}, "Hz");
  b.number("gps_entry_m", &d.gps_windows.entry_m, {0.0, 1e6}, "m");
  b.number("gps_exit_m", &d.gps_windows.exit_m, {0.0, 1e6}, "m");
  b.number("gps_every_m", &d.gps_windows.every_m, {0.0, 1e7}, "m");
  b.number("gps_window_m", &d.gps_windows.window_m, {0.0, 1e6}, "m");
  if (b.has("speed_profile")) d.speed_profile = read_speed_profile(b.get("speed_profile"), b.where("speed_profile"));
  d.path = read_path(b.child("path", true), false);
  d.gps_faults = read_gps_faults(b);
  b.finish();
  return d;
}

sim::Polygon read_polygon(Block b) {
  sim::Polygon p;
  b.boolean("closed", &p.closed);
  p.points = to_points(b.get("points", true), b.where("points"), p.closed ? 3 : 2);
  b.finish();
  return p;
}

sim::Circle read_circle(Block& b) {
  sim::Circle c;
  c.center = to_point(b.get("center", true), b.where("center"));
  if (!b.has("radius_m")) b.where("radius_m").fail("missing (required)");
  b.number("radius_m", &c.radius_m, {0.001, 1000.0}, "m");
  return c;
}

sim::FoliagePatch read_foliage(Block b) {
  sim::FoliagePatch f;
  b.number("return_rate_per_m", &f.return_rate_per_m, {0.001, 1000.0}, "1/m");
  if (b.has("points") == b.has("center")) b.where("points").fail("a foliage patch needs either points or center/radius_m");
  if (b.has("points")) {
    f.shape = sim::FoliagePatch::Shape::kPolygon;
    f.polygon.points = to_points(b.get("points"), b.where("points"), 3);
  } else {
    f.shape = sim::FoliagePatch::Shape::kCircle;
    f.circle = read_circle(b);
  }
  b.finish();
  return f;
}

void read_geometry(Block b, sim::World* world) {
  world->polygons = read_list<sim::Polygon>(b, "polygons", [](Block& x) { return read_polygon(x); });
  world->circles = read_list<sim::Circle>(b, "circles", [](Block& x) {
    const sim::Circle c = read_circle(x);
    x.finish();
    return c;
  });
  world->foliage = read_list<sim::FoliagePatch>(b, "foliage", [](Block& x) { return read_foliage(x); });
  b.finish();
}

void check_name(const std::string& name, const Where& w) {
  if (name.empty()) w.fail("must not be empty");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      w.fail("'" + name + "' may only hold letters, digits, '-', '_' and '.' (it names the output files)");
}

constexpr int kMaxBaseDepth = 8;

YAML::Node load_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, static_cast<std::uint64_t>(e.mark.line + 1), "", "not valid YAML: " + e.msg);
  }
}

/// The text of a file, or nullopt when it cannot be read.
std::optional<std::string> slurp(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ss.str();
}

/// The file and the `base:` files under it, the deepest base first. `files` owns the
/// names the layers point to (a deque: they stay put).
void stack_layers(const std::string& text, std::deque<std::string>* files, std::vector<Layer>* layers, int depth) {
  const std::string& file = files->back();
  const YAML::Node root = load_yaml(text, file);
  if (!root.IsMap()) throw ConfigError(file, 1, "", "expected a map of keys at the top level");
  const YAML::Node base = root["base"];
  if (base.IsDefined()) {
    const Where w{&file, "base", line_of(base)};
    if (!base.IsScalar() || base.Scalar().empty()) w.fail("expected the path of a world file");
    if (depth >= kMaxBaseDepth) w.fail("base files nest deeper than " + std::to_string(kMaxBaseDepth) + " (a cycle?)");
    const std::filesystem::path dir = std::filesystem::path(file).parent_path();
    const std::string path = (dir / base.Scalar()).string();  // an absolute base stays absolute
    const std::optional<std::string> base_text = slurp(path);
    if (!base_text) w.fail("cannot read the base world file " + path);
    files->push_back(path);
    stack_layers(*base_text, files, layers, depth + 1);
  }
  layers->push_back({root, &file});
}

}  // namespace

sim::SimulationSpec parse_world_file(const std::string& yaml_text, const std::string& origin) {
  std::deque<std::string> files{origin};
  std::vector<Layer> layers;
  stack_layers(yaml_text, &files, &layers, 0);
  Block top(layers, Where{&files.front(), "", 1});
  (void)top.get("base");  // resolved above
  sim::SimulationSpec spec;
  top.text("name", &spec.world.name, true);
  check_name(spec.world.name, top.where("name"));
  spec.world.origin = read_origin(top.child("origin", true));
  Sensors sensors;
  sensors.laser = read_laser(top.child("laser"));
  sensors.mounting = read_mounting(top.child("mounting"));
  sensors.odometry = read_odometry(top.child("odometry"));
  sensors.gps = read_gps(top.child("gps"));
  Block drives = top.child("drives", true);
  spec.map_drive = read_drive(drives.child("map", true), sensors, "map", 0, 15.0);
  spec.loc_drive = read_drive(drives.child("loc", true), sensors, "loc", 1, 0.0);
  drives.finish();
  read_geometry(top.child("geometry"), &spec.world);
  spec.world.movers = read_movers(top);
  top.finish();
  return spec;
}

sim::SimulationSpec read_world_file(const std::string& path) {
  const std::optional<std::string> text = slurp(path);
  if (!text) throw FileError(path, 0, "", "cannot read world file");
  return parse_world_file(*text, path);
}

}  // namespace umbra::io
