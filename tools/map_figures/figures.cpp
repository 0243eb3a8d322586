#include "tools/map_figures/figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geo/local_frame.hpp"
#include "viz/palette.hpp"

namespace umbra::tools {
namespace {

// Ground truth at time t: exact sample within 1 ms or interpolated between neighbours.
bool truth_at(const Trajectory& truth, double t, Pose2* pose) {
  auto it = std::lower_bound(truth.begin(), truth.end(), t, [](const TimedPose& p, double x) { return p.timestamp_s < x; });
  if (it != truth.end() && std::abs(it->timestamp_s - t) < 1e-3) return *pose = it->pose, true;
  if (it != truth.begin() && it != truth.end() && std::abs((it - 1)->timestamp_s - t) < 1e-3)
    return *pose = (it - 1)->pose, true;
  if (it == truth.begin() || it == truth.end()) return false;
  const auto& a = *(it - 1);
  *pose = interpolate(a.pose, it->pose, (t - a.timestamp_s) / (it->timestamp_s - a.timestamp_s));
  return true;
}

std::vector<Eigen::Vector2d> placed_points(const Map& map, const std::vector<Pose2>& poses) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 0; k < map.frames.size() && k < poses.size(); ++k) {
    if (!std::isfinite(poses[k].x)) continue;
    for (const auto& p : map.frames[k].scan.points) out.push_back(poses[k].transform(p));
  }
  return out;
}

}  // namespace

FigurePoses figure_poses(const Map& map, const Trajectory& truth, const GeodeticPoint& truth_origin,
                         const io::PoseTable& dead_reckoning) {
  FigurePoses out;
  const geo::LocalFrame from(truth_origin), to(map.origin);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const MapFrame& f : map.frames) {
    Pose2 t;
    if (!truth_at(truth, f.timestamp_s, &t)) {
      out.truth.emplace_back(nan, nan, 0.0);
      continue;
    }
    const Eigen::Vector3d enu = to.to_enu(from.to_geodetic(Eigen::Vector2d(t.x, t.y)));
    out.truth.emplace_back(enu.x(), enu.y(), t.heading);
    ++out.with_truth;
  }
  for (const auto& row : dead_reckoning.rows) out.dead_reckoning.push_back(row.pose);
  return out;
}

viz::Figure three_maps(const Map& map, const FigurePoses& poses, const std::string& title, int width_px) {
  viz::Figure fig(width_px, title);
  std::vector<Pose2> optimised;
  for (const auto& f : map.frames) optimised.push_back(f.pose);
  struct Panel {
    const char* name;
    const std::vector<Pose2>* poses;
    viz::Rgb colour;
  };
  const Panel panels[] = {{"true map (ground-truth poses)", &poses.truth, viz::palette::kGroundTruth},
                          {"noisy map (dead reckoning)", &poses.dead_reckoning, viz::palette::kOrange},
                          {"optimised map (umbra mapper)", &optimised, viz::palette::kBlue}};
  // One shared view so the three panels compare directly.
  viz::Bounds view;
  for (const auto& p : placed_points(map, poses.truth)) view.extend(p);
  for (const auto& p : placed_points(map, optimised)) view.extend(p);
  for (const Panel& panel : panels) {
    if (panel.poses->empty()) continue;
    viz::Canvas2DOptions o;
    o.title = panel.name;
    auto& c = fig.add_canvas(o);
    c.add_points(placed_points(map, *panel.poses), {viz::palette::kMapPoints, 0.7, 0.35}, "scan points");
    std::vector<Eigen::Vector2d> path;
    for (const auto& p : *panel.poses)
      if (std::isfinite(p.x)) path.push_back(p.translation());
    c.add_polyline(path, {panel.colour, 1.5, 0.9}, "frame path");
    if (view.valid()) c.set_view(view);
  }
  return fig;
}

}  // namespace umbra::tools
