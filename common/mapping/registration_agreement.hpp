#pragma once
// How well a map's poses agree with its registrations: each registration link's
// Mahalanobis square (d2) against the poses, in the covariance the solve weighed it by.
// The scan adjustment (optimization/scan_adjustment.hpp) leaves the registrations out
// (registration_weight 0), so they are evidence about the adjusted map that it did not
// fit: an adjustment that drifted into a wrong minimum contradicts them.
#include <cstddef>
#include <vector>

#include "core/pose2.hpp"
#include "mapping/network.hpp"

namespace umbra::mapping {

struct RegistrationAgreement {
  std::size_t links = 0;        ///< registration links scored (odometry links are not)
  double median_d2 = 0.0;       ///< chi-square with 3 dof has its median at 2.37
  double share_beyond = 0.0;    ///< share of the links with d2 beyond kAgreementGate
};

/// chi-square, 3 dof, 99.9 %.
constexpr double kAgreementGate = 16.27;

/// The registration links (every kind but odometry) against `poses` (indexed as the
/// links' frames), each in covariance_scale x its covariance. Links whose frames
/// `poses` does not hold, or whose covariance is not positive definite, are left out.
RegistrationAgreement registration_agreement(const std::vector<Link>& links, const std::vector<Pose2>& poses,
                                             double covariance_scale);

}  // namespace umbra::mapping
