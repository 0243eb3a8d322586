// scan_cost: the stored network adjusted from the map's poses and from the truth's
// (network_start.hpp).
#include "network_start.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "eval/association.hpp"
#include "geo/local_frame.hpp"
#include "optimization/pose_graph.hpp"

namespace umbra::tools {
namespace {

constexpr std::uint32_t kOdometryLink = 1;  // MapLink::kind

double rmse(const std::vector<Pose2>& poses, const std::vector<std::optional<Pose2>>& truth) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < truth.size(); ++k)
    if (truth[k]) sum += (poses[k].translation() - truth[k]->translation()).squaredNorm(), ++n;
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

}  // namespace

NetworkStartReport adjust_from_map_and_truth(const Map& map, const Trajectory& truth, const GeodeticPoint& truth_origin,
                                             const optimization::ScanAdjustmentConfig& config, double odometry_weight) {
  NetworkStartReport r;
  if (!map.georeferenced) return r.message = "the map is not georeferenced", r;
  if (map.links.empty() || map.fixes.size() != map.fix_nodes.size() || map.fixes.empty())
    return r.message = "the map holds no network with fixes (build it with mapper --keep-fixes)", r;
  const std::size_t frames = map.frames.size(), nodes = frames + map.visitors.size();
  // The truth in the map's east/north frame (the two origins' tangent planes differ by
  // far less than the truth's own heading error: headings are kept).
  const geo::LocalFrame from(truth_origin), to(map.origin);
  Trajectory frame_poses;
  for (const auto& f : map.frames) frame_poses.push_back({f.timestamp_s, f.pose});
  eval::AssociationConfig any_gap;  // the truth between its poses however far apart
  any_gap.max_gap_s = std::numeric_limits<double>::infinity();
  std::vector<std::optional<Pose2>> true_pose(frames);
  for (const auto& pair : eval::associate(truth, frame_poses, any_gap).pairs) {
    const Eigen::Vector3d en = to.to_enu(from.to_geodetic(pair.reference.translation()));
    true_pose[pair.estimate_index] = Pose2(en.x(), en.y(), pair.reference.heading);
    ++r.frames_with_truth;
  }
  if (r.frames_with_truth < 2) return r.message = "fewer than 2 map frames inside the ground truth", r;
  std::vector<const ScanPoints*> scans(nodes, nullptr);
  std::vector<Pose2> map_poses(nodes);
  for (std::size_t k = 0; k < frames; ++k) scans[k] = &map.frames[k].scan, map_poses[k] = map.frames[k].pose;
  for (std::size_t v = 0; v < map.visitors.size(); ++v) map_poses[frames + v] = map.visitors[v].pose;
  const auto adjust = [&](bool from_truth) {
    optimization::PoseGraph g;
    for (std::size_t k = 0; k < nodes; ++k) g.add_node(from_truth && k < frames && true_pose[k] ? *true_pose[k] : map_poses[k]);
    for (const auto& l : map.links)
      if (l.kind == kOdometryLink && l.from < nodes && l.to < nodes)
        g.add_relative(static_cast<int>(l.from), static_cast<int>(l.to), l.measurement, l.covariance / odometry_weight);
    for (std::size_t f = 0; f < map.fixes.size(); ++f)
      if (map.fix_nodes[f].node < nodes)
        g.add_position(static_cast<int>(map.fix_nodes[f].node), map.fix_nodes[f].offset.translation(),
                       map.fixes[f].position_m, map.fixes[f].covariance);
    return optimization::adjust_scans(g, scans, std::vector<bool>(nodes, false), config);
  };
  r.from_map = adjust(false);
  r.from_truth = adjust(true);
  if (!r.from_map.ok || !r.from_truth.ok)
    return r.message = "adjustment failed: " + (r.from_map.ok ? r.from_truth.message : r.from_map.message), r;
  map_poses.resize(frames);
  r.from_map.poses.resize(frames);
  r.from_truth.poses.resize(frames);
  r.map_rmse_m = rmse(map_poses, true_pose);
  r.from_map_rmse_m = rmse(r.from_map.poses, true_pose);
  r.from_truth_rmse_m = rmse(r.from_truth.poses, true_pose);
  r.ok = true;
  return r;
}

}  // namespace umbra::tools
