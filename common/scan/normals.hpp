#pragma once
// Yang et al. 2011, section 3.2: each point's normal direction from a line fitted to
// its neighbourhood (ref. 13 of the paper), and the fit error used to drop points whose
// normal is poorly defined (high curvature, noisy regions).
#include <Eigen/Core>
#include <vector>

#include "scan/clustering.hpp"

namespace umbra::scan {

struct NormalConfig {
  int half_window = 3;                    ///< neighbours considered on each side, in beam order
  double max_neighbour_distance_m = 1.0;  ///< neighbours farther than this from the point are ignored
  int min_neighbours = 2;                 ///< besides the point itself
  double max_fit_error_m = 0.075;         ///< RMS distance to the fitted line; larger: point dropped
};

struct PointNormal {
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  ///< unit, facing the sensor
  double fit_error_m = 0.0;                          ///< RMS point-to-line distance of the fit
  bool valid = false;                                ///< enough neighbours and a defined direction
};

/// Line fit (principal axis) of a small point set: normal = eigenvector of the smallest
/// eigenvalue of the scatter matrix; fit error = sqrt(smallest eigenvalue / n).
PointNormal fit_line_normal(const std::vector<Eigen::Vector2d>& points);

/// Normals for every point of every cluster (points outside clusters stay invalid),
/// oriented towards the sensor.
std::vector<PointNormal> estimate_normals(const ProjectedScan& scan, const std::vector<Cluster>& clusters,
                                          const NormalConfig& config);

}  // namespace umbra::scan
