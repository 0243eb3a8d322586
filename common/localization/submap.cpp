#include "localization/submap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "core/grid_cell.hpp"

namespace umbra::localization {

ScanPoints submap_scan(const Map& map, std::size_t index, const SubmapConfig& c) {
  const MapFrame& frame = map.frames[index];
  ScanPoints out = frame.scan;
  if (c.neighbours <= 0 || !(c.cell_m > 0.0)) return out;
  std::unordered_set<std::uint64_t> filled;
  for (const Eigen::Vector2d& p : out.points) filled.insert(cell_key(p, c.cell_m));
  const auto n = static_cast<std::ptrdiff_t>(map.frames.size());
  const auto i = static_cast<std::ptrdiff_t>(index);
  for (std::ptrdiff_t step = 1; step <= c.neighbours; ++step) {
    for (const std::ptrdiff_t j : {i - step, i + step}) {
      if (j < 0 || j >= n) continue;
      const MapFrame& other = map.frames[static_cast<std::size_t>(j)];
      if (other.drive != frame.drive) continue;
      if (!(translation_distance(frame.pose, other.pose) <= c.max_distance_m)) continue;
      const Pose2 to_frame = frame.pose.between(other.pose);
      const Eigen::Matrix2d R = to_frame.rotation();
      for (std::size_t k = 0; k < other.scan.size(); ++k) {
        const Eigen::Vector2d p = to_frame.transform(other.scan.points[k]);
        if (!filled.insert(cell_key(p, c.cell_m)).second) continue;
        out.points.push_back(p);
        out.normals.push_back(R * other.scan.normals[k]);
      }
    }
  }
  return out;
}

}  // namespace umbra::localization
