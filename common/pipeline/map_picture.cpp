#include "pipeline/map_picture.hpp"

#include "viz/palette.hpp"

namespace umbra::pipeline {

std::vector<Eigen::Vector2d> map_points(const Map& map, std::size_t stride) {
  std::vector<Eigen::Vector2d> out;
  std::size_t k = 0;
  for (const MapFrame& f : map.frames)
    for (const auto& p : f.scan.points)
      if (k++ % stride == 0) out.push_back(f.pose.transform(p));
  return out;
}

viz::Figure map_figure(const Map& map, const MapPictureOptions& options) {
  viz::Figure fig(options.width_px, options.title);
  viz::Canvas2DOptions co;
  if (!map.georeferenced) co.x_label = "x (odometry frame) [m]", co.y_label = "y [m]";
  auto& canvas = fig.add_canvas(co);
  canvas.add_points(map_points(map), {viz::palette::kMapPoints, 0.8, 0.35}, "scan points");
  if (!options.dead_reckoning.empty()) {
    std::vector<Eigen::Vector2d> dr;
    for (const auto& p : options.dead_reckoning) dr.push_back(p.translation());
    canvas.add_polyline(dr, {viz::palette::kOrange, 1.5, 0.8}, "dead reckoning");
  }
  for (std::size_t k = 0; k < options.loop_edges.size(); ++k) {
    const auto [a, b] = options.loop_edges[k];
    if (a < 0 || b < 0 || static_cast<std::size_t>(std::max(a, b)) >= map.frames.size()) continue;
    canvas.add_polyline({map.frames[static_cast<std::size_t>(a)].pose.translation(),
                         map.frames[static_cast<std::size_t>(b)].pose.translation()},
                        {viz::palette::kRed, 1.0, 0.6}, k == 0 ? "loop constraints" : "");
  }
  std::vector<Eigen::Vector2d> path;
  for (const MapFrame& f : map.frames) path.push_back(f.pose.translation());
  canvas.add_polyline(path, {viz::palette::kBlue, 2.0, 1.0}, "map frames");
  viz::MarkerStyle gps;
  gps.shape = viz::MarkerShape::kDiamond, gps.size_px = 7, gps.fill = viz::palette::kGreen;
  for (std::size_t k = 0; k < options.gps_fixes.size(); ++k)
    canvas.add_marker(options.gps_fixes[k], gps, k == 0 ? "GPS fixes used" : "");
  if (!options.footer.empty()) fig.set_footer(options.footer);
  return fig;
}

}  // namespace umbra::pipeline
