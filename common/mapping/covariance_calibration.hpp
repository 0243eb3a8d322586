#pragma once
// Honest covariances of the map's constraints (Yang et al. 2011, section 3.4: the
// covariances C of eq. (2) weight the constraints, and (G^T C^-1 G)^-1 is what the map
// claims about its frames). Two parts:
//  1. The level of the registration covariances, from the residuals of the solved
//     network (robust variance component estimation, Foerstner 1979): after a solve, the
//     squared Mahalanobis distance of a registration link should follow chi-square with
//     3 dof; the links' covariances are scaled until the median does. For what the map
//     claims, the median is taken against chi-square shrunk by the links' redundancy (the
//     solve absorbs the rest of their error: chi-square per degree of freedom of the
//     solved network).
//  2. What residuals cannot show: every registration of one scan against the map frames
//     before it (its predecessors, the long links along the pass, its closures and dense
//     pairs) sees that scan and the same structure, so their errors are correlated and
//     they agree on the same wrong answer: a residual measures only the part in which
//     they differ. Counted as independent, n such links claim n times the information
//     they hold (a long link then "holds" the chain against a drift that all of them
//     share). For the frames' marginal covariances, the links of one scan are fused by
//     covariance intersection with equal weights (Julier & Uhlmann 1997): each link's
//     covariance times the number of them, which is consistent whatever their
//     correlation. The estimate itself keeps the weights of part 1.
#include <functional>
#include <vector>

#include "mapping/network.hpp"
#include "optimization/lu_milios.hpp"

namespace umbra::mapping {

struct CovarianceCalibrationConfig {
  bool enabled = true;  ///< rescale the registration covariances to their residuals
  int rounds = 3;       ///< variance component rounds at most (each a robust solve)
  /// Stop when a round changes the scale by less than this fraction.
  double tolerance = 0.1;
  /// Fuse the registrations of one scan as covariance intersection (part 2 above).
  bool shared_scan_errors = true;
  /// Part 3: the frames' covariances take each registration link's claim covariance
  /// (Link::claim_covariance: wider along a direction its scan pair hardly constrains)
  /// instead of the covariance the estimate weighs it by.
  bool claim_weak_directions = true;
  /// ... as the covariance of the estimate the solve made (the sandwich): the estimate
  /// weighs a link by W = C^-1 while its error has the claim's covariance R, so its
  /// covariance is A^-1 (J^T W R W J) A^-1 with A = J^T W J, which (J^T R^-1 J)^-1 (false)
  /// understates where the estimate trusts a link that holds little (claim_sandwich_terms).
  bool claim_sandwich = true;
};

/// Median of chi-square with 3 degrees of freedom.
constexpr double kMedianChi2Dof3 = 2.3660;

/// The share of the registration links' residual dimensions that is redundancy (their
/// expected squared Mahalanobis distance over their dimensions, Foerstner's redundancy
/// numbers): 1 - unknowns / registration dimensions, the registration links taking all
/// of the network's unknowns (odometry, GPS and priors are far weaker: their residuals
/// keep nearly all their dimensions); in [0.1, 1]. K independent links between each pair
/// of consecutive poses of a chain: 1 - 1/K exactly.
double registration_redundancy(const std::vector<Link>& links, const optimization::OptimizationResult& solved);

/// The factor that brings the registration links' (kind != kOdometry) median squared
/// Mahalanobis distance (`mahalanobis[i]` is links[i]'s) to the median of chi-square with
/// 3 dof times `redundancy`; 1 when there is none.
double registration_variance_factor(const std::vector<Link>& links, const std::vector<double>& mahalanobis,
                                    double redundancy = 1.0);

/// Rounds of variance components: `solve()` solves the network with the registration
/// covariances times `*registration_scale`, which each round multiplies by the factor its
/// residuals give. Odometry keeps its scale: its errors are systematic (scale, turn bias),
/// so its residuals say little about its variance (the front end measured its spread).
/// Returns the rounds run.
int calibrate_registration(const std::vector<Link>& links, const CovarianceCalibrationConfig& config,
                           double* registration_scale,
                           const std::function<optimization::OptimizationResult()>& solve);

/// The final solve's marginal covariances (r->covariances), honest: `graph` (whose first
/// links.size() relative constraints are `links`, in order) linearised at r->poses with
/// every registration link's covariance times
///  - with config.enabled, the factor the final solve's own residuals give with their
///    redundancy (registration_variance_factor with registration_redundancy): the
///    calibration rounds (calibrate_registration) set the links' weights in the solves
///    by the plain median, which a solved network's residuals understate;
///  - with config.shared_scan_errors, its shared_error_factors() (part 2);
/// with config.claim_weak_directions its claim covariance in place of its covariance
/// (part 3; with config.claim_sandwich through claim_sandwich_terms).
/// The estimate keeps its weights; only what the map claims about it changes. Nothing
/// changes when `r` failed or holds no covariances, or when the factorisation fails.
void shared_error_covariances(const optimization::PoseGraph& graph, const std::vector<Link>& links,
                              const optimization::OptimizerConfig& optimizer,
                              const CovarianceCalibrationConfig& config, optimization::OptimizationResult* r);

/// How claim_sandwich_terms computes the diagonal blocks of A^-1 B A^-1.
enum class SandwichMethod {
  /// The derivative of the Takahashi recurrence (SparseCholesky::sandwich_diagonal_blocks):
  /// B assembled, no solve per direction; falls back to kSolves when the factor's ordering
  /// is not block-aligned. The default.
  kTakahashi,
  /// One solve x = A^-1 J_i^T W_i d per direction d, x_k x_k^T added to every node (the
  /// reference: O(directions x nodes)).
  kSolves,
};

/// Part 3, the sandwich. The estimate's error is A^-1 J^T W e for errors e of the
/// constraints (A = J^T W J, the final solve's normal matrix at `r.poses`, W its weights);
/// with e of covariance R0 + D (R0 per constraint, D[i] added to relative constraint i)
/// its covariance is A^-1 J^T W R0 W J A^-1 + sum_i A^-1 J_i^T W_i D[i] W_i J_i A^-1. The
/// first part is taken as (J^T R0^-1 J)^-1 (the same when R0 is W^-1 times one factor);
/// this adds the diagonal blocks of the second, A^-1 B A^-1 with B = sum_i J_i^T W_i D[i]
/// W_i J_i, to `*covariances` (per node of `graph`, as r.covariances), each D[i] taken as
/// sum d d^T over its eigenvectors d (none where D[i] is zero). Returns the directions d,
/// -1 when A's factorisation or the computation fails (then `*covariances` is left alone).
int claim_sandwich_terms(const optimization::PoseGraph& graph, const std::vector<Eigen::Matrix3d>& extra,
                         const optimization::OptimizerConfig& optimizer, const optimization::OptimizationResult& r,
                         std::vector<Eigen::Matrix3d>* covariances,
                         SandwichMethod method = SandwichMethod::kTakahashi);

/// Per link, the factor its covariance takes in the final solve: the number of
/// registration links of the same scan (the later frame: max(from, to)) against earlier
/// frames; 1 for odometry links.
std::vector<double> shared_error_factors(const std::vector<Link>& links);

}  // namespace umbra::mapping
