// crop: removes every map point within a radius of a point (map frame or WGS84), and
// the frames left with too few points, so a drive can start in an unmapped stretch.
#include <cstdio>

#include "app/options.hpp"
#include "commands.hpp"
#include "io/map_file.hpp"

namespace umbra::bench_localizer {

int crop_main(int argc, char** argv) {
  std::string in, out, centre, radius = "10", min_points = "30";
  app::Options o("bench_localizer crop", "--map IN --out OUT --centre X,Y [--radius M]",
                 "Writes IN without the points within --radius of --centre (map frame, m) and without the\n"
                 "frames that keep fewer than --min-points points.");
  o.value("map", "IN", "map to crop", &in, true);
  o.value("out", "OUT", "map to write", &out, true);
  o.value("centre", "X,Y", "centre of the hole, map frame (m east, m north)", &centre, true);
  o.value("radius", "M", "radius of the hole (default 10)", &radius);
  o.value("min-points", "N", "frames keeping fewer points are dropped (default 30)", &min_points);
  if (!o.parse(argc, argv)) return 0;
  const std::vector<double> c = app::parse_number_list("centre", centre, 2);
  const double r = app::parse_number("radius", radius);
  const int keep_min = app::parse_int("min-points", min_points);
  Map map = io::read_map(in);
  const Eigen::Vector2d hole(c[0], c[1]);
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
