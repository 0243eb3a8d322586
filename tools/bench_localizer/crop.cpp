// crop: removes every map point within a radius of a point (map frame or WGS84), and
// the frames left with too few points, so a drive can start in an unmapped stretch.
#include <cstdio>

#include "app/options.hpp"
#include "commands.hpp"
#include "geo/local_frame.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"

namespace umbra::bench_localizer {

namespace {

// The K-th pose of a ground truth (metres east/north of its origin file) in the map's frame.
Eigen::Vector2d truth_in_map(const std::string& gt_path, const std::string& origin, const std::string& index,
                             const Map& map) {
  const geo::LocalFrame truth(io::read_origin(origin));
  const GeodeticPoint g = truth.to_geodetic(truth_pose(gt_path, index).translation());
  return geo::LocalFrame(map.origin).to_enu({g.latitude_deg, g.longitude_deg, map.origin.altitude_m}).head<2>();
}

}  // namespace

int crop_main(int argc, char** argv) {
  std::string in, out, centre, truth, origin, index = "0", radius = "10", min_points = "30";
  app::Options o("bench_localizer crop", "--map IN --out OUT (--centre X,Y | --truth GT.tum --origin FILE [--index K]) [--radius M]",
                 "Writes IN without the points within --radius of --centre (map frame, m), or of the K-th\n"
                 "ground-truth pose (a georeferenced map), and without the frames that keep fewer than\n"
                 "--min-points points.");
  o.value("map", "IN", "map to crop", &in, true);
  o.value("out", "OUT", "map to write", &out, true);
  o.value("centre", "X,Y", "centre of the hole, map frame (m east, m north)", &centre);
  o.value("truth", "GT.tum", "... or a ground truth whose K-th pose is the centre", &truth);
  o.value("origin", "FILE", "the ground truth's origin file", &origin);
  o.value("index", "K", "which ground-truth pose (default 0)", &index);
  o.value("radius", "M", "radius of the hole (default 10)", &radius);
  o.value("min-points", "N", "frames keeping fewer points are dropped (default 30)", &min_points);
  if (!o.parse(argc, argv)) return 0;
  if (centre.empty() == truth.empty()) throw app::UsageError("crop: give --centre or --truth (one of them)");
  if (!truth.empty() && origin.empty()) throw app::UsageError("crop: --truth needs --origin");
  const double r = app::parse_number("radius", radius);
  const int keep_min = app::parse_int("min-points", min_points);
  Map map = io::read_map(in);
  Eigen::Vector2d hole;
  if (truth.empty()) {
    const std::vector<double> c = app::parse_number_list("centre", centre, 2);
    hole = Eigen::Vector2d(c[0], c[1]);
  } else {
    if (!map.georeferenced) throw app::UsageError("crop: --truth needs a georeferenced map (" + in + " is not)");
    hole = truth_in_map(truth, origin, index, map);
    char text[64];
    std::snprintf(text, sizeof text, "%.3f,%.3f", hole.x(), hole.y());
    centre = text;
  }
  std::vector<MapFrame> kept;
  std::size_t points_before = 0, points_after = 0;
  for (MapFrame& f : map.frames) {
    ScanPoints s;
    points_before += f.scan.size();
    for (std::size_t k = 0; k < f.scan.size(); ++k) {
      if ((f.pose.transform(f.scan.points[k]) - hole).norm() <= r) continue;
      s.points.push_back(f.scan.points[k]);
      s.normals.push_back(f.scan.normals[k]);
    }
    if (static_cast<int>(s.size()) < keep_min || (f.pose.translation() - hole).norm() <= r) continue;
    points_after += s.size();
    f.scan = std::move(s);
    kept.push_back(std::move(f));
  }
  const std::size_t before = map.frames.size();
  map.frames = std::move(kept);
  map.provenance.emplace_back("cropped", "points within " + radius + " m of " + centre + " removed");
  io::write_map(out, map);
  std::fprintf(stderr, "bench_localizer crop: %zu of %zu frames, %zu of %zu points kept\n", map.frames.size(), before,
               points_after, points_before);
  return 0;
}

}  // namespace umbra::bench_localizer
