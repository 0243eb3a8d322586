// World files: what moves and what changes over a drive: paths (open or closed),
// speed profiles, the movers, the drives' GPS faults.
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/angles.hpp"
#include "io/world_file_block.hpp"
#include "sim/movers.hpp"
#include "sim/path.hpp"

namespace umbra::io::detail {
namespace {

/// One of a fixed set of words.
template <class T>
T to_choice(Block& b, const std::string& key, const std::vector<std::pair<std::string, T>>& choices, T fallback,
            bool required) {
  std::string word;
  b.text(key, &word, required);
  if (word.empty() && !required) return fallback;
  std::string names;
  for (const auto& [name, value] : choices) {
    if (name == word) return value;
    names += (names.empty() ? "" : ", ") + name;
  }
  b.where(key).fail("'" + word + "' is not one of " + names);
}

sim::GpsFaultSpan read_span(Block& b) {
  sim::GpsFaultSpan span;
  const bool by_m = b.has("from_m") || b.has("to_m"), by_s = b.has("from_s") || b.has("to_s");
  const bool by_fixes = b.has("fixes");
  if (by_m + by_s + by_fixes != 1)
    b.where("fixes").fail("a fault needs exactly one of fixes, from_m/to_m or from_s/to_s");
  if (by_fixes) {
    span.by = sim::GpsFaultSpan::By::kFixes;
    const YAML::Node v = b.get("fixes");
    const Where w = b.where("fixes");
    if (!v.IsSequence() || v.size() == 0) w.fail("expected a list of fix indices (negative: from the end)");
    for (std::size_t i = 0; i < v.size(); ++i)
      span.fixes.push_back(to_integer(v[i], w.at("[" + std::to_string(i) + "]", v[i]), {-1e9, 1e9}));
    return span;
  }
  span.by = by_m ? sim::GpsFaultSpan::By::kArcLength : sim::GpsFaultSpan::By::kTime;
  const std::string from = by_m ? "from_m" : "from_s", to = by_m ? "to_m" : "to_s", unit = by_m ? "m" : "s";
  b.number(from, &span.from, {-1e7, 1e7}, unit);
  b.number(to, &span.to, {-1e7, 1e7}, unit);
  if (b.has(to) && (span.from < 0.0) == (span.to < 0.0) && span.to < span.from)
    b.where(to).fail("the interval ends before it starts (" + from + " " + number_text(span.from) + ")");
  return span;
}

sim::GpsFault read_fault(Block& b) {
  sim::GpsFault f;
  f.kind = to_choice<sim::GpsFaultKind>(
      b, "kind",
      {{"float", sim::GpsFaultKind::kFloat}, {"multipath", sim::GpsFaultKind::kMultipath},
       {"dropout", sim::GpsFaultKind::kDropout}},
      f.kind, true);
  f.span = read_span(b);
  if (f.kind == sim::GpsFaultKind::kFloat) {
    b.integer("quality", &f.reported.quality, {1, 8});
    b.integer("satellites", &f.reported.satellites, {0, 99});
    b.number("hdop", &f.reported.hdop, {0.0, 99.9}, "");
    b.number("sigma_horizontal_m", &f.sigma_horizontal_m, {0.0, 100.0}, "m");
    b.number("sigma_vertical_m", &f.sigma_vertical_m, {0.0, 100.0}, "m");
  } else if (f.kind == sim::GpsFaultKind::kMultipath) {
    if (!b.has("offset_m")) b.where("offset_m").fail("missing (required)");
    b.number("offset_m", &f.offset_m, {1.0, 1000.0}, "m");
    if (b.has("direction_deg")) {
      double deg = 0.0;
      b.number("direction_deg", &deg, {-360.0, 360.0}, "deg");
      f.direction_rad = deg_to_rad(deg);
    }
  }
  b.finish();
  return f;
}

sim::Mover read_mover(Block& b) {
  sim::Mover m;
  m.shape = to_choice<sim::Mover::Shape>(b, "shape", {{"circle", sim::Mover::Shape::kCircle}, {"box", sim::Mover::Shape::kBox}},
                                         m.shape, true);
  if (m.shape == sim::Mover::Shape::kCircle) {
    b.number("radius_m", &m.radius_m, {0.05, 5.0}, "m");
  } else {
    b.number("length_m", &m.length_m, {0.1, 30.0}, "m");
    b.number("width_m", &m.width_m, {0.1, 30.0}, "m");
    m.speed_profile = {{0.0, 8.0}};
  }
  m.path = read_path(b.child("path", true), true);
  if (b.has("speed_profile")) m.speed_profile = read_speed_profile(b.get("speed_profile"), b.where("speed_profile"));
  b.number("start_time_s", &m.start_time_s, {0.0, 1e10}, "s");
  m.repeat = to_choice<sim::MoverRepeat>(b, "repeat",
                                         {{"once", sim::MoverRepeat::kOnce},
                                          {"back_and_forth", sim::MoverRepeat::kBackAndForth},
                                          {"loop", sim::MoverRepeat::kLoop}},
                                         m.repeat, false);
  if (m.repeat == sim::MoverRepeat::kLoop && !m.path.closed) b.where("repeat").fail("loop needs a closed path");
  b.finish();
  try {
    (void)sim::MoverTrack(m);
  } catch (const std::invalid_argument& e) {
    b.where("path").fail(e.what());
  }
  return m;
}

}  // namespace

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

sim::PathSpec read_path(Block b, bool for_mover) {
  sim::PathSpec p;
  p.waypoints = to_points(b.get("waypoints", true), b.where("waypoints"), 2);
  b.boolean("closed", &p.closed);
  b.number("corner_radius_m", &p.corner_radius_m, {0.1, 1e5}, "m");
  b.number("lateral_offset_m", &p.lateral_offset_m, {-100.0, 100.0}, "m");
  if (!for_mover) {  // movers: the repeat says what follows the end; no wave
    if (b.has("laps") && !p.closed) b.where("laps").fail("laps needs closed: true");
    b.number("laps", &p.laps, {0.01, 1000.0}, "");
    Block wave = b.child("wave");
    double phase_deg = 0.0;
    wave.number("amplitude_m", &p.wave_amplitude_m, {0.0, 100.0}, "m");
    wave.number("wavelength_m", &p.wave_length_m, {0.1, 1e6}, "m");
    wave.number("phase_deg", &phase_deg, {-360.0, 360.0}, "deg");
    p.wave_phase_rad = deg_to_rad(phase_deg);
    wave.finish();
  }
  b.finish();
  try {
    (void)sim::Path(p);
  } catch (const std::invalid_argument& e) {
    b.where("waypoints").fail(e.what());
  }
  return p;
}

std::vector<sim::Mover> read_movers(Block& top) {
  return read_list<sim::Mover>(top, "movers", [](Block& b) { return read_mover(b); });
}

std::vector<sim::GpsFault> read_gps_faults(Block& drive) {
  return read_list<sim::GpsFault>(drive, "gps_faults", [](Block& b) { return read_fault(b); });
}

}  // namespace umbra::io::detail
