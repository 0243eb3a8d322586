#pragma once
// A preprocessed scan: points in the robot frame with unit normals (Yang et al. 2011,
// section 3.2). Produced by scan/, stored in map frames, consumed by registration/.
#include <Eigen/Core>
#include <vector>

namespace umbra {

struct ScanPoints {
  std::vector<Eigen::Vector2d> points;   ///< robot frame, m
  std::vector<Eigen::Vector2d> normals;  ///< unit, same order as points
  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

}  // namespace umbra
