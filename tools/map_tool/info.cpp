// umbra-map info / validate.
#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "app/options.hpp"
#include "commands.hpp"
#include "geo/local_frame.hpp"
#include "io/map_file.hpp"
#include "json_writer.hpp"
#include "map_summary.hpp"

namespace umbra::map_tool {
namespace {

/// Fixed-point with `decimals` digits ("nan", "inf" as such).
std::string fixed(double v, int decimals) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

std::string latlon(double lat_deg, double lon_deg) {
  return fixed(std::fabs(lat_deg), 9) + (lat_deg >= 0 ? " N " : " S ") + fixed(std::fabs(lon_deg), 9) +
         (lon_deg >= 0 ? " E" : " W");
}

std::string range_text(const Extent& e) {
  return "x " + fixed(e.min.x(), 2) + " .. " + fixed(e.max.x(), 2) + " m, y " + fixed(e.min.y(), 2) + " .. " +
         fixed(e.max.y(), 2) + " m (" + fixed(e.max.x() - e.min.x(), 1) + " x " + fixed(e.max.y() - e.min.y(), 1) +
         " m)";
}

/// Control characters other than line breaks and tabs as '?', so that a map cannot
/// drive the terminal.
std::string printable(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') || c == 0x7f) c = '?';
  return out;
}

/// Multi-line values (YAML parameters) as an indented block.
void print_provenance(std::ostream& out, const io::MapInfo& info) {
  out << "provenance" << (info.provenance.empty() ? "     (none)" : "") << "\n";
  for (const auto& [key, raw] : info.provenance) {
    const std::string value = printable(raw);
    if (value.find('\n') == std::string::npos) {
      out << "  " << key << ": " << value << "\n";
      continue;
    }
    out << "  " << key << ": |\n";
    std::istringstream lines(value);
    for (std::string line; std::getline(lines, line);) out << "    " << line << "\n";
  }
}

/// "drives         1 (one drive)" or a line per drive: index, frames, label.
void print_drives(std::ostream& out, const io::MapInfo& info) {
  if (!info.fixes.empty()) out << "gps fixes      " << info.fixes.size() << " kept (an --update anchors the frames by them)\n";
  if (!info.links.empty())
    out << "network        " << info.links.size() << " links, " << info.visitors.size()
        << " visitor nodes (an --update solves them again with the new drive)\n";
  if (info.drive_labels.empty()) {
    out << "drives         1\n";
    return;
  }
  out << "drives         " << info.drive_labels.size() << "\n";
  for (std::size_t d = 0; d < info.drive_labels.size(); ++d)
    out << "  drive " << d << "      " << info.drive_frames[d] << " frames"
        << (info.drive_labels[d].empty() ? "" : ", " + printable(info.drive_labels[d])) << "\n";
}

void print_header(std::ostream& out, const std::string& path, const io::MapInfo& info) {
  const Pose2& m = info.mounting.laser_in_robot;
  out << "map            " << path << "\n"
      << "format         umbra map version " << info.format_version << ", " << info.file_bytes << " bytes\n"
      << "georeferenced  " << (info.georeferenced ? "yes" : "no (odometry frame; the origin means nothing)") << "\n"
      << "origin         " << latlon(info.origin.latitude_deg, info.origin.longitude_deg) << ", "
      << fixed(info.origin.altitude_m, 3) << " m (WGS84)\n"
      << "laser mounting x " << fixed(m.x, 3) << " m, y " << fixed(m.y, 3) << " m, heading " << fixed(m.heading, 4)
      << " rad\n"
      << "frames         " << info.frame_count << "\n"
      << "points         " << info.point_count << "\n";
  print_drives(out, info);
}

/// South-west and north-east corners of the point extent.
std::string geodetic_extent(const io::MapInfo& info, const Extent& e) {
  const geo::LocalFrame frame(info.origin);
  const GeodeticPoint sw = frame.to_geodetic(Eigen::Vector2d(e.min));
  const GeodeticPoint ne = frame.to_geodetic(Eigen::Vector2d(e.max));
  return "SW " + latlon(sw.latitude_deg, sw.longitude_deg) + ", NE " + latlon(ne.latitude_deg, ne.longitude_deg);
}

void print_summary(std::ostream& out, const io::MapInfo& info, const MapSummary& s) {
  if (s.frames == 0) return;
  out << "frame ids      " << s.min_id << " .. " << s.max_id << "\n"
      << "time           " << fixed(s.first_timestamp_s, 3) << " .. " << fixed(s.last_timestamp_s, 3) << " s ("
      << fixed(s.last_timestamp_s - s.first_timestamp_s, 1) << " s)\n"
      << "points/frame   " << fixed(double(s.points) / double(s.frames), 1) << " (" << s.min_points_per_frame
      << " .. " << s.max_points_per_frame << ")\n"
      << "path length    " << fixed(s.path_length_m, 1) << " m\n"
      << "frame extent   " << range_text(s.frame_extent) << "\n";
  if (s.point_extent.valid()) {
    out << "point extent   " << range_text(s.point_extent) << "\n";
    if (info.georeferenced) out << "               " << geodetic_extent(info, s.point_extent) << "\n";
  }
  out << "largest sigma  " << fixed(s.largest_sigma_xy_m, 3) << " m, " << fixed(s.largest_sigma_heading_rad, 4)
      << " rad\n";
}

/// A figure as text: counts as integers, the rest with 4 decimals, "-" when not measured.
std::string figure_text(const std::string& name, double v) {
  if (!std::isfinite(v)) return "-";
  const bool count = name.find("pairs") != std::string::npos || name == "gps_fixes" || name == "registrations";
  return fixed(v, count ? 0 : 4);
}

void print_self_check(std::ostream& out, const io::MapInfo& info) {
  if (!info.self_check) {
    out << "self-check     (none: the map was written before umbra checked its maps)\n";
    return;
  }
  const MapSelfCheck& c = *info.self_check;
  out << "self-check     " << c.verdict_name() << "\n";
  for (const auto& [name, value] : self_check_figures(c)) out << "  " << name << ": " << figure_text(name, value) << "\n";
  for (const std::string& why : c.reasons) out << "  suspect because: " << printable(why) << "\n";
}

void json_self_check(JsonWriter& j, const io::MapInfo& info) {
  if (!info.self_check) {
    j.null_field("self_check");
    return;
  }
  const MapSelfCheck& c = *info.self_check;
  j.begin_object("self_check");
  j.field("verdict", c.verdict_name());
  for (const auto& [name, value] : self_check_figures(c)) j.field(name, value);
  j.begin_array("reasons");
  for (const std::string& why : c.reasons) j.element(why);
  j.end_array();
  j.end_object();
}

void json_extent(JsonWriter& j, const std::string& key, const Extent& e) {
  j.begin_object(key);
  j.field("min_x_m", e.min.x());
  j.field("max_x_m", e.max.x());
  j.field("min_y_m", e.min.y());
  j.field("max_y_m", e.max.y());
  j.end_object();
}

void json_summary(JsonWriter& j, const io::MapInfo& info, const MapSummary& s) {
  if (s.frames == 0) return;
  j.field("first_id", s.min_id);
  j.field("last_id", s.max_id);
  j.field("first_timestamp_s", s.first_timestamp_s);
  j.field("last_timestamp_s", s.last_timestamp_s);
  j.field("min_points_per_frame", std::uint64_t{s.min_points_per_frame});
  j.field("max_points_per_frame", std::uint64_t{s.max_points_per_frame});
  j.field("path_length_m", s.path_length_m);
  json_extent(j, "frame_extent", s.frame_extent);
  if (s.point_extent.valid()) {
    json_extent(j, "point_extent", s.point_extent);
    if (info.georeferenced) {
      const geo::LocalFrame frame(info.origin);
      const GeodeticPoint sw = frame.to_geodetic(Eigen::Vector2d(s.point_extent.min));
      const GeodeticPoint ne = frame.to_geodetic(Eigen::Vector2d(s.point_extent.max));
      j.begin_object("geodetic_extent");
      j.field("south_deg", sw.latitude_deg);
      j.field("west_deg", sw.longitude_deg);
      j.field("north_deg", ne.latitude_deg);
      j.field("east_deg", ne.longitude_deg);
      j.end_object();
    }
  }
  j.field("largest_sigma_xy_m", s.largest_sigma_xy_m);
  j.field("largest_sigma_heading_rad", s.largest_sigma_heading_rad);
}

std::string json(const std::string& path, const io::MapInfo& info, const MapSummary* summary) {
  JsonWriter j;
  j.begin_object();
  j.field("path", path);
  j.field("format_version", info.format_version);
  j.field("file_bytes", info.file_bytes);
  j.field("validated", summary != nullptr);
  j.field("georeferenced", info.georeferenced);
  j.begin_object("origin");
  j.field("latitude_deg", info.origin.latitude_deg);
  j.field("longitude_deg", info.origin.longitude_deg);
  j.field("altitude_m", info.origin.altitude_m);
  j.end_object();
  j.begin_object("laser_in_robot");
  j.field("x_m", info.mounting.laser_in_robot.x);
  j.field("y_m", info.mounting.laser_in_robot.y);
  j.field("heading_rad", info.mounting.laser_in_robot.heading);
  j.end_object();
  j.field("frame_count", info.frame_count);
  j.field("point_count", info.point_count);
  j.field("kept_fixes", static_cast<std::uint64_t>(info.fixes.size()));
  j.field("network_links", static_cast<std::uint64_t>(info.links.size()));
  j.field("network_visitors", static_cast<std::uint64_t>(info.visitors.size()));
  j.begin_array("drives");  // one object per drive; a map of one drive: one, unlabelled
  for (std::size_t d = 0; d < std::max<std::size_t>(1, info.drive_labels.size()); ++d) {
    j.begin_object();
    j.field("drive", static_cast<std::uint64_t>(d));
    j.field("frames", info.drive_labels.empty() ? info.frame_count : info.drive_frames[d]);
    j.field("label", info.drive_labels.empty() ? std::string() : info.drive_labels[d]);
    j.end_object();
  }
  j.end_array();
  if (summary) json_summary(j, info, *summary);
  json_self_check(j, info);
  j.begin_object("provenance");
  for (const auto& [key, value] : info.provenance) j.field(key, value);
  j.end_object();
  j.begin_array("skipped_sections");
  for (const std::string& s : info.skipped_sections) j.element(s);
  j.end_array();
  j.end_object();
  return j.str();
}

}  // namespace

int info_main(int argc, char** argv) {
  std::string path;
  bool as_json = false, header_only = false;
  app::Options opts("umbra-map info", "[--json] [--header-only] MAP",
                    "Prints what a map holds: format, origin, mounting, frames, points, time span, path\n"
                    "length, extent (metres and WGS84), the largest pose uncertainty and the provenance\n"
                    "(how the map was made) and the map's self-check (ok or suspect, and why). Reads and validates the whole map unless --header-only.");
  opts.flag("json", "print one JSON object instead of text", &as_json);
  opts.flag("header-only", "read only the header sections (fast; points are not read or checked)", &header_only);
  opts.positional("MAP", "the map file", &path);
  if (!opts.parse(argc, argv)) return 0;

  io::MapInfo info;
  MapSummary summary;
  if (header_only) info = io::read_map_info(path);
  else summary = summarize(io::read_map(path, &info));
  if (as_json) {
    std::cout << json(path, info, header_only ? nullptr : &summary);
    return 0;
  }
  print_header(std::cout, path, info);
  if (!header_only) print_summary(std::cout, info, summary);
  print_self_check(std::cout, info);
  for (const std::string& s : info.skipped_sections) std::cout << "skipped        section '" << s << "' (unknown)\n";
  print_provenance(std::cout, info);
  return 0;
}

int validate_main(int argc, char** argv) {
  std::string path;
  bool quiet = false;
  app::Options opts("umbra-map validate", "[--quiet] MAP",
                    "Reads the whole map and checks everything: format and version, every checksum,\n"
                    "sizes, and the plausibility of its contents (maps/README.md, \"Validity\").\n"
                    "Exit 0 and one line on stdout when valid; exit 2 and the reason on stderr when not.");
  opts.flag("quiet", "print nothing when the map is valid", &quiet);
  opts.positional("MAP", "the map file", &path);
  if (!opts.parse(argc, argv)) return 0;
  io::MapInfo info;
  const Map map = io::read_map(path, &info);
  if (!quiet)
    std::cout << path << ": valid umbra map (version " << info.format_version << ", " << map.frames.size()
              << " frames, " << info.point_count << " points, " << info.file_bytes << " bytes)\n";
  return 0;
}

}  // namespace umbra::map_tool
