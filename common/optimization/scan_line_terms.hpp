#pragma once
// Scan adjustment internals (scan_adjustment.hpp; not for use outside this stage): each
// cell's line linearised against the poses of the frames that saw it, and the reduced
// system: the graph's constraints plus the lines eliminated (Schur complement).
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/pose2.hpp"
#include "optimization/block_matrix.hpp"
#include "optimization/pose_graph.hpp"
#include "optimization/scan_adjustment.hpp"
#include "optimization/scan_world.hpp"

namespace umbra::optimization::scan_detail {

using Row23 = Eigen::Matrix<double, 2, 3>;

/// One cell's line, linearised and ready to be eliminated: the line's two unknowns (its
/// turn about the points' centroid, its shift along its normal) against the poses of the
/// frames that saw it.
struct LineTerm {
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();  ///< line x line
  Eigen::Vector2d g_line = Eigen::Vector2d::Zero();
  std::vector<int> frames;                        ///< distinct, ascending
  std::vector<Row23> b;                           ///< line x pose, per frame
  std::vector<Eigen::Matrix3d> d;                 ///< pose x pose, per frame
  std::vector<Eigen::Vector3d> g_pose;            ///< per frame
};

struct RoundCells {
  std::vector<LineTerm> terms;
  long points = 0;
  double inlier_sq_sum = 0.0;
  long inliers = 0;
  double sq_sum = 0.0;
  double robust_cost = 0.0;
};

/// Every cell that holds a line linearised at `world` (placed by `poses`): Cauchy IRLS
/// weights at robust_scale, or plain least squares (weights 1 / variance) when `plain`.
RoundCells linearise_cells(const std::vector<WorldScan>& world, const std::vector<Pose2>& poses,
                           const ScanAdjustmentConfig& c, const Cells& cells, bool plain = false);

/// The graph's constraints and the eliminated lines in one system H dx = rhs.
class ReducedSystem {
 public:
  ReducedSystem(const PoseGraph& graph, const RoundCells& cells, const std::vector<int>& block_of_node, int blocks);

  void add_graph(const std::vector<Pose2>& poses);
  /// Each line eliminated: H_kl -= B_k^T A^-1 B_l, rhs_k -= g_k - B_k^T A^-1 g_line. False
  /// when a line's frame pair is not in the pattern (an internal error).
  bool add_cells(const RoundCells& cells);

  const SymmetricBlockMatrix& matrix() const { return matrix_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  /// The matrix with Levenberg-Marquardt damping: lambda times its own diagonal added.
  SymmetricBlockMatrix damped(double lambda) const;

 private:
  static std::vector<std::pair<int, int>> pattern(const PoseGraph& graph, const RoundCells& cells,
                                                  const std::vector<int>& block_of_node);
  int block(int node) const { return block_[static_cast<std::size_t>(node)]; }
  void add_diagonal(int b, const Eigen::Matrix3d& h);
  void add_unary(int node, const Eigen::Matrix3d& h, const Eigen::Vector3d& g);
  void add_pair(int from, int to, const Eigen::Matrix3d& hff, const Eigen::Matrix3d& htt, const Eigen::Matrix3d& hft,
                const Eigen::Vector3d& gf, const Eigen::Vector3d& gt);

  const PoseGraph& graph_;
  const std::vector<int>& block_;
  SymmetricBlockMatrix matrix_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd diagonal_;
};

}  // namespace umbra::optimization::scan_detail
