#pragma once
// Parameters of the map optimisation of Yang et al. 2011, section 3.4 (Lu & Milios 1997:
// iterated linearisation; the paper needs three or four rounds).
#include <vector>

#include "optimization/sparse_solver.hpp"

namespace umbra::optimization {

struct OptimizerConfig {
  int max_rounds = 10;  ///< Gauss-Newton rounds (linearise, solve, update)
  /// Converged when, in one round, every pose moved less than both of these.
  double convergence_translation_m = 1e-6;
  double convergence_heading_rad = 1e-8;
  /// Marginal 3x3 covariance of every pose at the final estimate.
  bool compute_covariances = true;

  // Gauge: the relative constraints fix each connected part only up to a rigid motion.
  /// Nodes held at their initial pose (never optimised).
  std::vector<int> fixed_nodes;
  /// With no absolute constraint and no fixed node, hold node 0 fixed.
  bool fix_first_node_without_absolute = true;
  /// GPS position fixes anchor a part only when one lies at least this far from the
  /// part's first fix and belongs to another node or offset (a single point leaves the
  /// rotation about it free), m.
  double min_position_baseline_m = 1.0;

  /// CHOLMOD factorisation kind. Simplicial: with Debian's reference BLAS it took ~30 %
  /// less CPU than supernodal on 1000-pose graphs (tools/bench_optimizer); kAuto lets
  /// CHOLMOD choose (supernodal above 40 flops per nonzero of L, best with a tuned BLAS).
  CholeskyMethod cholesky = CholeskyMethod::kSimplicial;
  /// Fill-reducing ordering of the pose blocks (kAuto: AMD, METIS when AMD fills badly).
  CholeskyOrdering ordering = CholeskyOrdering::kAuto;
  /// How the marginal covariances are read off the factor.
  MarginalMethod covariance_method = MarginalMethod::kTakahashi;
};

}  // namespace umbra::optimization
