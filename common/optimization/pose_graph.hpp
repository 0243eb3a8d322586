#pragma once
// The constraint network of the map optimisation (Yang et al. 2011, section 3.4, Fig. 7):
// one node per map frame pose X_i with its initial estimate X^_i (dead reckoning), and
// the constraints between them (pairwise registration eq. (2), GPS eq. (3)-(4), and the
// absolute GPS anchors).
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "optimization/constraints.hpp"

namespace umbra::optimization {

struct PoseGraph {
  std::vector<Pose2> initial_poses;  ///< X^_i, map frame
  std::vector<RelativePoseConstraint> relative;
  std::vector<PosePrior> priors;
  std::vector<PositionConstraint> positions;

  int num_nodes() const { return static_cast<int>(initial_poses.size()); }
  bool has_absolute_constraints() const { return !priors.empty() || !positions.empty(); }

  /// Each add_* returns the index of the new element in its own vector.
  int add_node(const Pose2& initial);
  int add_relative(int from, int to, const Pose2& measurement, const Eigen::Matrix3d& covariance,
                   const RobustKernel& kernel = {});
  int add_prior(int node, const Pose2& measurement, const Eigen::Matrix3d& covariance, const RobustKernel& kernel = {});
  int add_position(int node, const Eigen::Vector2d& offset_in_robot_m, const Eigen::Vector2d& position_m,
                   const Eigen::Matrix2d& covariance, const RobustKernel& kernel = {});
};

/// Empty when the graph is well formed; otherwise the first problem found, naming the
/// element ("relative[3]: covariance is not symmetric positive definite"). Checks node
/// indices, self-loops, finite values, symmetric positive-definite covariances, kernels.
std::string validate(const PoseGraph& graph);

}  // namespace umbra::optimization
