#pragma once
// A static 2D kd-tree for ICP's nearest-neighbour correspondences. PCL's KdTreeFLANN
// answers a 2D nearest-neighbour query on a 300-point scan in about 2.6 us here (its
// exact octree search in 1.8 us); ICP issues thousands per match and must stay under
// a millisecond, so this lean tree (built once per reference scan, no allocation per
// query) replaces it on the hot path. Tested against brute force.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace umbra::registration {

class KdTree2D {
 public:
  KdTree2D() = default;
  explicit KdTree2D(const std::vector<Eigen::Vector2d>& points);
  void build(const std::vector<Eigen::Vector2d>& points);

  /// Index of the nearest point within max_distance_m of q, or -1. *distance2 gets the squared distance.
  int nearest(const Eigen::Vector2d& q, double max_distance_m, double* distance2 = nullptr) const;
  /// Indices of all points within radius_m of q (unordered), appended to *out.
  void radius(const Eigen::Vector2d& q, double radius_m, std::vector<int>* out) const;

  std::size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }

 private:
  struct Node {
    double split = 0.0;
    std::uint32_t begin = 0, end = 0;  ///< range into order_/coords_
    std::int32_t left = -1, right = -1;
    std::uint8_t axis = 0;
  };
  std::int32_t build_node(std::uint32_t begin, std::uint32_t end, int depth);
  void search_nearest(std::int32_t node, const Eigen::Vector2d& q, double* best2, int* best) const;
  void search_radius(std::int32_t node, const Eigen::Vector2d& q, double r2, std::vector<int>* out) const;

  std::vector<Node> nodes_;
  std::vector<int> order_;               ///< original indices in tree order
  std::vector<Eigen::Vector2d> coords_;  ///< points in tree order
};

}  // namespace umbra::registration
