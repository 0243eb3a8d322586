// umbra-map export-poses: the frame poses as the shared pose CSV or as TUM.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "app/options.hpp"
#include "commands.hpp"
#include "frame_selection.hpp"
#include "geo/local_frame.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"

namespace umbra::map_tool {
namespace {

std::string general(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

double sigma(const Eigen::Matrix3d& c, int i) { return std::sqrt(std::max(0.0, c(i, i))); }

io::PoseTable pose_table(const Map& map, const std::vector<const MapFrame*>& frames) {
  io::PoseTable table;
  table.extra_columns = {"frame_id", "points", "sigma_x", "sigma_y", "sigma_heading"};
  std::optional<geo::LocalFrame> local;
  if (map.georeferenced) local.emplace(map.origin);
  for (const MapFrame* f : frames) {
    io::PoseRow row;
    row.timestamp_s = f->timestamp_s;
    row.pose = f->pose;
    if (local) {
      const GeodeticPoint g = local->to_geodetic(f->pose.translation());
      row.latitude_deg = g.latitude_deg;
      row.longitude_deg = g.longitude_deg;
    }
    row.extra = {std::to_string(f->id), std::to_string(f->scan.size()), general(sigma(f->covariance, 0)),
                 general(sigma(f->covariance, 1)), general(sigma(f->covariance, 2))};
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace

int export_poses_main(int argc, char** argv) {
  std::string map_path, out_path, format, frames_option;
  app::Options opts("umbra-map export-poses", "[--format csv|tum] [--frames A:B] MAP OUT",
                    "Writes one row per map frame, in file order. CSV (the shared pose file of every umbra\n"
                    "tool): timestamp,x,y,heading,latitude,longitude then frame_id,points,sigma_x,sigma_y,\n"
                    "sigma_heading (square roots of the covariance diagonal; latitude/longitude are nan for\n"
                    "a map that is not georeferenced). TUM: timestamp x y z qx qy qz qw, z = 0.");
  opts.value("format", "csv|tum", "output format (default: tum for a .tum file name, else csv)", &format);
  opts.value("frames", "A:B", kFramesHelp, &frames_option);
  opts.positional("MAP", "the map file", &map_path);
  opts.positional("OUT", "the pose file to write (\"-\" for stdout)", &out_path);
  if (!opts.parse(argc, argv)) return 0;
  if (format.empty()) format = ends_with(out_path, ".tum") ? "tum" : "csv";
  if (format != "csv" && format != "tum") throw app::UsageError("option --format: expected csv or tum, got '" + format + "'");

  const Map map = io::read_map(map_path);
  const std::vector<const MapFrame*> frames = frames_of(map, frames_option, map_path);
  if (format == "tum") {
    Trajectory trajectory;
    for (const MapFrame* f : frames) trajectory.push_back({f->timestamp_s, f->pose});
    io::write_tum(out_path, trajectory);
  } else {
    io::write_pose_csv(out_path, pose_table(map, frames));
  }
  if (out_path != "-") std::cerr << "umbra-map: wrote " << frames.size() << " frame poses to " << out_path << "\n";
  return 0;
}

}  // namespace umbra::map_tool
