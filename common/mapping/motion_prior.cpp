#include "mapping/motion_prior.hpp"

namespace umbra::mapping {

registration::IcpPrior odometry_prior(const Pose2& from, const Pose2& to, const filter::MotionNoiseConfig& noise) {
  const filter::OdometryIncrement u = filter::increment_between(from, to);
  const filter::IncrementSigma s = filter::increment_sigma(u, noise);
  registration::IcpPrior prior;
  prior.guess = from.between(to);
  prior.sigma_translation_m = s.translation_m + 0.5 * std::abs(u.ds_m) * s.rotation_rad;
  prior.sigma_rotation_rad = s.rotation_rad;
  return prior;
}

OdometryConstraint odometry_constraint(const Pose2& from, const Pose2& to, const filter::MotionNoiseConfig& noise) {
  const filter::OdometryIncrement u = filter::increment_between(from, to);
  return {from.between(to), filter::increment_covariance(u, noise)};
}

}  // namespace umbra::mapping
