// Yang et al. 2011, section 4.2 (eq. (6)).
#include "localization/map_matcher.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace umbra::localization {

Eigen::Matrix3d covariance_in_parent(const Pose2& frame, const Eigen::Matrix3d& covariance) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G.topLeftCorner<2, 2>() = frame.rotation();
  const Eigen::Matrix3d c = G * covariance * G.transpose();
  return 0.5 * (c + c.transpose());
}

MapMatcher::MapMatcher(const Map& map, const MapMatcherConfig& config) : config_(config), index_(map.frames) {
  references_.reserve(map.frames.size());
  poses_.reserve(map.frames.size());
  ids_.reserve(map.frames.size());
  covariances_.reserve(map.frames.size());
  for (const MapFrame& f : map.frames) {
    references_.emplace_back(f.scan);
    poses_.push_back(f.pose);
    covariances_.push_back(f.covariance);
    ids_.push_back(f.id);
    points_ += f.scan.size();
  }
}

std::vector<FrameCandidate> MapMatcher::candidates(const ScanPoints& scan, const Pose2& predicted) const {
  return index_.nearest(scan_centre(scan, predicted), config_.candidate_frames, config_.max_centre_distance_m);
}

registration::IcpPrior MapMatcher::prior(const Pose2& predicted, const Eigen::Matrix3d& covariance) const {
  registration::IcpPrior p;
  p.guess = predicted;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  const double largest = eig.info() == Eigen::Success ? eig.eigenvalues()(1) : covariance.topLeftCorner<2, 2>().trace();
  const double st = std::sqrt(std::max(0.0, largest));
  const double sr = std::sqrt(std::max(0.0, covariance(2, 2)));
  // NaN-safe clamps: a non-finite sigma takes the cap.
  p.sigma_translation_m = std::isfinite(st) ? std::clamp(st, config_.min_prior_sigma_translation_m,
                                                         config_.max_prior_sigma_translation_m)
                                            : config_.max_prior_sigma_translation_m;
  p.sigma_rotation_rad = std::isfinite(sr) ? std::clamp(sr, config_.min_prior_sigma_rotation_rad,
                                                        config_.max_prior_sigma_rotation_rad)
                                           : config_.max_prior_sigma_rotation_rad;
  return p;
}

MapMatch MapMatcher::match_frame(int frame, const ScanPoints& scan, const registration::IcpPrior& prior,
                                 double min_inlier_ratio) const {
  MapMatch m;
  m.frame_index = frame;
  m.frame_id = frame_id(frame);
  m.frames_tried = 1;
  m.attempted = !scan.empty();
  const Pose2& ref = frame_pose(frame);
  // Step 1, the projection of S_ref to the prediction, as ICP's guess (see the header).
  registration::IcpPrior local = prior;
  local.guess = ref.between(prior.guess);
  m.icp = registration::align(reference(frame), scan, local, config_.icp);  // step 2
  m.pose = ref.compose(m.icp.pose);
  m.correction = prior.guess.between(m.pose);  // step 3: X* = X_pred (+) correction, eq. (6)
  m.covariance = covariance_in_parent(ref, m.icp.covariance);
  m.inliers = static_cast<int>(std::lround(m.icp.inlier_ratio * static_cast<double>(scan.size())));
  m.verified = m.attempted && m.icp.trusted && m.icp.inlier_ratio >= min_inlier_ratio;
  return m;
}

MapMatch MapMatcher::match(const ScanPoints& scan, const std::vector<FrameCandidate>& candidates,
                           const registration::IcpPrior& prior) const {
  MapMatch best;
  best.pose = prior.guess;
  if (scan.empty()) return best;
  int tried = 0;
  for (const FrameCandidate& c : candidates) {
    MapMatch m = match_frame(c.index, scan, prior, config_.min_inlier_ratio);
    m.frames_tried = ++tried;
    if (m.verified) return m;
    if (!best.attempted || m.icp.inlier_ratio > best.icp.inlier_ratio) best = m;
    best.frames_tried = tried;
  }
  return best;
}

MapMatch MapMatcher::match(const ScanPoints& scan, const Pose2& predicted,
                           const Eigen::Matrix3d& predicted_covariance) const {
  return match(scan, candidates(scan, predicted), prior(predicted, predicted_covariance));
}

}  // namespace umbra::localization
