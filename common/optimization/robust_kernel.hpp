#pragma once
// Robust kernels for the map optimisation (Yang et al. 2011, section 3.4, the
// Mahalanobis distance sum of the constraints): each constraint's squared Mahalanobis
// distance d^2 may be passed through rho() to bound the pull of outliers. Applied by
// iteratively reweighted least squares: every round a constraint enters the linear
// system with weight w(d) = rho'(d^2), evaluated at the current linearisation point.

namespace umbra::optimization {

struct RobustKernel {
  enum class Type { kNone, kHuber, kCauchy };
  Type type = Type::kNone;
  /// Mahalanobis distance (dimensionless, in standard deviations) where down-weighting starts.
  double scale = 1.0;

  static RobustKernel none() { return {}; }
  static RobustKernel huber(double scale) { return {Type::kHuber, scale}; }
  static RobustKernel cauchy(double scale) { return {Type::kCauchy, scale}; }
};

/// IRLS weight w(d) in (0, 1] for a Mahalanobis distance d >= 0:
///   none 1;  Huber 1 for d <= k, k / d beyond;  Cauchy 1 / (1 + (d / k)^2).
double robust_weight(const RobustKernel& kernel, double mahalanobis_distance);

/// rho(d^2), the robust cost of one constraint:
///   none d^2;  Huber d^2 for d <= k, 2 k d - k^2 beyond;  Cauchy k^2 log(1 + (d / k)^2).
double robust_cost(const RobustKernel& kernel, double mahalanobis_distance);

/// True when the kernel's scale is usable (finite and > 0; any scale for kNone).
bool is_valid(const RobustKernel& kernel);

}  // namespace umbra::optimization
