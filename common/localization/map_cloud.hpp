#pragma once
// All map frames' points in the map frame, thinned to one point per grid cell, with a
// search tree: the reference of the recovery search, which must look for the vehicle
// over a window wider than one frame's scan covers (and also from a prediction that
// lies outside the mapped area).
#include <Eigen/Core>
#include <vector>

#include "core/map.hpp"
#include "core/scan_points.hpp"
#include "registration/kdtree2d.hpp"

namespace umbra::localization {

class MapCloud {
 public:
  MapCloud() = default;
  /// One point per `cell_m` square cell (the first seen), map frame.
  MapCloud(const Map& map, double cell_m);
  std::size_t size() const { return points_.size(); }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  /// The points within radius_m of `centre` (points only, no normals).
  ScanPoints within(const Eigen::Vector2d& centre, double radius_m) const;

 private:
  std::vector<Eigen::Vector2d> points_;
  registration::KdTree2D tree_;
};

}  // namespace umbra::localization
