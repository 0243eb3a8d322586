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
  m.frames_fused = m.verified ? 1 : 0;
  m.frame_covariance = frame_covariance(frame);
  return m;
}

MapMatch MapMatcher::match(const ScanPoints& scan, const std::vector<FrameCandidate>& candidates,
                           const registration::IcpPrior& prior) const {
  return match(scan, candidates, prior, config_.min_inlier_ratio);
}

MapMatch MapMatcher::match(const ScanPoints& scan, const std::vector<FrameCandidate>& candidates,
                           const registration::IcpPrior& prior, double min_inlier_ratio) const {
  MapMatch best;
  best.pose = prior.guess;
  if (scan.empty()) return best;
  std::vector<MapMatch> verified;
  int tried = 0;
  for (const FrameCandidate& c : candidates) {
    MapMatch m = match_frame(c.index, scan, prior, min_inlier_ratio);
    ++tried;
    if (m.verified) {
      verified.push_back(std::move(m));
      if (static_cast<int>(verified.size()) >= config_.fuse_frames) break;
    } else if (!best.attempted || m.icp.inlier_ratio > best.icp.inlier_ratio) {
      best = std::move(m);
    }
  }
  MapMatch out = verified.empty() ? best : combine_matches(verified, prior.guess, config_);
  out.frames_tried = tried;
  return out;
}

namespace {

bool agree(const MapMatch& a, const MapMatch& b, const MapMatcherConfig& c) {
  return translation_distance(a.pose, b.pose) <= c.consistency_translation_m &&
         heading_distance(a.pose, b.pose) <= c.consistency_rotation_rad;
}

}  // namespace

MapMatch combine_matches(const std::vector<MapMatch>& verified, const Pose2& predicted, const MapMatcherConfig& config) {
  if (verified.empty()) return MapMatch{};
  // The member most others agree with (ties: the one explaining more of the scan).
  std::size_t ref = 0;
  int ref_votes = -1;
  for (std::size_t i = 0; i < verified.size(); ++i) {
    int votes = 0;
    for (std::size_t j = 0; j < verified.size(); ++j) votes += j != i && agree(verified[i], verified[j], config);
    if (votes > ref_votes || (votes == ref_votes && verified[i].icp.inlier_ratio > verified[ref].icp.inlier_ratio))
      ref = i, ref_votes = votes;
  }
  MapMatch out = verified[ref];
  const Pose2 origin = out.pose;
  // Mean of the agreeing members about the reference, weighted by the share of the scan
  // each explains. Scalar weights keep the mean between the members: with matrix
  // (inverse covariance) weights, near-degenerate members (a corridor) can place it
  // metres away along the weak direction.
  Eigen::Matrix3d cov_sum = Eigen::Matrix3d::Zero(), frame_sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weight = 0.0;
  int used = 0;
  for (std::size_t j = 0; j < verified.size(); ++j) {
    const MapMatch& m = verified[j];
    if (j != ref && !agree(verified[ref], m, config)) continue;
    const double w = std::max(1e-6, m.icp.inlier_ratio);
    sum += w * Eigen::Vector3d(m.pose.x - origin.x, m.pose.y - origin.y, angle_diff(m.pose.heading, origin.heading));
    weight += w, cov_sum += m.covariance, frame_sum += m.frame_covariance;
    ++used;
  }
  const Eigen::Vector3d d = sum / weight;
  out.pose = Pose2(origin.x + d.x(), origin.y + d.y(), wrap_angle(origin.heading + d.z()));
  out.correction = predicted.between(out.pose);
  out.covariance = cov_sum / used;  // the members share the current scan's noise
  out.frame_covariance = frame_sum / used;
  out.frames_fused = used;
  out.frames_rejected = static_cast<int>(verified.size()) - used;
  return out;
}

MapMatch MapMatcher::match(const ScanPoints& scan, const Pose2& predicted,
                           const Eigen::Matrix3d& predicted_covariance) const {
  return match(scan, candidates(scan, predicted), prior(predicted, predicted_covariance));
}

}  // namespace umbra::localization
