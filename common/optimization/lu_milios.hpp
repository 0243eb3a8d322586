#pragma once
// Map optimisation of Yang et al. 2011, section 3.4 (after Lu & Milios 1997, "Globally
// consistent range scan alignment"): every constraint (pairwise registration, eq. (2)
// linearised; GPS relation between X_0 and X_n, eq. (3)-(4); absolute GPS anchors) is
// linearised at the current poses, the Mahalanobis distance sum
//   E = sum (D*_ij - (V_i - V_j))^T C*_ij^-1 (D*_ij - (V_i - V_j))
// is minimised by one sparse linear solve V = (G^T C^-1 G)^-1 G^T C^-1 D (CHOLMOD,
// never an inverse), the poses are updated X_i = X^_i + H_i^-1 V_i, and the whole is
// repeated from the new poses (Gauss-Newton) until the update vanishes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "optimization/normal_equations.hpp"
#include "optimization/optimizer_config.hpp"
#include "optimization/pose_graph.hpp"
#include "optimization/sparse_solver.hpp"

namespace umbra::optimization {

enum class OptimizationStatus {
  kOk,                   ///< solved (see `converged` for whether the update vanished)
  kInvalidInput,         ///< validate() failed or a fixed node is out of range
  kDisconnected,         ///< a connected part of the graph has no anchor
  kUnderconstrained,     ///< the graph is connected but has no anchor
  kNotPositiveDefinite,  ///< the normal matrix of a round is singular or indefinite
  kSolverFailed,         ///< CHOLMOD failed or the update was not finite
};

const char* to_string(OptimizationStatus status);

struct RoundStats {
  double chi2_before = 0.0;         ///< sum of squared Mahalanobis distances at the round's start
  double chi2_after = 0.0;          ///< ... after its update
  double robust_cost_before = 0.0;  ///< sum of rho(d^2) (= chi2 without robust kernels)
  double robust_cost_after = 0.0;
  double max_update_translation_m = 0.0;  ///< largest position change of any pose
  double max_update_heading_rad = 0.0;    ///< largest |heading change| of any pose
  double time_s = 0.0;                    ///< linearise, factorise, solve, update
};

struct OptimizationResult {
  OptimizationStatus status = OptimizationStatus::kOk;
  std::string message;     ///< empty when kOk
  bool converged = false;  ///< the last round's update was below both thresholds
  int rounds = 0;
  std::vector<RoundStats> round_stats;
  /// Final poses; on failure the last poses reached (the initial ones when nothing ran).
  std::vector<Pose2> poses;
  /// Marginal covariance of each pose (x, y, heading; m^2, m rad, rad^2): the 3x3 diagonal
  /// blocks of the inverse of the information matrix at the final poses (with robust
  /// kernels: weighted by the final IRLS weights). Zero for fixed nodes. Empty when not
  /// requested or when the optimisation failed.
  std::vector<Eigen::Matrix3d> covariances;
  double covariance_time_s = 0.0;
  /// Mahalanobis distance of every constraint at `poses` (for reporting outliers).
  ConstraintDistances mahalanobis;
  int num_components = 0;        ///< connected parts of the constraint network
  std::vector<int> fixed_nodes;  ///< nodes held fixed (gauge), sorted
  SolverStats solver;

  bool ok() const { return status == OptimizationStatus::kOk; }
};

/// Optimises all poses of `graph`. Never throws for bad graphs, never prints: problems
/// come back as `status` and `message`. Each call owns its CHOLMOD state, so calls on
/// different threads do not interfere.
OptimizationResult optimize(const PoseGraph& graph, const OptimizerConfig& config = {});

}  // namespace umbra::optimization
