// Yang et al. 2011, section 4: prediction, map matching, UKF fusion and status.
#include "localization/localizer.hpp"

#include <algorithm>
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

Localizer::Localizer(const Map& map, const LocalizerConfig& config)
    : config_(config),
      matcher_(std::make_unique<MapMatcher>(map, config.matcher)),
      cloud_(map, config.recovery.cloud_cell_m),
      recovery_(config.recovery),
      mounting_(map.mounting),
      ukf_(config.ukf, config.calibration, config.matcher.unobserved_sigma_m),
      fallback_(ukf_) {}

void Localizer::initialize(const Pose2& pose, const Eigen::Matrix3d& covariance, const Pose2& odometry) {
  ukf_.reset(pose, covariance);
  last_odometry_ = odometry;
  initialized_ = true;
  searching_ = true;
  verified_once_ = false;
  probation_left_ = 0;
  since_accepted_ = 0;
  recovery_.reset();
}

void Localizer::predict(const Pose2& odometry) {
  // eq. (5) / (7) on the odometry between the readings of consecutive scans.
  const Pose2 from = last_odometry_;
  last_odometry_ = odometry;
  // A covariance without a Cholesky factor: the filter moved the mean alone and rebuilt
  // the covariance from its diagonal plus the process noise.
  if (probation_left_ > 0 && !predict_filter(config_.process_model, &fallback_, from, odometry, config_.motion).ok)
    ++stats_.numerical_failures;
  if (!predict_filter(config_.process_model, &ukf_, from, odometry, config_.motion).ok) ++stats_.numerical_failures;
}

bool Localizer::usable(const scan::PreprocessResult& pre) const {
  if (pre.beams == 0) return false;
  const double invalid = static_cast<double>(pre.invalid_beams) / static_cast<double>(pre.beams);
  return invalid <= config_.max_invalid_beam_ratio && static_cast<int>(pre.points.size()) >= config_.min_scan_points;
}

Eigen::Matrix3d measurement_noise(const MapMatch& m, const LocalizerConfig& c) {
  if (m.verified) {
    const double t2 = c.map_sigma_translation_m * c.map_sigma_translation_m;
    const double r2 = c.map_sigma_rotation_rad * c.map_sigma_rotation_rad;
    const Eigen::Matrix3d floor = Eigen::Vector3d(t2, t2, r2).asDiagonal();
    // Not divided by the number of frames combined: neighbouring frames of a map share
    // most of their pose error (one drift between the same anchors), so averaging them
    // does not average it out.
    return c.measurement_covariance_scale * m.covariance + m.frame_covariance + floor;
  }
  const double t2 = c.untrusted_sigma_m * c.untrusted_sigma_m;
  return Eigen::Vector3d(t2, t2, c.untrusted_sigma_rad * c.untrusted_sigma_rad).asDiagonal();
}

void Localizer::fuse(const MapMatch& m, double max_sigma_m, ScanResult* r) {
  r->frame_id = m.frame_index >= 0 ? static_cast<int>(m.frame_id) : -1;
  r->frames_tried = m.frames_tried;
  r->frames_fused = m.frames_fused;
  r->icp_inliers = m.inliers;
  r->icp_correspondences = m.icp.correspondences;
  r->icp_trust_failures = m.icp.trust_failures;
  r->icp_iterations = m.icp.iterations;
  r->inlier_ratio = m.icp.inlier_ratio;
  r->matched = m.verified;
  if (!m.attempted) return;
  if (m.verified) r->map_match_pose = m.pose, r->map_match_valid = true;
  // eq. (8) in the directions the match constrains; an untrusted match has a very large
  // noise (section 2) in every direction, so nothing of it is fused.
  const filter::ObservedPose observed = ukf_.observe(m.pose, measurement_noise(m, config_));
  if (!(filter::observed_position_sigma(ukf_.pose_covariance(), observed) <= max_sigma_m)) return;
  const filter::CalibratedUpdateResult u = ukf_.update(observed);
  if (u.numerical_failure) ++stats_.numerical_failures;
  r->mahalanobis2 = u.mahalanobis2;
  r->gated = m.verified && u.gated;
  r->fused = m.verified && u.accepted;
  if (r->fused) scan_observed_ = u.observed, r->observed_dimensions = u.observed.dimensions;
}

void Localizer::track(double max_sigma_m, ScanResult* r) {
  const std::vector<FrameCandidate> candidates = matcher_->candidates(points_, r->predicted);
  if (candidates.empty()) {
    r->outside_map = true;
    ++stats_.outside_map;
    return;
  }
  fuse(matcher_->match(points_, candidates, matcher_->prior(r->predicted, ukf_.pose_covariance())), max_sigma_m, r);
  if (probation_left_ == 0) return;
  if (r->fused && r->inlier_ratio >= config_.recovery.min_inlier_ratio) {
    if (--probation_left_ == 0) ++stats_.jumps_confirmed, recovery_.reset();
    return;
  }
  if (++probation_misses_ <= config_.probation_max_misses) return;
  // Not confirmed: back to the dead-reckoned estimate, and the search goes on.
  ++stats_.jumps_rejected;
  probation_left_ = 0;
  ukf_ = fallback_;
  searching_ = true;
  r->fused = r->matched = false;
  r->observed_dimensions = 0;
  r->probation_failed = true;
}

