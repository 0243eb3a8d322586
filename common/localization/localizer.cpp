// Yang et al. 2011, section 4: prediction, map matching, UKF fusion and status.
#include "localization/localizer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace umbra::localization {

const char* to_string(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kMatched: return "matched";
    case LocalizationStatus::kOdometry: return "odometry";
    case LocalizationStatus::kLost: return "lost";
  }
  return "lost";
}

double position_sigma(const Eigen::Matrix3d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
}

Localizer::Localizer(const Map& map, const LocalizerConfig& config)
    : config_(config),
      matcher_(std::make_unique<MapMatcher>(map, config.matcher)),
      recovery_(config.recovery),
      mounting_(map.mounting),
      ukf_(config.ukf) {}

void Localizer::initialize(const Pose2& pose, const Eigen::Matrix3d& covariance, const Pose2& odometry) {
  ukf_.reset(pose, covariance);
  last_odometry_ = odometry;
  initialized_ = true;
  searching_ = true;
  since_accepted_ = 0;
  recovery_.reset();
}

void Localizer::predict(const Pose2& odometry) {
  // eq. (5) / (7) on the odometry between the readings of consecutive scans.
  const Pose2 from = last_odometry_;
  last_odometry_ = odometry;
  if (predict_filter(config_.process_model, &ukf_, from, odometry, config_.motion).ok) return;
  // The covariance lost its Cholesky factor: move the mean alone, rebuild the
  // covariance from its diagonal plus the process noise.
  ++stats_.numerical_failures;
  const Pose2 mean = predict_pose(config_.process_model, ukf_.mean(), from, odometry);
  Eigen::Matrix3d cov = ukf_.covariance().diagonal().cwiseAbs().asDiagonal();
  cov += filter::process_noise_in_map(filter::increment_between(from, odometry), config_.motion, ukf_.mean().heading);
  ukf_.reset(mean, cov);
}

bool Localizer::usable(const scan::PreprocessResult& pre) const {
  if (pre.beams == 0) return false;
  const double invalid = static_cast<double>(pre.invalid_beams) / static_cast<double>(pre.beams);
  return invalid <= config_.max_invalid_beam_ratio && static_cast<int>(pre.points.size()) >= config_.min_scan_points;
}

Eigen::Matrix3d Localizer::measurement_noise(const MapMatch& m) const {
  if (m.verified) {
    const double t2 = config_.map_sigma_translation_m * config_.map_sigma_translation_m;
    const Eigen::Matrix3d floor = Eigen::Vector3d(t2, t2, config_.map_sigma_rotation_rad * config_.map_sigma_rotation_rad).asDiagonal();
    // The frames' pose errors are independent: a combination of k frames divides them by k.
    const double k = std::max(1, m.frames_fused);
    return config_.measurement_covariance_scale * m.covariance + (m.frame_covariance + floor) / k;
  }
  const double t2 = config_.untrusted_sigma_m * config_.untrusted_sigma_m;
  return Eigen::Vector3d(t2, t2, config_.untrusted_sigma_rad * config_.untrusted_sigma_rad).asDiagonal();
}

void Localizer::fuse(const MapMatch& m, ScanResult* r) {
  r->frame_id = m.frame_index >= 0 ? static_cast<int>(m.frame_id) : -1;
  r->frames_tried = m.frames_tried;
  r->icp_inliers = m.inliers;
  r->icp_correspondences = m.icp.correspondences;
  r->icp_trust_failures = m.icp.trust_failures;
  r->icp_iterations = m.icp.iterations;
  r->inlier_ratio = m.icp.inlier_ratio;
  r->matched = m.verified;
  if (!m.attempted) return;
  if (m.verified) r->map_match_pose = m.pose, r->map_match_valid = true;
  // eq. (8); an untrusted match enters with a very large noise (section 2), i.e. barely.
  const filter::UkfUpdateResult u = ukf_.update(m.pose, measurement_noise(m));
  if (u.numerical_failure) ++stats_.numerical_failures;
  r->mahalanobis2 = u.mahalanobis2;
  r->gated = m.verified && u.gated;
  r->fused = m.verified && u.accepted;
}

void Localizer::search(const std::vector<FrameCandidate>& candidates, ScanResult* r) {
  const RecoveryAttempt a = recovery_.step(*matcher_, points_, ukf_.mean(), candidates);
  r->searched = a.searched;
  stats_.searches += a.searched;
  if (!a.recovered) return;
  ++stats_.recoveries;
  ukf_.reset(a.match.pose, measurement_noise(a.match));
  r->recovered = r->matched = r->fused = true;
  r->frame_id = static_cast<int>(a.match.frame_id);
  r->frames_tried = 1;
  r->icp_inliers = a.match.inliers;
  r->icp_correspondences = a.match.icp.correspondences;
  r->inlier_ratio = a.match.icp.inlier_ratio;
  r->map_match_pose = a.match.pose;
  r->map_match_valid = true;
}

void Localizer::finish(ScanResult* r) {
  if (r->fused) {
    since_accepted_ = 0;
    searching_ = false;
    recovery_.reset();
  } else {
    ++since_accepted_;
  }
  r->pose = ukf_.mean();
  r->covariance = ukf_.covariance();
  const bool lost = r->outside_map || since_accepted_ >= config_.lost_after_scans ||
                    !(position_sigma(r->covariance) <= config_.lost_sigma_m);
  if (lost) searching_ = true;
  r->status = r->fused ? LocalizationStatus::kMatched : lost ? LocalizationStatus::kLost : LocalizationStatus::kOdometry;
  stats_.matched += r->status == LocalizationStatus::kMatched;
  stats_.odometry += r->status == LocalizationStatus::kOdometry;
  stats_.lost += r->status == LocalizationStatus::kLost;
  stats_.gated += r->gated;
  last_ = *r;
}

ScanResult Localizer::process(const LaserScan& scan, const Pose2& odometry) {
  ScanResult r;
  r.timestamp_s = scan.timestamp_s;
  if (!initialized_) return r;
  if (has_time_ && !(scan.timestamp_s > last_time_s_)) {
    ++stats_.dropped;
    ScanResult same = last_;
    same.timestamp_s = scan.timestamp_s;
    same.dropped = true;
    return same;
  }
  r.initialized = true;
  has_time_ = true;
  last_time_s_ = scan.timestamp_s;
  ++stats_.scans;
  predict(odometry);
  r.predicted = r.map_match_pose = ukf_.mean();

  const scan::PreprocessResult pre = scan::preprocess(scan, mounting_, config_.scan);
  points_ = pre.points;
  points_usable_ = usable(pre);
  r.scan_points = static_cast<int>(points_.size());
  if (!points_usable_) {
    r.scan_skipped = true;
    ++stats_.skipped;
    finish(&r);
    return r;
  }
  const std::vector<FrameCandidate> candidates = matcher_->candidates(points_, r.predicted);
  if (candidates.empty()) {
    r.outside_map = true;
    ++stats_.outside_map;
    finish(&r);
    return r;
  }
  fuse(matcher_->match(points_, candidates, matcher_->prior(r.predicted, ukf_.covariance())), &r);
  if (!r.fused && searching_) search(candidates, &r);
  finish(&r);
  return r;
}

}  // namespace umbra::localization
