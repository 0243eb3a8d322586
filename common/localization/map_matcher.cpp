// Yang et al. 2011, section 4.2 (eq. (6)).
#include "localization/map_matcher.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "filter/pose_measurement.hpp"

namespace umbra::localization {

Eigen::Matrix3d covariance_in_parent(const Pose2& frame, const Eigen::Matrix3d& covariance) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G.topLeftCorner<2, 2>() = frame.rotation();
  const Eigen::Matrix3d c = G * covariance * G.transpose();
  return 0.5 * (c + c.transpose());
}

registration::IcpConfig per_scan_icp_config() {
  registration::IcpConfig c;
  c.convergence_translation_m = 5e-4;
  c.convergence_rotation_rad = 5e-5;
  return c;
}

MapMatcher::MapMatcher(const Map& map, const MapMatcherConfig& config) : config_(config), index_(map.frames) {
  references_.reserve(map.frames.size());
  poses_.reserve(map.frames.size());
  ids_.reserve(map.frames.size());
  covariances_.reserve(map.frames.size());
  for (std::size_t i = 0; i < map.frames.size(); ++i) {
    const MapFrame& f = map.frames[i];
    references_.emplace_back(submap_scan(map, i, config.submap));
    poses_.push_back(f.pose);
    covariances_.push_back(f.covariance);
    ids_.push_back(f.id);
    points_ += references_.back().scan().size();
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
  return match(scan, candidates, prior, config_.min_inlier_ratio, config_.fuse_frames);
}

MapMatch MapMatcher::match(const ScanPoints& scan, const std::vector<FrameCandidate>& candidates,
                           const registration::IcpPrior& prior, double min_inlier_ratio, int fuse_frames) const {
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
      if (static_cast<int>(verified.size()) >= fuse_frames) break;
    } else if (!best.attempted || m.icp.inlier_ratio > best.icp.inlier_ratio) {
      best = std::move(m);
    }
  }
  MapMatch out = verified.empty() ? best : combine_matches(verified, prior.guess, config_);
  out.frames_tried = tried;
  return out;
}

namespace {

// The difference b - a (heading scaled as in filter/pose_measurement.hpp) without its
// components along the directions either member leaves unconstrained.
Eigen::Vector3d constrained_difference(const filter::ObservedPose& a, const filter::ObservedPose& b) {
  Eigen::Vector3d d(b.pose.x - a.pose.x, b.pose.y - a.pose.y,
                    filter::kHeadingLeverM * angle_diff(b.pose.heading, a.pose.heading));
  // Gram-Schmidt over the left-out directions of both, removing each from d.
  Eigen::Matrix3d basis = Eigen::Matrix3d::Zero();
  int n = 0;
  for (const filter::ObservedPose* o : {&a, &b}) {
    for (int k = o->dimensions; k < 3 && n < 3; ++k) {
      Eigen::Vector3d u = o->directions.row(k).transpose();
      for (int j = 0; j < n; ++j) u -= u.dot(basis.col(j)) * basis.col(j);
      if (u.norm() < 1e-6) continue;
      basis.col(n) = u.normalized();
      d -= d.dot(basis.col(n)) * basis.col(n);
      ++n;
    }
  }
  return d;
}

bool agree(const filter::ObservedPose& a, const filter::ObservedPose& b, const MapMatcherConfig& c) {
  const Eigen::Vector3d d = constrained_difference(a, b);
  return d.head<2>().norm() <= c.consistency_translation_m &&
         std::abs(d.z()) / filter::kHeadingLeverM <= c.consistency_rotation_rad;
}

}  // namespace

MapMatch combine_matches(const std::vector<MapMatch>& verified, const Pose2& predicted, const MapMatcherConfig& config) {
  if (verified.empty()) return MapMatch{};
  std::vector<filter::ObservedPose> observed;
  for (const MapMatch& m : verified)
    observed.push_back(filter::observed_part(m.pose, m.covariance, config.unobserved_sigma_m));
  // The member most others agree with (ties: the one explaining more of the scan).
  std::size_t ref = 0;
  int ref_votes = -1;
  for (std::size_t i = 0; i < verified.size(); ++i) {
    int votes = 0;
    for (std::size_t j = 0; j < verified.size(); ++j) votes += j != i && agree(observed[i], observed[j], config);
    if (votes > ref_votes || (votes == ref_votes && verified[i].icp.inlier_ratio > verified[ref].icp.inlier_ratio))
      ref = i, ref_votes = votes;
  }
  MapMatch out = verified[ref];
  const Pose2 origin = out.pose;
  // Mean of the agreeing members about the reference, weighted by the share of the scan
  // each explains. Scalar weights keep the mean between the members: with matrix
  // (inverse covariance) weights, near-degenerate members (a corridor) can place it
  // metres away along the weak direction. The covariances are averaged with the same
  // weights: where one member leaves a direction unconstrained the combination does too
  // (a single member barely constraining a tunnel's axis where the others see nothing
  // is not believed over them).
  Eigen::Matrix3d cov_sum = Eigen::Matrix3d::Zero(), frame_sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weight = 0.0;
  int used = 0;
  for (std::size_t j = 0; j < verified.size(); ++j) {
    const MapMatch& m = verified[j];
    if (j != ref && !agree(observed[ref], observed[j], config)) continue;
    const double w = std::max(1e-6, m.icp.inlier_ratio);
    sum += w * Eigen::Vector3d(m.pose.x - origin.x, m.pose.y - origin.y, angle_diff(m.pose.heading, origin.heading));
    weight += w, cov_sum += w * m.covariance, frame_sum += w * m.frame_covariance;
    ++used;
  }
  const Eigen::Vector3d d = sum / weight;
  out.pose = Pose2(origin.x + d.x(), origin.y + d.y(), wrap_angle(origin.heading + d.z()));
  out.correction = predicted.between(out.pose);
  out.covariance = cov_sum / weight;  // the members share the current scan's noise
  out.frame_covariance = frame_sum / weight;
  out.frames_fused = used;
  out.frames_rejected = static_cast<int>(verified.size()) - used;
  return out;
}

MapMatch MapMatcher::match(const ScanPoints& scan, const Pose2& predicted,
                           const Eigen::Matrix3d& predicted_covariance) const {
  return match(scan, candidates(scan, predicted), prior(predicted, predicted_covariance));
}

}  // namespace umbra::localization