void Localizer::search(ScanResult* r) {
  r->searching = true;
  const RecoveryAttempt a = recovery_.step(*matcher_, cloud_, points_, ukf_.pose());
  r->searched = a.searched;
  r->search_window_m = a.window.window.translation_m;
  r->search_score = a.search.found ? a.search.score : 0.0;
  r->frames_fused = a.match.frames_fused;
  stats_.searches += a.searched;
  if (!a.recovered) {
    if (!r->outside_map) {
      r->outside_map = matcher_->candidates(points_, r->predicted).empty();
      stats_.outside_map += r->outside_map;
    }
    return;
  }
  ++stats_.recoveries;
  r->outside_map = false;
  const Eigen::Matrix3d noise = measurement_noise(a.match, config_);
  r->recovered = r->matched = r->fused = true;
  r->frame_id = static_cast<int>(a.match.frame_id);
  r->frames_tried = a.match.frames_tried;
  r->icp_inliers = a.match.inliers;
  r->icp_correspondences = a.match.icp.correspondences;
  r->icp_trust_failures = a.match.icp.trust_failures;
  r->icp_iterations = a.match.icp.iterations;
  r->inlier_ratio = a.match.icp.inlier_ratio;
  r->map_match_pose = a.match.pose;
  r->map_match_valid = true;
  searching_ = false;
  // Explained by the prediction's uncertainty: an ordinary update. Else a jump.
  const filter::CalibratedUpdateResult u = ukf_.update(a.match.pose, noise);
  r->mahalanobis2 = u.mahalanobis2;
  r->observed_dimensions = u.observed.dimensions;
  if (u.accepted) {
    scan_observed_ = u.observed;
    recovery_.reset();
    return;
  }
  // A jump: the pose restarts at the match, the odometry calibration is kept.
  fallback_ = ukf_;
  ukf_.reset_pose(a.match.pose, noise);
  scan_observed_ = ukf_.observe(a.match.pose, noise);
  probation_left_ = std::max(1, config_.confirm_scans);
  probation_misses_ = 0;
}

void Localizer::finish(ScanResult* r) {
  since_accepted_ = r->fused ? 0 : since_accepted_ + 1;
  // The position sigma without the directions this scan's fused match left unconstrained
  // (all of it when nothing was fused).
  const double sigma =
      filter::observed_position_sigma(ukf_.pose_covariance(), r->fused ? scan_observed_ : filter::ObservedPose{});
  const bool lost =
      r->outside_map || since_accepted_ >= config_.lost_after_scans || !(sigma <= config_.lost_sigma_m);
  if (lost && !searching_) {
    searching_ = true;
    if (probation_left_ > 0) {  // lost while a jump was still unconfirmed: undo the jump
      ukf_ = fallback_;
      probation_left_ = 0;
      ++stats_.jumps_rejected;
      r->probation_failed = true;
      r->fused = r->matched = false;
    }
    recovery_.reset();
  }
  r->on_probation = probation_left_ > 0;
  r->pose = ukf_.pose();
  r->covariance = ukf_.pose_covariance();
  r->calibration = ukf_.calibration();
  r->constrained_sigma_m = sigma;
  if (!r->fused) r->observed_dimensions = 0;
  const bool matched = r->fused && !r->on_probation;
  verified_once_ = verified_once_ || matched;
  r->status = matched ? LocalizationStatus::kMatched : lost ? LocalizationStatus::kLost : LocalizationStatus::kOdometry;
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
  r.predicted = r.map_match_pose = ukf_.pose();

  const scan::PreprocessResult pre = scan::preprocess(scan, mounting_, config_.scan);
  points_ = pre.points;
  points_usable_ = usable(pre);
  r.scan_points = static_cast<int>(points_.size());
  if (!points_usable_) {
    r.scan_skipped = true;
    ++stats_.skipped;
  } else if (searching_) {
    // Tracking ICP first, fused only where the prediction is good enough for its prior:
    // the filter's sigma across the directions the match constrains within lost_sigma_m.
    if (verified_once_) {
      track(config_.lost_sigma_m, &r);
      if (r.fused) searching_ = false, recovery_.reset();
    }
    if (!r.fused) search(&r);
  } else {
    track(std::numeric_limits<double>::infinity(), &r);
  }
  finish(&r);
  return r;
}

}  // namespace umbra::localization
