#include "mapper/map_update.hpp"

#include <algorithm>

#include "core/angles.hpp"

namespace umbra::mapper {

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
  for (const MapFrame& f : old.frames) ++set->frames_per_drive[f.drive];
  set->frames.reserve(old.frames.size());
  for (const MapFrame& f : old.frames) {
    const int frame = static_cast<int>(set->frames.size());
    const double scale = config.spread_over_drive ? static_cast<double>(set->frames_per_drive[f.drive]) : 1.0;
    set->frames.push_back({f.timestamp_s, f.pose, f.scan, static_cast<int>(f.drive)});
    set->priors.push_back({frame, f.pose,
                           mapping::prior_covariance(scale * f.covariance, config.min_prior_sigma_m,
                                                     deg_to_rad(config.min_prior_sigma_deg))});
  }
  set->loaded_drives = drives;
}

}  // namespace umbra::mapper
