// The information along the weakest direction measured by moving the estimate, not
// trusted from the linearisation (IcpConfig::probe_step_m).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "registration/icp_steps.hpp"

namespace umbra::registration {
namespace {

// Truncated quadratic cost of all source points with these correspondences.
double truncated_cost(const std::vector<Correspondence>& pairs, std::size_t points, double truncation) {
  const double t2 = truncation * truncation;
  double cost = t2 * static_cast<double>(points - pairs.size());
  for (const auto& c : pairs) cost += std::min(c.residual * c.residual, t2);
  return cost;
}

}  // namespace

DirectionProbe probe_directions(const ReferenceScan& reference, const ScanPoints& source, const Pose2& pose,
                                const IcpPrior& prior, const std::vector<Correspondence>& pairs,
                                const Information& info, double lever_m,
                                double rms_residual_m, const IcpConfig& config) {
  DirectionProbe out;
  if (config.probe_step_m <= 0.0 || info.weight_sum <= 0.0) return out;
  const Eigen::Matrix3d S = lever_scaling(lever_m);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S * info.H * S);
  if (eig.info() != Eigen::Success) return out;
  out.strongest_eigenvalue = eig.eigenvalues()(2);
  out.weakest_eigenvalue = std::max(0.0, eig.eigenvalues()(0));
  out.weakest_direction = S * eig.eigenvectors().col(0);
  const double truncation = std::max(3.0 * rms_residual_m, 0.05);
  const double c0 = truncated_cost(pairs, source.size(), truncation);
  std::vector<Correspondence> moved_pairs;  // correspondences afresh at each moved pose
  moved_pairs.reserve(pairs.size());
  // Cost change at +- probe_step_m along a unit direction of the scaled space.
  struct Rise {
    double mean = 0.0, lowest = 0.0;
  };
  auto rise = [&](const Eigen::Vector3d& u) {
    const Eigen::Vector3d step = S * u * config.probe_step_m;  // back to (x, y, heading)
    Rise r;
    r.lowest = std::numeric_limits<double>::infinity();
    for (double sign : {1.0, -1.0}) {
      const Pose2 moved(pose.x + sign * step.x(), pose.y + sign * step.y(), wrap_angle(pose.heading + sign * step.z()));
      find_correspondences(reference, source, moved, prior, config, &moved_pairs);
      const double d = truncated_cost(moved_pairs, source.size(), truncation) - c0;
      r.mean += 0.5 * d, r.lowest = std::min(r.lowest, d);
    }
    return r;
  };
  const Rise weak = rise(eig.eigenvectors().col(0));
  const Rise strong = rise(eig.eigenvectors().col(2));
  out.probed = strong.mean > 0.0;
  if (!out.probed) return out;
  out.ratio = std::clamp(weak.mean / strong.mean, 0.0, 1.0);
  out.off_minimum = weak.lowest < -config.off_minimum_fraction * strong.mean;
  return out;
}

bool claim_widening(const Information& info, const DirectionProbe& probe, const IcpConfig& config,
                    IcpResult* result) {
  if (!probe.probed) return false;
  const double weakest = probe.weakest_eigenvalue;
  const double sigma2 = residual_variance(info);  // as estimate_covariance
  const double cap = probe.off_minimum || !(probe.ratio > 0.0)
                         ? 0.0
                         : probe.ratio * probe.strongest_eigenvalue;
  if (!(cap < weakest) || !(weakest > 0.0)) return false;
  result->claim_direction = probe.weakest_direction;
  result->claim_variance = cap > 0.0 ? sigma2 / cap : std::numeric_limits<double>::infinity();
  result->claim_estimate_variance = config.covariance_scale * sigma2 / weakest;
  return true;
}

double claim_bound(const Eigen::Vector3d& direction, const IcpPrior& prior, const IcpConfig& config) {
  const double gate = std::max(config.gate_sigmas, 1e-3);
  const double t_max =
      std::min(gate * prior.sigma_translation_m / std::max(std::hypot(direction.x(), direction.y()), 1e-9),
               gate * prior.sigma_rotation_rad / std::max(std::abs(direction.z()), 1e-12));
  return t_max * t_max / 3.0;
}

}  // namespace umbra::registration
