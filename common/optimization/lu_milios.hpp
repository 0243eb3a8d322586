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
#include <memory>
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

/// Where the time of one optimize() call went: CPU time of the process (all its threads),
/// s, which unlike wall time does not grow when other programs share the core. build_s
/// covers every linearisation (the first system and one after each round's update).
struct OptimizationTimes {
  double setup_s = 0.0;       ///< validate, gauge, block pattern of the normal matrix
  double analyze_s = 0.0;     ///< fill-reducing ordering and symbolic factor (0 when reused)
  double build_s = 0.0;       ///< linearise every constraint, accumulate H and b
  double factorize_s = 0.0;   ///< numeric factorisations of the rounds
  double solve_s = 0.0;       ///< triangular solves of the rounds
  double covariance_s = 0.0;  ///< factorisation at the final poses + diagonal blocks of the inverse
  double evaluate_s = 0.0;    ///< Mahalanobis distance of every constraint at the final poses
  double total_s = 0.0;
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
  OptimizationTimes times;
  /// The symbolic analysis of an earlier call of the same PoseOptimizer was reused (its
  /// normal matrix had the same pattern).
  bool analysis_reused = false;

  bool ok() const { return status == OptimizationStatus::kOk; }
};

/// Optimises all poses of `graph`. Never throws for bad graphs, never prints: problems
/// come back as `status` and `message`. Each call owns its CHOLMOD state, so calls on
/// different threads do not interfere.
OptimizationResult optimize(const PoseGraph& graph, const OptimizerConfig& config = {});

/// optimize() for a caller that solves graphs of the same shape again and again (the
/// robust, calibration and final solves of one network; rounds of outlier removal that
/// leave the pairs of linked nodes as they were): the CHOLMOD state, the fill-reducing
/// ordering and the symbolic analysis (elimination tree, pattern of L) of the last call
/// are kept, and reused when the next graph's normal matrix has exactly the same
/// pattern (same nodes, same fixed nodes, same set of linked pairs) and the same
/// solver options. The result is the same as optimize()'s; not thread-safe.
///
/// Both assemble the normal matrix directly in the elimination order (the poses'
/// blocks renumbered by the fill-reducing ordering), so CHOLMOD factorises it as it is
/// instead of permuting (transposing twice) a copy at every factorisation.
class PoseOptimizer {
 public:
  PoseOptimizer();
  ~PoseOptimizer();
  PoseOptimizer(const PoseOptimizer&) = delete;
  PoseOptimizer& operator=(const PoseOptimizer&) = delete;

  OptimizationResult optimize(const PoseGraph& graph, const OptimizerConfig& config = {});
  /// Calls whose analysis was reused, and calls in all.
  int reused_analyses() const { return reused_; }
  int calls() const { return calls_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  int reused_ = 0;
  int calls_ = 0;
};

}  // namespace umbra::optimization
