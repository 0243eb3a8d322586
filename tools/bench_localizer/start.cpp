// start: a ground-truth pose of a drive moved by an offset, as --initial-pose text.
#include <cstdio>

#include "app/options.hpp"
#include "commands.hpp"
#include "geo/local_frame.hpp"
#include "io/error.hpp"
#include "io/pose_file.hpp"

namespace umbra::bench_localizer {

Pose2 truth_pose(const std::string& gt_path, const std::string& index) {
  const int k = app::parse_int("index", index);
  const Trajectory t = io::read_tum(gt_path);
  if (k < 0 || static_cast<std::size_t>(k) >= t.size())
    throw ParseError(gt_path, 0, "", "has no pose " + std::to_string(k));
  return t[static_cast<std::size_t>(k)].pose;
}

int start_main(int argc, char** argv) {
  std::string gt, origin, offset = "0,0,0", index = "0";
  app::Options o("bench_localizer start", "GT.tum ORIGIN [--offset DX,DY,DH_DEG] [--index K]",
                 "Prints LAT,LON,HEADING_DEG (heading counter-clockwise from east) of the K-th ground-truth\n"
                 "pose moved by DX east, DY north (m) and turned by DH_DEG: a start for localizer\n"
                 "--initial-pose that is off by a known amount, in any georeferenced map.");
  o.positional("GT.tum", "ground truth, metres east/north of ORIGIN", &gt);
  o.positional("ORIGIN", "origin file 'latitude longitude altitude'", &origin);
  o.value("offset", "DX,DY,DH_DEG", "offset added to the pose (default 0,0,0)", &offset);
  o.value("index", "K", "which ground-truth pose (default 0, the first)", &index);
  if (!o.parse(argc, argv)) return 0;
  const std::vector<double> d = app::parse_number_list("offset", offset, 3);
  const Pose2 p = truth_pose(gt, index);
  const geo::LocalFrame frame(io::read_origin(origin));
  const GeodeticPoint g = frame.to_geodetic(Eigen::Vector2d(p.x + d[0], p.y + d[1]));
  std::printf("%.9f,%.9f,%.6f\n", g.latitude_deg, g.longitude_deg, rad_to_deg(wrap_angle(p.heading + deg_to_rad(d[2]))));
  return 0;
}

}  // namespace umbra::bench_localizer
