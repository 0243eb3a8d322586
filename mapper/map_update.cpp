#include "mapper/map_update.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <vector>

#include "core/angles.hpp"
#include "mapping/drives.hpp"

namespace umbra::mapper {
namespace {

/// tr of the inverse of the position block (1 / var x + 1 / var y for a diagonal one), with
/// the floor: how firmly the frame was held.
double position_information(const Eigen::Matrix3d& covariance, const UpdateConfig& config) {
  const double floor = config.min_prior_sigma_m * config.min_prior_sigma_m;
  Eigen::Matrix2d c = 0.5 * (covariance.topLeftCorner<2, 2>() + covariance.topLeftCorner<2, 2>().transpose());
  c += floor * Eigen::Matrix2d::Identity();
  return c.llt().solve(Eigen::Matrix2d::Identity()).trace();
}

Eigen::Matrix3d floored(const Eigen::Matrix3d& c, const UpdateConfig& config) {
  return mapping::prior_covariance(c, config.min_prior_sigma_m, deg_to_rad(config.min_prior_sigma_deg));
}

// The map's stored network: its frames and visitor nodes in each drive's time order, each
// held by its stored links to the earlier ones; no priors, unless the map kept no fixes
// to anchor it (then its first frame keeps its own).
void add_stored_network(DriveSet* set, const Map& old, const UpdateConfig& config) {
  const std::size_t frames = old.frames.size(), nodes = frames + old.visitors.size();
  auto drive = [&](std::size_t n) { return n < frames ? old.frames[n].drive : old.visitors[n - frames].drive; };
  auto time = [&](std::size_t n) { return n < frames ? old.frames[n].timestamp_s : old.visitors[n - frames].timestamp_s; };
  std::vector<std::size_t> order(nodes);
  for (std::size_t n = 0; n < nodes; ++n) order[n] = n;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return drive(a) != drive(b) ? drive(a) < drive(b) : time(a) < time(b);
  });
  std::vector<int> index(nodes);
  for (std::size_t i = 0; i < nodes; ++i) index[order[i]] = static_cast<int>(i);
  for (std::size_t n : order) {
    mapping::FramePrior p;
    p.frame = static_cast<int>(set->frames.size());
    p.stored = true;
    p.anchor = false;
    if (n < frames) {
      const MapFrame& f = old.frames[n];
      set->frames.push_back({f.timestamp_s, f.pose, f.scan, static_cast<int>(f.drive)});
      p.pose = f.pose;
      p.covariance = floored(f.covariance, config);
    } else {
      const MapVisitor& v = old.visitors[n - frames];
      set->frames.push_back({v.timestamp_s, v.pose, {}, static_cast<int>(v.drive)});
      p.pose = v.pose;
      p.visitor = true;
    }
    ++set->frames_per_drive[drive(n)];
    set->priors.push_back(std::move(p));
  }
  for (const MapLink& l : old.links) {
    const int a = index[l.from], b = index[l.to];
    set->priors[static_cast<std::size_t>(std::max(a, b))].links.push_back(
        {a, b, l.measurement, l.covariance, static_cast<mapping::NetworkEdge::Kind>(l.kind)});
  }
  if (old.fixes.empty()) set->priors[static_cast<std::size_t>(index[0])].anchor = true;
  // The fixes on their nodes (a visitor's when it was nearest in time): as the run that
  // made the map anchored them.
  if (old.fix_nodes.size() == old.fixes.size() && set->gps.size() == old.fixes.size())
    for (std::size_t i = 0; i < old.fixes.size(); ++i) {
      const std::size_t n = old.fix_nodes[i].node;
      const Pose2& node_pose = n < frames ? old.frames[n].pose : old.visitors[n - frames].pose;
      set->gps[i].odometry = node_pose * old.fix_nodes[i].offset;
    }
  set->stored_network = true;
}

}  // namespace

bool add_old_map(DriveSet* set, const Map& old, const std::string& path, const UpdateConfig& config) {
  std::size_t drives = std::max<std::size_t>(old.drives.size(), 1);
  for (const MapFrame& f : old.frames) drives = std::max<std::size_t>(drives, std::size_t{f.drive} + 1);
  set->mounting = old.mounting;
  if (old.georeferenced) set->origin = old.origin, set->has_origin = true;
  set->frames_per_drive.assign(drives, 0);
  set->fixes_per_drive.assign(drives, 0);
  for (std::size_t d = 0; d < drives; ++d) {
    const std::string own = d < old.drives.size() ? old.drives[d] : std::string();
    set->labels.push_back(!own.empty() ? own : drives == 1 ? path : path + " drive " + std::to_string(d));
  }
  // The fixes the old map was anchored by anchor it again (maps that kept them).
  std::vector<std::vector<mapping::GpsObservation>> fixes(drives);
  for (const MapFix& m : old.fixes) {
    const MapFrame& f = old.frames[m.frame];
    mapping::GpsObservation g;
    g.timestamp_s = m.timestamp_s;
    g.position_m = m.position_m;
    g.covariance = m.covariance;
    g.odometry = f.pose * m.offset;  // the loaded drive's odometry frame is the map frame
    g.drive = static_cast<int>(f.drive);
    set->gps.push_back(g);
    fixes[f.drive].push_back(g);
    ++set->fixes_per_drive[f.drive];
  }
  set->loaded_drives = drives;
  if (!old.links.empty()) return add_stored_network(set, old, config), true;
  // Per drive, the sum of the frames' position information (the share's denominator)
  // and the anchors its priors are worth: prior_anchors per GPS window it kept, at least
  // prior_anchors.
  std::vector<double> information(drives, 0.0), anchors(drives, config.prior_anchors);
  for (const MapFrame& f : old.frames) {
    ++set->frames_per_drive[f.drive];
    information[f.drive] += position_information(f.covariance, config);
  }
  for (std::size_t d = 0; d < drives; ++d) {
    std::sort(fixes[d].begin(), fixes[d].end(), [](const auto& a, const auto& b) { return a.timestamp_s < b.timestamp_s; });
    const std::size_t windows = mapping::split_windows(fixes[d], config.window_gap_s).size();
    anchors[d] *= static_cast<double>(std::max<std::size_t>(windows, 1));
  }
  set->frames.reserve(old.frames.size());
  for (const MapFrame& f : old.frames) {
    const int frame = static_cast<int>(set->frames.size());
    double scale = 1.0;
    if (config.prior_anchors > 0.0)
      scale = information[f.drive] / (anchors[f.drive] * position_information(f.covariance, config));
    set->frames.push_back({f.timestamp_s, f.pose, f.scan, static_cast<int>(f.drive)});
    set->priors.push_back({frame, f.pose, floored(std::max(scale, 1.0) * f.covariance, config)});
  }
  return false;
}

}  // namespace umbra::mapper
