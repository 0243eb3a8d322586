#include "mapping/place_grid.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <utility>

#include "core/angles.hpp"

namespace umbra::mapping {
namespace {

// In unsigned arithmetic: shifting a negative cell index is undefined behaviour.
std::int64_t pack(std::int64_t cx, std::int64_t cy) {
  const std::uint64_t key = (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffULL);
  return static_cast<std::int64_t>(key);
}

}  // namespace

std::int64_t PlaceGrid::key(double x, double y) const {
  return pack(static_cast<std::int64_t>(std::floor(x / cell_m_)), static_cast<std::int64_t>(std::floor(y / cell_m_)));
}

void PlaceGrid::add(int frame, const Pose2& pose) {
  cells_[key(pose.x, pose.y)].push_back(frame);
  ++size_;
}

void PlaceGrid::rebuild(const std::vector<int>& frames, const std::vector<Pose2>& poses) {
  cells_.clear();
  size_ = 0;
  for (int f : frames) add(f, poses[static_cast<std::size_t>(f)]);
}

std::vector<int> PlaceGrid::near(const Pose2& pose, double radius_m, double max_heading_rad,
                                 const std::vector<Pose2>& poses, std::size_t max, int last_frame) const {
  std::vector<std::pair<double, int>> found;
  const auto reach = static_cast<std::int64_t>(std::ceil(radius_m / cell_m_));
  const auto cx = static_cast<std::int64_t>(std::floor(pose.x / cell_m_));
  const auto cy = static_cast<std::int64_t>(std::floor(pose.y / cell_m_));
  const double r2 = radius_m * radius_m;
  for (std::int64_t dx = -reach; dx <= reach; ++dx)
    for (std::int64_t dy = -reach; dy <= reach; ++dy) {
      const auto it = cells_.find(pack(cx + dx, cy + dy));
      if (it == cells_.end()) continue;
      for (int f : it->second) {
        if (last_frame >= 0 && f > last_frame) continue;
        const Pose2& p = poses[static_cast<std::size_t>(f)];
        const double d2 = (p.translation() - pose.translation()).squaredNorm();
        if (d2 > r2 || std::abs(angle_diff(p.heading, pose.heading)) > max_heading_rad) continue;
        found.emplace_back(d2, f);
      }
    }
  std::sort(found.begin(), found.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < found.size() && out.size() < max; ++i) out.push_back(found[i].second);
  return out;
}

int PlaceGrid::nearest(const Pose2& pose, double radius_m, double max_heading_rad, const std::vector<Pose2>& poses,
                       int last_frame) const {
  const std::vector<int> n = near(pose, radius_m, max_heading_rad, poses, 1, last_frame);
  return n.empty() ? -1 : n.front();
}

}  // namespace umbra::mapping
