// Simulator world files: YAML parsed with yaml-cpp, every value checked with its line.
#include "io/world_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"
#include "io/error.hpp"
#include "sim/laser_model.hpp"
#include "sim/path.hpp"

namespace umbra::io {
namespace {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

std::uint64_t line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? static_cast<std::uint64_t>(m.line) + 1 : 0;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Where a value sits: the file, its dotted key and its line.
struct Where {
  const std::string* file;
  std::string key;
  std::uint64_t line;
  [[noreturn]] void fail(const std::string& reason) const { throw ConfigError(*file, line, key, reason); }
  Where at(const std::string& sub, const YAML::Node& n) const { return {file, key + sub, line_of(n) ? line_of(n) : line}; }
};

double to_number(const YAML::Node& v, const Where& w, Range r, const std::string& unit) {
  if (!v.IsScalar()) w.fail("expected a number");
  const std::string& text = v.Scalar();
  double out = 0.0;
  const char* first = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const auto res = std::from_chars(first, text.data() + text.size(), out);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(out))
    w.fail("expected a number, got '" + text + "'");
  if (out < r.min || out > r.max)
    w.fail("value " + text + " is out of range [" + number_text(r.min) + ", " + number_text(r.max) + "]" +
           (unit.empty() ? "" : " " + unit));
  return out;
}

int to_integer(const YAML::Node& v, const Where& w, Range r) {
  const double d = to_number(v, w, r, "");
  if (d != std::floor(d)) w.fail("expected an integer, got '" + v.Scalar() + "'");
  return static_cast<int>(d);
}

Eigen::Vector2d to_point(const YAML::Node& v, const Where& w) {
  if (!v.IsSequence() || v.size() != 2) w.fail("expected a point [x, y] in metres");
  const Range r{-1e7, 1e7};
  return {to_number(v[0], w.at("[0]", v[0]), r, "m"), to_number(v[1], w.at("[1]", v[1]), r, "m")};
}

std::vector<Eigen::Vector2d> to_points(const YAML::Node& v, const Where& w, std::size_t min_count) {
  if (!v.IsSequence()) w.fail("expected a list of points [[x, y], ...]");
  if (v.size() < min_count) w.fail("expected at least " + std::to_string(min_count) + " points");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(to_point(v[i], w.at("[" + std::to_string(i) + "]", v[i])));
  return out;
}

/// One YAML map whose keys must all be known: every key read marks it used, finish()
/// rejects the rest.
class Block {
 public:
  Block(const YAML::Node& node, const Where& where) : where_(where) {
    if (!node.IsDefined() || node.IsNull()) return;  // absent block: every default
    if (!node.IsMap()) where_.fail("expected a map of keys");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      for (const auto& e : entries_)
        if (e.key == key) Where{where_.file, path(key), line_of(kv.first)}.fail("duplicate key");
      entries_.push_back({key, line_of(kv.first), kv.second, false});
    }
  }

  std::string path(const std::string& key) const { return where_.key.empty() ? key : where_.key + "." + key; }
  Where where(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return {where_.file, path(key), e.line};
    return {where_.file, path(key), where_.line};
  }
  bool has(const std::string& key) const { return find_entry(key) != nullptr; }

  /// The value of `key`, or an undefined node when absent (marks the key used).
  YAML::Node get(const std::string& key, bool required = false) {
    for (auto& e : entries_) {
      if (e.key != key) continue;
      e.used = true;
      if (e.value.IsNull()) where(key).fail("has no value");
      return e.value;
    }
    if (required) where(key).fail("missing (required)");
    return YAML::Node(YAML::NodeType::Undefined);
  }

