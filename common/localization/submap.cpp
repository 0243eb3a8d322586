#include "localization/submap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace umbra::localization {
namespace {

// A cell index as an integer; bounded first so that no value (a map's coordinates are
// checked on load, an in-memory one need not be) overflows the conversion, NaN to 0.
std::int64_t cell_index(double v, double cell_m) {
  const double c = std::floor(v / cell_m);
  return std::isfinite(c) ? static_cast<std::int64_t>(std::clamp(c, -1e15, 1e15)) : 0;
}

std::uint64_t cell_key(const Eigen::Vector2d& p, double cell_m) {
  const std::int64_t ix = cell_index(p.x(), cell_m);
  const std::int64_t iy = cell_index(p.y(), cell_m);
  // Two's-complement wrap of each index into 32 bits (no shift of a negative value).
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(iy));
}

}  // namespace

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
