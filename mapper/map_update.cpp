#include "mapper/map_update.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <vector>

#include "core/angles.hpp"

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

}  // namespace

void add_old_map(DriveSet* set, const Map& old, const std::string& path, const UpdateConfig& config) {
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
    set->priors.push_back({frame, f.pose,
                           mapping::prior_covariance(std::max(scale, 1.0) * f.covariance, config.min_prior_sigma_m,
                                                     deg_to_rad(config.min_prior_sigma_deg))});
  }
  set->loaded_drives = drives;
}

}  // namespace umbra::mapper
