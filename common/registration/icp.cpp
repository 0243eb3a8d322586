// Yang et al. 2011, section 2: the ICP loop (Fig. 1) and its trust tests.
#include "registration/icp.hpp"

#include <cmath>
#include <limits>

#include "registration/icp_steps.hpp"

namespace umbra::registration {

const char* to_string(IcpMetric metric) {
  return metric == IcpMetric::kPointToPoint ? "point_to_point" : "point_to_line";
}

bool parse_icp_metric(const std::string& text, IcpMetric* metric) {
  if (text == "point_to_point") return *metric = IcpMetric::kPointToPoint, true;
  if (text == "point_to_line") return *metric = IcpMetric::kPointToLine, true;
  return false;
}

ReferenceScan::ReferenceScan(ScanPoints scan) : scan_(std::move(scan)), tree_(scan_.points) {}

namespace {

double rms_lever_arm(const ScanPoints& source) {
  double sum = 0.0;
  for (const auto& p : source.points) sum += p.squaredNorm();
  return source.empty() ? 1.0 : std::sqrt(sum / static_cast<double>(source.size()));
}

// One iteration's update of the pose; false on numerical failure. *significance gets
// the step's Mahalanobis length in sigmas (point_to_line; infinity for point_to_point).
bool update_pose(const ReferenceScan& reference, const ScanPoints& source, const std::vector<Correspondence>& pairs,
                 const IcpConfig& config, double lever_m, Pose2* pose, double* significance) {
  *significance = std::numeric_limits<double>::infinity();
  if (config.metric == IcpMetric::kPointToPoint) return solve_point_to_point(reference, source, pairs, pose);
  const Information info = accumulate(reference, source, pairs, *pose, config.metric);
  Eigen::Vector3d delta;
  if (!solve_constrained_step(info, lever_m, config.degeneracy_ratio, &delta)) return false;
  const double dof = info.lambda_sum * info.residual_dims - 3.0;
  const double sigma2 = dof > 0.0 ? info.weighted_sq_sum / dof : 0.0;
  if (sigma2 > 0.0) *significance = std::sqrt(std::max(0.0, delta.dot(info.H * delta)) / sigma2);
  *pose = Pose2(pose->x + delta.x(), pose->y + delta.y(), wrap_angle(pose->heading + delta.z()));
  return true;
}

unsigned trust_tests(const IcpResult& r, const IcpPrior& prior, const IcpConfig& config) {
  unsigned failures = kTrustOk;
  if (r.correspondences < config.min_correspondences) failures |= kTooFewCorrespondences;  // test 1
  if (!r.converged) failures |= kTooManyIterations;                                        // test 2
  const Pose2 correction = prior.guess.between(r.pose);                                    // test 3
  const double t_gate = config.gate_sigmas * prior.sigma_translation_m + config.min_sigma_translation_m;
  const double r_gate = config.gate_sigmas * prior.sigma_rotation_rad + config.min_sigma_rotation_rad;
  if (std::hypot(correction.x, correction.y) > t_gate || std::abs(correction.heading) > r_gate)
    failures |= kOutsidePrediction;
  return failures;
}

// The claim probe (IcpConfig::claim_probe_step_m) at the final pose (where `pairs` and
// `info` are: a match that is not degenerate keeps it): what a map claims about the
// match; the estimate is left alone.
void claim(const ReferenceScan& reference, const ScanPoints& source, const IcpPrior& prior,
           const std::vector<Correspondence>& pairs, const Information& info, const IcpConfig& config, double lever,
           IcpResult* result) {
  if (!(info.weight_sum > 0.0)) return;
  IcpConfig probing = config;
  probing.probe_step_m = config.claim_probe_step_m;
  const DirectionProbe probe =
      probe_directions(reference, source, result->pose, prior, pairs, info, lever, result->rms_residual_m, probing);
  if (!probe.probed) return;
  result->claim_probe_ratio = probe.ratio;
  if (claim_widening(info, probe, config, result)) result->claim_covariance = bounded_claim(*result, prior, config);
}

}  // namespace

Eigen::Matrix3d bounded_claim(const IcpResult& r, const IcpPrior& prior, const IcpConfig& config) {
  const Eigen::Vector3d& u = r.claim_direction;
  if (u.isZero(0.0)) return r.covariance;
  const double extra = std::min(r.claim_variance, claim_bound(u, prior, config)) - r.claim_estimate_variance;
  return extra > 0.0 ? Eigen::Matrix3d(r.covariance + extra * u * u.transpose()) : r.covariance;
}

IcpResult align(const ReferenceScan& reference, const ScanPoints& source, const IcpPrior& prior,
                const IcpConfig& config) {
  IcpResult result;
  result.pose = prior.guess;
  if (reference.empty() || source.empty()) {
    result.trust_failures = kTooFewCorrespondences;
    return result;
  }
  const double lever = rms_lever_arm(source);
  std::vector<Correspondence> pairs;
  pairs.reserve(source.size());
  Pose2 pose = prior.guess;
  Pose2 before = pose;  // the pose two iterations back: the M-estimator can make ICP cycle
  bool numerical_ok = true;
  auto same = [&](const Pose2& a, const Pose2& b) {
    return std::hypot(a.x - b.x, a.y - b.y) < config.convergence_translation_m &&
           std::abs(angle_diff(a.heading, b.heading)) < config.convergence_rotation_rad;
  };
  for (int it = 1; it <= config.max_iterations; ++it) {
    find_correspondences(reference, source, pose, prior, config, &pairs);
    if (weigh_correspondences(&pairs, config.m_estimator) < 3) {
      numerical_ok = false;
      break;
    }
    Pose2 next = pose;
    double significance = 0.0;
    if (!update_pose(reference, source, pairs, config, lever, &next, &significance)) {
      numerical_ok = false;
      break;
    }
    result.iterations = it;
    const bool settled = same(next, pose) || (it > 2 && same(next, before)) ||
                         significance < config.convergence_sigma_fraction;
    before = pose;
    pose = next;
    if (settled) {
      result.converged = true;
      break;
    }
  }
  result.pose = pose;
  // Final correspondences and weights at the final pose give the covariance.
  find_correspondences(reference, source, pose, prior, config, &pairs);
  result.correspondences = weigh_correspondences(&pairs, config.m_estimator);
  result.overlap = static_cast<double>(result.correspondences) / static_cast<double>(source.size());
  int inliers = 0;
  for (const auto& c : pairs) inliers += c.weight > 0.0 && c.residual < config.inlier_distance_m;
  result.inlier_ratio = static_cast<double>(inliers) / static_cast<double>(source.size());
  const Information info = accumulate(reference, source, pairs, pose, config.metric);
  if (info.weight_sum > 0.0) {
    result.rms_residual_m = std::sqrt(info.weighted_sq_sum / (info.weight_sum * info.residual_dims));
    const DirectionProbe probe =
        probe_directions(reference, source, pose, prior, pairs, info, lever, result.rms_residual_m, config);
    result.probe_ratio = probe.ratio;
    const double cap = !probe.probed ? std::numeric_limits<double>::infinity()
                       : probe.off_minimum || probe.ratio < config.unconstrained_probe_ratio
                           ? 0.0
                           : probe.ratio * probe.strongest_eigenvalue;
    const CovarianceResult cov = estimate_covariance(info, lever, config, cap);
    result.information_ratio = cov.information_ratio;
    if (cov.degenerate) {
      // Nothing holds the estimate along the weakest direction: keep the prediction there.
      const Eigen::Vector3d u = cov.weakest_direction;  // scaled space (x, y, lever * heading)
      const Eigen::Vector3d delta(pose.x - prior.guess.x, pose.y - prior.guess.y,
                                  lever * angle_diff(pose.heading, prior.guess.heading));
      const Eigen::Vector3d kept = delta - u.dot(delta) * u;
      result.pose = pose = Pose2(prior.guess.x + kept.x(), prior.guess.y + kept.y(),
                                 wrap_angle(prior.guess.heading + kept.z() / lever));
    }
    result.covariance = cov.covariance;
    result.degenerate = cov.degenerate;
    result.degenerate_direction = cov.weakest_direction;
  }
  result.trust_failures = trust_tests(result, prior, config);
  if (!numerical_ok) result.trust_failures |= kNumericalFailure;
  result.trusted = result.trust_failures == kTrustOk;
  result.claim_covariance = result.covariance;
  if (result.trusted && config.claim_probe_step_m > 0.0 && !result.degenerate)
    claim(reference, source, prior, pairs, info, config, lever, &result);
  return result;
}

}  // namespace umbra::registration
