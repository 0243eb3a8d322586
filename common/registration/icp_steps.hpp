#pragma once
// The steps of one ICP iteration (Yang et al. 2011, section 2), kept apart so each can
// be tested on its own: correspondences, M-estimator weights, the rigid solution, and
// the information matrix the covariance and the degeneracy test come from.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "registration/icp.hpp"

namespace umbra::registration {

struct Correspondence {
  int source = 0;
  int reference = 0;
  double residual = 0.0;  ///< |e|: point distance, or |point-to-line distance|
  double weight = 1.0;    ///< lambda (divided by sigma^2 with the point noise model)
  double sigma = 1.0;     ///< the residual's noise (IcpConfig::point_range_noise_m ...); 1 without
};

/// Nearest reference point of each source point placed at `pose`, within the
/// per-point gate (prior uncertainty at the point's lever arm) and with a compatible normal.
void find_correspondences(const ReferenceScan& reference, const ScanPoints& source, const Pose2& pose,
                          const IcpPrior& prior, const IcpConfig& config, std::vector<Correspondence>* out);

/// Sets the paper's lambda weights from the residuals' mean and standard deviation
/// (all 1 when disabled), of the residuals in sigmas and divided by sigma^2 when the
/// pairs carry a noise model. Returns the number of correspondences with non-zero weight.
int weigh_correspondences(std::vector<Correspondence>* pairs, bool m_estimator);

/// Weighted closed-form rigid transform (the paper's arctan / centroid solution)
/// mapping source points onto their correspondences. False when the weights vanish.
bool solve_point_to_point(const ReferenceScan& reference, const ScanPoints& source,
                          const std::vector<Correspondence>& pairs, Pose2* pose);

/// Information matrix H = sum lambda J^T J of the weighted error at `pose`, and the
/// weighted sum of squared residuals, for either metric.
struct Information {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  ///< sum lambda J^T r (gradient / 2)
  double weighted_sq_sum = 0.0;
  double weight_sum = 0.0;
  int residual_dims = 1;  ///< 1 per pair (point-to-line) or 2 (point-to-point)
  double lambda_sum = 0.0;  ///< sum of lambda (weight_sum without the point noise model): the pairs counted
};
Information accumulate(const ReferenceScan& reference, const ScanPoints& source,
                       const std::vector<Correspondence>& pairs, const Pose2& pose, IcpMetric metric);

/// Scales heading by the lever arm (at least 1 mm) so translation and rotation
/// information compare: (x, y, heading) = S z with z = (x, y, lever heading).
Eigen::Matrix3d lever_scaling(double lever_m);

/// sigma^2 of the residuals: their weighted squares over the degrees of freedom left
/// (pairs counted x residual dimensions - 3); 1 when none are left.
double residual_variance(const Information& info);

/// Solves H delta = -g in the eigenbasis of H, leaving out directions whose
/// information is below degeneracy_ratio of the largest (after scaling heading by
/// `lever_m` so units compare). Returns false when H is not usable at all.
bool solve_constrained_step(const Information& info, double lever_m, double degeneracy_ratio,
                            Eigen::Vector3d* delta);

/// Covariance of the estimate from the final information (sigma^2 H^-1 in the
/// constrained directions, unconstrained_sigma_m along degenerate ones, floors applied).
struct CovarianceResult {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  bool degenerate = false;
  double information_ratio = 1.0;  ///< weakest / strongest eigenvalue used
  Eigen::Vector3d weakest_direction = Eigen::Vector3d::Zero();  ///< scaled space
};
/// `weakest_cap` (scaled units): the weakest eigenvalue used is at most this (the probe).
CovarianceResult estimate_covariance(const Information& info, double lever_m, const IcpConfig& config,
                                     double weakest_cap = std::numeric_limits<double>::infinity());

/// The probe of IcpConfig::probe_step_m: rise of the truncated cost along the weakest
/// and the strongest eigen-directions of the information (scaled space).
struct DirectionProbe {
  bool probed = false;
  double ratio = 1.0;  ///< weakest rise / strongest rise, in [0, 1]
  /// The cost is lower a step away along the weakest direction: ICP stopped on a slope
  /// it could not follow (the few points that constrain it were rejected as outliers).
  bool off_minimum = false;
  double strongest_eigenvalue = 0.0;
  /// The eigen-pair the probe moved along: the weakest eigenvalue of the scaled
  /// information (at least 0) and its direction per unit step in (x, y, heading).
  double weakest_eigenvalue = 0.0;
  Eigen::Vector3d weakest_direction = Eigen::Vector3d::Zero();
};
/// `pairs`: the correspondences at `pose` (find_correspondences), the cost's centre.
DirectionProbe probe_directions(const ReferenceScan& reference, const ScanPoints& source, const Pose2& pose,
                                const IcpPrior& prior, const std::vector<Correspondence>& pairs,
                                const Information& info, double lever_m,
                                double rms_residual_m, const IcpConfig& config);

/// The widening of IcpConfig::claim_probe_step_m (IcpResult::claim_direction ...): along
/// the weakest eigen-direction of the information (the probe's), the variance the probe says:
/// sigma^2 / (probe.ratio x strongest information), infinite when the probe found the
/// direction flat or off its minimum; false when the probe did not run or finds the
/// Hessian's information there (nothing to widen).
bool claim_widening(const Information& info, const DirectionProbe& probe, const IcpConfig& config,
                    IcpResult* result);

/// The largest variance a match may claim along `direction` (per unit step: x, y,
/// heading): trust test 3 keeps it within t = gate_sigmas x the prior's sigma of the
/// prediction (along the direction: its translation and heading parts each within their
/// gate), anywhere in it: t^2 / 3. Absolute (not times covariance_scale). (Adding the
/// prediction's own error, (1/3 + 1/gate_sigmas^2) t^2, makes acapulco's largest frame
/// sigma 0.84 m, above the self-check's 0.8 m.)
double claim_bound(const Eigen::Vector3d& direction, const IcpPrior& prior, const IcpConfig& config);

}  // namespace umbra::registration