  void number(const std::string& key, double* out, Range r, const std::string& unit) {
    const YAML::Node v = get(key);
    if (v.IsDefined()) *out = to_number(v, where(key), r, unit);
  }
  void integer(const std::string& key, int* out, Range r) {
    const YAML::Node v = get(key);
    if (v.IsDefined()) *out = to_integer(v, where(key), r);
  }
  void boolean(const std::string& key, bool* out) {
    const YAML::Node v = get(key);
    if (!v.IsDefined()) return;
    const std::string t = v.IsScalar() ? v.Scalar() : "";
    if (t == "true") *out = true;
    else if (t == "false") *out = false;
    else where(key).fail("expected true or false");
  }
  void text(const std::string& key, std::string* out, bool required) {
    const YAML::Node v = get(key, required);
    if (!v.IsDefined()) return;
    if (!v.IsScalar()) where(key).fail("expected text");
    *out = v.Scalar();
  }
  Block child(const std::string& key, bool required = false) {
    const YAML::Node v = get(key, required);
    return Block(v, where(key));
  }

  void finish() const {
    for (const auto& e : entries_)
      if (!e.used) Where{where_.file, path(e.key), e.line}.fail("unknown key");
  }

 private:
  struct Entry {
    std::string key;
    std::uint64_t line;
    YAML::Node value;
    bool used;
  };
  const Entry* find_entry(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }
  Where where_;
  std::vector<Entry> entries_;
};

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

std::vector<sim::SpeedKnot> read_speed_profile(const YAML::Node& v, const Where& w) {
  if (!v.IsSequence() || v.size() == 0) w.fail("expected a list of [arc length m, speed m/s] pairs");
  std::vector<sim::SpeedKnot> knots;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Where wi = w.at("[" + std::to_string(i) + "]", v[i]);
    if (!v[i].IsSequence() || v[i].size() != 2) wi.fail("expected [arc length m, speed m/s]");
    const double s = to_number(v[i][0], wi, {0.0, 1e7}, "m");
    const double speed = to_number(v[i][1], wi, {0.01, 100.0}, "m/s");
    if (!knots.empty() && !(s > knots.back().s_m)) wi.fail("arc lengths must increase");
    knots.push_back({s, speed});
  }
  return knots;
}

sim::PathSpec read_path(Block b) {
  sim::PathSpec p;
  p.waypoints = to_points(b.get("waypoints", true), b.where("waypoints"), 2);
  b.number("corner_radius_m", &p.corner_radius_m, {0.1, 1e5}, "m");
  b.number("lateral_offset_m", &p.lateral_offset_m, {-100.0, 100.0}, "m");
  Block wave = b.child("wave");
  double phase_deg = 0.0;
  wave.number("amplitude_m", &p.wave_amplitude_m, {0.0, 100.0}, "m");
  wave.number("wavelength_m", &p.wave_length_m, {0.1, 1e6}, "m");
  wave.number("phase_deg", &phase_deg, {-360.0, 360.0}, "deg");
  p.wave_phase_rad = deg_to_rad(phase_deg);
  wave.finish();
  b.finish();
  try {
    (void)sim::Path(p);
  } catch (const std::invalid_argument& e) {
    b.where("waypoints").fail(e.what());
  }
  return p;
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
  if (b.has("speed_profile")) d.speed_profile = read_speed_profile(b.get("speed_profile"), b.where("speed_profile"));
  d.path = read_path(b.child("path", true));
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

template <class T, class Read>
std::vector<T> read_list(Block& parent, const std::string& key, Read read) {
  std::vector<T> out;
  const YAML::Node v = parent.get(key);
  if (!v.IsDefined()) return out;
  const Where w = parent.where(key);
  if (!v.IsSequence()) w.fail("expected a list");
  for (std::size_t i = 0; i < v.size(); ++i) {
    Block item(v[i], w.at("[" + std::to_string(i) + "]", v[i]));
    out.push_back(read(item));
  }
  return out;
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

}  // namespace

sim::SimulationSpec parse_world_file(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin, static_cast<std::uint64_t>(e.mark.line + 1), "", "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(origin, 1, "", "expected a map of keys at the top level");
  Block top(root, Where{&origin, "", 1});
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
  top.finish();
  return spec;
}

sim::SimulationSpec read_world_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FileError(path, 0, "", "cannot open world file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw FileError(path, 0, "", "cannot read world file");
  return parse_world_file(ss.str(), path);
}

}  // namespace umbra::io
