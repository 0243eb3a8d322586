#include "localization/map_cloud.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace umbra::localization {

MapCloud::MapCloud(const Map& map, double cell_m) {
  const double inv = 1.0 / std::max(1e-3, cell_m);
  std::unordered_set<std::uint64_t> seen;
  for (const MapFrame& f : map.frames)
    for (const auto& p : f.scan.points) {
      const Eigen::Vector2d q = f.pose.transform(p);
      const auto ix = static_cast<std::int64_t>(std::floor(q.x() * inv));
      const auto iy = static_cast<std::int64_t>(std::floor(q.y() * inv));
      const std::uint64_t key = (static_cast<std::uint64_t>(ix) << 32) ^ (static_cast<std::uint64_t>(iy) & 0xffffffffu);
      if (seen.insert(key).second) points_.push_back(q);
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
