#pragma once
// One round's linear system of the map optimisation (Yang et al. 2011, section 3.4):
// every constraint linearised at the current poses, D - G V with covariance C, gives the
// normal equations (G^T C^-1 G) V = G^T C^-1 D. Here V is the additive pose update and
// D = -r, so the system is H dx = b with H = sum w J^T C^-1 J and b = -sum w J^T C^-1 r,
// w the robust weight of the constraint at the current poses (IRLS). Fixed nodes carry
// no variables: their Jacobian blocks are dropped.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "optimization/block_matrix.hpp"
#include "optimization/pose_graph.hpp"

namespace umbra::optimization {

struct CostSummary {
  double chi2 = 0.0;         ///< sum of squared Mahalanobis distances
  double robust_cost = 0.0;  ///< sum of rho(d^2); equals chi2 without robust kernels
};

/// Mahalanobis distance of every constraint, in the order of the graph's vectors.
struct ConstraintDistances {
  std::vector<double> relative;
  std::vector<double> priors;
  std::vector<double> positions;
};

class NormalEquations {
 public:
  /// `block_of_node[i]`: variable block of node i, -1 for a fixed node. The graph must be
  /// valid (validate()) and outlive this object.
  NormalEquations(const PoseGraph& graph, std::vector<int> block_of_node);

  /// Re-linearises every constraint at `poses` and accumulates H and b. Returns the costs
  /// at `poses`.
  CostSummary build(const std::vector<Pose2>& poses);
  /// Costs (and optionally each distance) at `poses`, without touching H and b.
  CostSummary evaluate(const std::vector<Pose2>& poses, ConstraintDistances* distances = nullptr) const;

  const SymmetricBlockMatrix& matrix() const { return matrix_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  const std::vector<int>& block_of_node() const { return block_of_node_; }

 private:
  int block(int node) const { return block_of_node_[static_cast<std::size_t>(node)]; }
  void add_relative(std::size_t k, const std::vector<Pose2>& poses, CostSummary* cost);
  void add_prior(std::size_t k, const std::vector<Pose2>& poses, CostSummary* cost);
  void add_position(std::size_t k, const std::vector<Pose2>& poses, CostSummary* cost);
  /// A constraint on one node with whitened residual e and Jacobian a (N rows).
  template <int N>
  void add_unary(int node, const RobustKernel& kernel, const Eigen::Matrix<double, N, 1>& e,
                 const Eigen::Matrix<double, N, 3>& a, CostSummary* cost);

  const PoseGraph& graph_;
  std::vector<int> block_of_node_;
  SymmetricBlockMatrix matrix_;
  Eigen::VectorXd rhs_;
  std::vector<int> relative_slot_;  ///< off-diagonal slot per relative constraint, -1 if none
  // Cholesky factors of the covariances: whitened residual e = L^-1 r, d = |e|.
  std::vector<Eigen::LLT<Eigen::Matrix3d>> relative_chol_;
  std::vector<Eigen::LLT<Eigen::Matrix3d>> prior_chol_;
  std::vector<Eigen::LLT<Eigen::Matrix2d>> position_chol_;
};

/// Block index per node (-1 for fixed ones), free nodes numbered in node order.
std::vector<int> number_free_nodes(const std::vector<bool>& fixed, int* num_blocks);

/// The pattern of the normal matrix NormalEquations(graph, block_of_node) builds, values
/// zero (for choosing an ordering before assembling anything).
SymmetricBlockMatrix normal_matrix_pattern(const PoseGraph& graph, const std::vector<int>& block_of_node);

}  // namespace umbra::optimization
