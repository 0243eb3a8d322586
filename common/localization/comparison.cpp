#include "localization/comparison.hpp"

namespace umbra::localization {

MapMatchingOnly::MapMatchingOnly(const MapMatcher& matcher, const MapMatchingOnlyConfig& config, const Pose2& start,
                                 const Pose2& start_odometry)
    : matcher_(matcher), config_(config), pose_(start), odometry_(start_odometry) {}

MapMatchingStep MapMatchingOnly::process(const Pose2& odometry, const ScanPoints& points, bool usable) {
  pose_ = predict_pose(config_.process_model, pose_, odometry_, odometry);  // eq. (5)
  odometry_ = odometry;
  MapMatchingStep step;
  if (usable) {
    registration::IcpPrior prior;
    prior.guess = pose_;
    prior.sigma_translation_m = config_.prior_sigma_translation_m;
    prior.sigma_rotation_rad = config_.prior_sigma_rotation_rad;
    const MapMatch m = matcher_.match(points, matcher_.candidates(points, pose_), prior);
    if (m.verified) pose_ = m.pose, step.matched = true;  // eq. (6)
  }
  step.pose = pose_;
  return step;
}

}  // namespace umbra::localization
