#include "sim/raycast.hpp"

#include <cmath>

namespace umbra::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinRange = 1e-9;  // a ray does not hit the surface it starts on

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Aabb> boxes_of(const std::vector<Segment>& segments, const std::vector<Circle>& circles) {
  std::vector<Aabb> boxes;
  boxes.reserve(segments.size() + circles.size());
  for (const auto& s : segments) boxes.push_back({s.a.cwiseMin(s.b), s.a.cwiseMax(s.b)});
  for (const auto& c : circles) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(c.radius_m);
    boxes.push_back({c.center - r, c.center + r});
  }
  return boxes;
}

}  // namespace

double ray_segment_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double denom = cross(dir, e);
  if (denom == 0.0) return kInf;  // parallel (a grazing, collinear ray sees no surface)
  const Eigen::Vector2d w = s.a - origin;
  const double t = cross(w, e) / denom;
  const double u = cross(w, dir) / denom;
  if (t < kMinRange || u < 0.0 || u > 1.0) return kInf;
  return t;
}

double ray_circle_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Circle& c) {
  const Eigen::Vector2d m = origin - c.center;
  const double b = m.dot(dir);
  const double cc = m.squaredNorm() - c.radius_m * c.radius_m;
  const double disc = b * b - cc;
  if (disc < 0.0) return kInf;
  const double root = std::sqrt(disc);
  const double t_near = -b - root;
  if (t_near >= kMinRange) return t_near;
  const double t_far = -b + root;
  return t_far >= kMinRange ? t_far : kInf;
}

Raycaster::Raycaster(std::vector<Segment> segments, std::vector<Circle> circles, GridConfig grid)
    : segments_(std::move(segments)), circles_(std::move(circles)), grid_(boxes_of(segments_, circles_), grid) {}

Raycaster::Raycaster(const World& world, GridConfig grid) : Raycaster(world_segments(world), world.circles, grid) {}

double Raycaster::distance_to(std::uint32_t item, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir) const {
  if (item < segments_.size()) return ray_segment_distance(origin, dir, segments_[item]);
  return ray_circle_distance(origin, dir, circles_[item - segments_.size()]);
}

RayHit Raycaster::cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m) const {
  double best = kInf;
  std::uint32_t best_item = 0;
  grid_.traverse(origin, dir, max_range_m, [&](const std::uint32_t* items, std::size_t n, double, double t_exit) {
    for (std::size_t k = 0; k < n; ++k) {
      const double t = distance_to(items[k], origin, dir);
      if (t < best) best = t, best_item = items[k];
    }
    // A primitive that reaches into later cells may be hit there first; a hit inside
    // this cell is the nearest because every earlier cell has been tested.
    return best <= t_exit;
  });
  RayHit hit;
  if (best > max_range_m) return hit;
  hit.hit = true;
  hit.range_m = best;
  if (best_item < segments_.size()) {
    hit.surface = RayHit::Surface::kSegment;
    hit.index = best_item;
  } else {
    hit.surface = RayHit::Surface::kCircle;
    hit.index = best_item - segments_.size();
  }
  return hit;
}

RayHit cast_brute_force(const std::vector<Segment>& segments, const std::vector<Circle>& circles,
                        const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m) {
  RayHit hit;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const double t = ray_segment_distance(origin, dir, segments[i]);
    if (t <= max_range_m && t < hit.range_m) hit = {true, t, RayHit::Surface::kSegment, i};
  }
  for (std::size_t i = 0; i < circles.size(); ++i) {
    const double t = ray_circle_distance(origin, dir, circles[i]);
    if (t <= max_range_m && t < hit.range_m) hit = {true, t, RayHit::Surface::kCircle, i};
  }
  return hit;
}

}  // namespace umbra::sim
