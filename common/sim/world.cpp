#include "sim/world.hpp"

namespace umbra::sim {

std::vector<Segment> polygon_segments(const Polygon& polygon) {
  std::vector<Segment> out;
  const std::size_t n = polygon.points.size();
  if (n < 2) return out;
  for (std::size_t i = 0; i + 1 < n; ++i) out.push_back({polygon.points[i], polygon.points[i + 1]});
  if (polygon.closed && n > 2) out.push_back({polygon.points[n - 1], polygon.points[0]});
  return out;
}

std::vector<Segment> world_segments(const World& world) {
  std::vector<Segment> out;
  for (const auto& p : world.polygons) {
    const auto s = polygon_segments(p);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

bool point_in_polygon(const Polygon& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  const std::size_t n = polygon.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon.points[i];
    const Eigen::Vector2d& b = polygon.points[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace umbra::sim
