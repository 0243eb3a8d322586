#include "localization/map_cloud.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_set>

#include "core/grid_cell.hpp"

namespace umbra::localization {

MapCloud::MapCloud(const Map& map, double cell_m) {
  const double cell = std::max(1e-3, cell_m);
  std::unordered_set<std::uint64_t> seen;
  for (const MapFrame& f : map.frames)
    for (const auto& p : f.scan.points) {
      const Eigen::Vector2d q = f.pose.transform(p);
      if (seen.insert(cell_key(q, cell)).second) points_.push_back(q);
    }
  points_.shrink_to_fit();
  tree_.build(points_);
}

ScanPoints MapCloud::within(const Eigen::Vector2d& centre, double radius_m) const {
  ScanPoints out;
  std::vector<int> hits;
  tree_.radius(centre, radius_m, &hits);
  out.points.reserve(hits.size());
  for (int i : hits) out.points.push_back(points_[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace umbra::localization
