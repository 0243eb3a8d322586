#pragma once
// Robust pairwise scan registration, Yang et al. 2011, section 2.
//  - correspondences: nearest neighbour, within the odometry-predicted uncertainty,
//    with compatible normal directions;
//  - the paper's M-estimator weights lambda (full weight up to mean + sigma of the
//    residuals, down-weighted up to mean + 3 sigma, zero beyond);
//  - the paper's weighted closed-form rigid solution (metric point_to_point), or a
//    point-to-line Gauss-Newton step (metric point_to_line) with the same weights;
//  - iterate to convergence; trust tests at the end of section 2 (fewer than 25
//    correspondences, more than 30 iterations, displacement outside the predicted
//    uncertainty) plus a degeneracy test (a corridor constrains no motion along it).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "registration/kdtree2d.hpp"

namespace umbra::registration {

enum class IcpMetric { kPointToPoint, kPointToLine };

const char* to_string(IcpMetric metric);
/// "point_to_point" / "point_to_line"; false when unknown.
bool parse_icp_metric(const std::string& text, IcpMetric* metric);

struct IcpConfig {
  IcpMetric metric = IcpMetric::kPointToLine;
  int max_iterations = 30;        ///< trust test 2: more iterations than this = untrusted
  int min_correspondences = 25;   ///< trust test 1
  double gate_sigmas = 3.0;       ///< correspondence gate and trust test 3, in sigmas of the prediction
  double min_gate_m = 0.25;       ///< smallest correspondence search radius
  double max_gate_m = 5.0;        ///< largest correspondence search radius
  double max_normal_angle_deg = 45.0;  ///< compatible normals
  bool m_estimator = true;        ///< the paper's lambda weights; false: all weights 1
  double convergence_translation_m = 1e-4;
  double convergence_rotation_rad = 1e-5;
  /// Also converged when a step is statistically insignificant: its Mahalanobis length
  /// under the current information is below this fraction of one sigma (point_to_line).
  double convergence_sigma_fraction = 0.01;
  /// A direction whose information is below this fraction of the strongest is unconstrained.
  double degeneracy_ratio = 2e-3;
  double covariance_scale = 1.0;         ///< multiplies the estimated covariance
  double min_sigma_translation_m = 0.005;  ///< covariance floor
  double min_sigma_rotation_rad = 0.0005;
  double unconstrained_sigma_m = 100.0;  ///< sigma reported along an unconstrained direction
  double inlier_distance_m = 0.15;       ///< residual below which a final pair counts as an inlier
  /// Along a corridor the linearised information is curvature of noise, not structure:
  /// ICP does not come back from an offset along it. After convergence the cost (a
  /// truncated quadratic, correspondences found afresh) is probed at +-probe_step_m along
  /// the weakest and the strongest directions; the weakest direction keeps at most
  /// (its rise / the strongest's rise) times the strongest information (0: no probe).
  double probe_step_m = 0.3;
  /// The weakest direction is unconstrained (the estimate stays the prediction along
  /// it) when its cost rises less than unconstrained_probe_ratio of the strongest
  /// direction's, or when a step along it lowers the cost by more than
  /// off_minimum_fraction of that rise (ICP did not reach the minimum there).
  double unconstrained_probe_ratio = 0.05;
  double off_minimum_fraction = 0.01;
  /// The laser's own noise per point (point_to_line): each pair's residual is weighed by
  /// the variance the range and bearing noise give it along the reference normal, for
  /// both points (a point at range r: range_noise^2 along its ray, (r bearing_noise)^2
  /// across it, core/laser_noise.hpp; the reference point's ray taken from the reference
  /// frame's origin), like generalized ICP's per-point covariances. The M-estimator then sees residuals in
  /// sigmas. Both 0: every pair alike (the paper). With a bearing noise, far points at
  /// grazing incidence carry what they are worth and the covariance follows.
  double point_range_noise_m = 0.0;
  double point_bearing_noise_deg = 0.0;
  /// What the map claims, not the estimate (IcpResult::claim_covariance): after a trusted
  /// match, the cost is probed at +-claim_probe_step_m along the weakest and strongest
  /// directions (as probe_step_m does) and the claim keeps at most (weakest rise /
  /// strongest rise) times the strongest information along the weakest direction, its
  /// variance there at most what the prediction's gate lets ICP slide (claim_widening()
  /// and claim_bound() in icp_steps.hpp). 0: the claim is the covariance.
  double claim_probe_step_m = 0.0;
};

/// The prediction (from odometry or the current map estimate) that starts ICP and
/// bounds it: the pose of the source scan in the reference frame and its 1-sigma.
struct IcpPrior {
  Pose2 guess;
  double sigma_translation_m = 0.3;
  double sigma_rotation_rad = 0.05;
};

enum TrustFailure : unsigned {
  kTrustOk = 0,
  kTooFewCorrespondences = 1u << 0,
  kTooManyIterations = 1u << 1,
  kOutsidePrediction = 1u << 2,
  kNumericalFailure = 1u << 3,
};

struct IcpResult {
  Pose2 pose;  ///< source scan frame expressed in the reference frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< of (x, y, heading) of pose
  bool converged = false;
  bool trusted = false;
  unsigned trust_failures = kTrustOk;
  bool degenerate = false;  ///< some direction is unconstrained (see degenerate_direction)
  Eigen::Vector3d degenerate_direction = Eigen::Vector3d::Zero();  ///< weakest direction (x, y, heading*L)
  int iterations = 0;
  int correspondences = 0;       ///< with non-zero weight in the final iteration
  double rms_residual_m = 0.0;   ///< weighted, final iteration
  double overlap = 0.0;          ///< correspondences / source points
  double inlier_ratio = 0.0;     ///< final pairs with residual < inlier_distance_m / source points
  /// Weakest / strongest information (scaled units, after the probe); below
  /// IcpConfig::degeneracy_ratio the weakest direction is unconstrained.
  double information_ratio = 1.0;
  double probe_ratio = 1.0;  ///< cost rise along the weakest / along the strongest direction
  /// Covariance for what a map claims about the match (IcpConfig::claim_probe_step_m):
  /// `covariance` widened along the weakest direction where the probed cost says the
  /// linearised information is not there. Equal to `covariance` without the claim probe.
  Eigen::Matrix3d claim_covariance = Eigen::Matrix3d::Identity();
  double claim_probe_ratio = 1.0;  ///< the claim probe's weakest / strongest rise (1: not probed)
  /// The claim's widening before its bound (claim_covariance = covariance + max(0,
  /// min(claim_variance, bound) - estimate variance along it) claim_direction
  /// claim_direction^T): the weakest direction per unit step (x, y, heading), the
  /// variance the probe gives along it (infinite: unconstrained) and the covariance's own.
  Eigen::Vector3d claim_direction = Eigen::Vector3d::Zero();
  double claim_variance = 0.0;
  double claim_estimate_variance = 0.0;
};

/// The claim of `r` with the bound of the prediction `prior` (the one the match was made
/// from: trust test 3 keeps it within gate_sigmas x the prior's sigma): r.covariance
/// widened along r.claim_direction (icp_steps.hpp, claim_bound()).
Eigen::Matrix3d bounded_claim(const IcpResult& r, const IcpPrior& prior, const IcpConfig& config);

/// A reference scan ready for matching: its points, normals and search tree.
class ReferenceScan {
 public:
  ReferenceScan() = default;
  explicit ReferenceScan(ScanPoints scan);
  const ScanPoints& scan() const { return scan_; }
  const KdTree2D& tree() const { return tree_; }
  bool empty() const { return scan_.empty(); }

 private:
  ScanPoints scan_;
  KdTree2D tree_;
};

/// Registers `source` (in its own frame) against `reference`, starting from prior.guess.
IcpResult align(const ReferenceScan& reference, const ScanPoints& source, const IcpPrior& prior,
                const IcpConfig& config);

/// The paper's M-estimator coefficient for a residual e given the residuals' mean and
/// standard deviation. Between mean + sigma and mean + 3 sigma the weight decays as
/// (mean + sigma) / e, which is continuous at mean + sigma.
double m_estimator_weight(double e, double mean, double sigma);

}  // namespace umbra::registration
