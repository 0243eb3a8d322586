#include "registration/kdtree2d.hpp"

#include <algorithm>
#include <numeric>

namespace umbra::registration {
namespace {
// 16 points per leaf: 4 % less CPU per localizer scan than 8 (belgioioso, one core).
constexpr std::uint32_t kLeafSize = 16;
}

KdTree2D::KdTree2D(const std::vector<Eigen::Vector2d>& points) { build(points); }

void KdTree2D::build(const std::vector<Eigen::Vector2d>& points) {
  nodes_.clear();
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  coords_ = points;
  if (points.empty()) return;
  nodes_.reserve(2 * points.size() / kLeafSize + 2);
  build_node(0, static_cast<std::uint32_t>(points.size()), 0);
  std::vector<Eigen::Vector2d> sorted(points.size());
  for (std::size_t k = 0; k < order_.size(); ++k) sorted[k] = points[static_cast<std::size_t>(order_[k])];
  coords_.swap(sorted);
}

std::int32_t KdTree2D::build_node(std::uint32_t begin, std::uint32_t end, int depth) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_[static_cast<std::size_t>(id)].begin = begin;
  nodes_[static_cast<std::size_t>(id)].end = end;
  if (end - begin <= kLeafSize) return id;
  // Split on the wider extent.
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (std::uint32_t k = begin; k < end; ++k)
    for (int a = 0; a < 2; ++a) {
      const double v = coords_[static_cast<std::size_t>(order_[k])][a];
      lo[a] = std::min(lo[a], v), hi[a] = std::max(hi[a], v);
    }
  const int axis = (hi[0] - lo[0]) >= (hi[1] - lo[1]) ? 0 : 1;
  (void)depth;
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
    return coords_[static_cast<std::size_t>(a)][axis] < coords_[static_cast<std::size_t>(b)][axis];
  });
  const double split = coords_[static_cast<std::size_t>(order_[mid])][axis];
  const std::int32_t left = build_node(begin, mid, depth + 1);
  const std::int32_t right = build_node(mid, end, depth + 1);
  Node& n = nodes_[static_cast<std::size_t>(id)];
  n.axis = static_cast<std::uint8_t>(axis), n.split = split, n.left = left, n.right = right;
  return id;
}

void KdTree2D::search_nearest(std::int32_t id, const Eigen::Vector2d& q, double* best2, int* best) const {
  const Node& n = nodes_[static_cast<std::size_t>(id)];
  if (n.left < 0) {
    for (std::uint32_t k = n.begin; k < n.end; ++k) {
      const double d2 = (coords_[k] - q).squaredNorm();
      if (d2 < *best2) *best2 = d2, *best = static_cast<int>(k);
    }
    return;
  }
  const double diff = q[n.axis] - n.split;
  const std::int32_t near = diff < 0 ? n.left : n.right;
  const std::int32_t far = diff < 0 ? n.right : n.left;
  search_nearest(near, q, best2, best);
  if (diff * diff < *best2) search_nearest(far, q, best2, best);
}

int KdTree2D::nearest(const Eigen::Vector2d& q, double max_distance_m, double* distance2) const {
  if (nodes_.empty()) return -1;
  double best2 = max_distance_m * max_distance_m;
  int best = -1;
  search_nearest(0, q, &best2, &best);
  if (best < 0) return -1;
  if (distance2) *distance2 = best2;
  return order_[static_cast<std::size_t>(best)];
}

void KdTree2D::search_radius(std::int32_t id, const Eigen::Vector2d& q, double r2, std::vector<int>* out) const {
  const Node& n = nodes_[static_cast<std::size_t>(id)];
  if (n.left < 0) {
    for (std::uint32_t k = n.begin; k < n.end; ++k)
      if ((coords_[k] - q).squaredNorm() <= r2) out->push_back(order_[k]);
    return;
  }
  const double diff = q[n.axis] - n.split;
  const std::int32_t near = diff < 0 ? n.left : n.right;
  const std::int32_t far = diff < 0 ? n.right : n.left;
  search_radius(near, q, r2, out);
  if (diff * diff <= r2) search_radius(far, q, r2, out);
}

void KdTree2D::radius(const Eigen::Vector2d& q, double radius_m, std::vector<int>* out) const {
  if (nodes_.empty()) return;
  search_radius(0, q, radius_m * radius_m, out);
}

}  // namespace umbra::registration
