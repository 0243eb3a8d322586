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
    case LocalizationStatus::kInitializing: return "initializing";
  }
  return "lost";
}

namespace {

MapWideSearch make_map_wide(const Map& map, const LocalizerConfig& config) {
  const MapWideConfig& c = config.map_wide;
  std::vector<Eigen::Vector2d> centres = map_wide_centres(map, c.centre_spacing_m);
  CentreLooks looks;
  if (c.after_widest_rounds > 0 && c.place_share > 0.0) looks = centre_looks(map, centres, c.window_m, c.place);
  return MapWideSearch(c, config.recovery, std::move(centres), std::move(looks));
}

}  // namespace

Localizer::Localizer(const Map& map, const LocalizerConfig& config)
    : config_(config),
      matcher_(std::make_unique<MapMatcher>(map, config.matcher)),
      cloud_(map, config.recovery.cloud_cell_m),
      recovery_(config.recovery),
      map_wide_(make_map_wide(map, config)),
      heading_search_(config.heading_search, config.recovery),
      mounting_(map.mounting),
      ukf_(config.ukf, config.calibration, config.matcher.unobserved_sigma_m),
      fallback_(ukf_) {
  // The storage of the searches' map grid (the reach of a search, see recovery.cpp).
  const RecoveryConfig& rc = config.recovery;
  grid_.reserve(rc.correlative.max_source_range_m + rc.grid_reserve_window_m + 1.0 + rc.grid_margin_m, rc.correlative);
  const MapWideConfig& mw = config.map_wide;
  if (map_wide_.enabled())
    map_wide_grid_.reserve(mw.correlative.max_source_range_m + mw.window_m + 1.0 + rc.grid_margin_m, mw.correlative);
}

void Localizer::initialize(const Pose2& pose, const Eigen::Matrix3d& covariance, const Pose2& odometry) {
  ukf_.reset(pose, covariance);
  last_odometry_ = odometry;
  initialized_ = true;
  searching_ = true;
  verified_once_ = false;
  probation_left_ = 0;
  since_accepted_ = 0;
  restart_search();
  heading_unknown_ = initial_probation_ = false;
  map_covariance_.setZero();
}

void Localizer::initialize_position(const Eigen::Vector2d& position, double sigma_m, const Pose2& odometry) {
  heading_search_.set_anchor(position, sigma_m, odometry);
  heading_search_.restart();
  heading_search_.prepare(cloud_, &grid_);  // the map grid there: the first scan searches
  initialize(heading_search_.estimate(odometry), heading_search_.covariance(odometry), odometry);
  heading_unknown_ = true;
}

void Localizer::update_position(const Eigen::Vector2d& position, double sigma_m, const Pose2& odometry) {
  if (heading_unknown_) return heading_search_.set_anchor(position, sigma_m, odometry);
  if (!initial_probation_) return;
  // The hit's estimate moved to the fix's odometry reading, against the fix.
  const Pose2 at = ukf_.pose().compose(last_odometry_.between(odometry));
  const Eigen::Matrix3d cov = ukf_.pose_covariance();
  const double sigma = std::sqrt(sigma_m * sigma_m + std::max(cov(0, 0), cov(1, 1)));
  const HeadingSearchConfig& c = config_.heading_search;
  if ((at.translation() - position).norm() <= std::max(c.fix_gate_min_m, c.fix_gate_sigmas * sigma)) return;
  heading_search_.set_anchor(position, sigma_m, odometry);
  back_to_heading_search();
}

void Localizer::back_to_heading_search() {
  ++stats_.heading_rejected;
  heading_unknown_ = true;
  initial_probation_ = false;
  probation_left_ = 0;
  searching_ = true;
  map_covariance_.setZero();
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

Eigen::Matrix3d guard_new_directions(const MapMatch& m, const Eigen::Matrix3d& noise, const Pose2& prediction,
                                     const Eigen::Matrix3d& predicted, const LocalizerConfig& c) {
  if (!m.verified || m.frames_fused >= c.new_direction_min_frames) return noise;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(noise.topLeftCorner<2, 2>());
  if (eig.info() != Eigen::Success) return noise;
  const double unobserved2 = c.matcher.unobserved_sigma_m * c.matcher.unobserved_sigma_m;
  Eigen::Matrix3d out = noise;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d u = eig.eigenvectors().col(k);
    const double variance = eig.eigenvalues()(k);
    if (!(variance < unobserved2)) continue;  // already unconstrained
    const double predicted_sigma = std::sqrt(std::max(0.0, u.dot(predicted.topLeftCorner<2, 2>() * u)));
    if (!(predicted_sigma > c.new_direction_sigma_m)) continue;
    const double moved = std::abs(u.dot(m.pose.translation() - prediction.translation()));
    if (!(moved > c.new_direction_max_sigmas * predicted_sigma)) continue;  // where the prediction expects it
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d.head<2>() = u;
    out += (4.0 * unobserved2 - variance) * d * d.transpose();
  }
  return out;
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
  const Eigen::Matrix3d noise = guard_new_directions(m, measurement_noise(m, config_), ukf_.pose(), ukf_.pose_covariance(), config_);
  const filter::ObservedPose observed = ukf_.observe(m.pose, noise);
  if (!(filter::observed_position_sigma(ukf_.pose_covariance(), observed) <= max_sigma_m)) return;
  const filter::CalibratedUpdateResult u = ukf_.update(observed);
  if (u.numerical_failure) ++stats_.numerical_failures;
  r->mahalanobis2 = u.mahalanobis2;
  r->gated = m.verified && u.gated;
  r->fused = m.verified && u.accepted;
  if (r->fused) scan_observed_ = u.observed, r->observed_dimensions = u.observed.dimensions, map_covariance_ = m.frame_covariance;
}

void Localizer::track(double max_sigma_m, ScanResult* r) {
  const std::vector<FrameCandidate> candidates = matcher_->candidates(points_, r->predicted);
  if (candidates.empty()) {  // not matched; outside the map only when the vehicle is
    r->outside_map = !matcher_->in_map(r->predicted);
    stats_.outside_map += r->outside_map;
    return;
  }
  fuse(matcher_->match(points_, candidates, matcher_->prior(r->predicted, ukf_.pose_covariance())), max_sigma_m, r);
  if (!r->matched && config_.tracking_search.enabled) {
    const TrackingSearchResult t =
        tracking_search(*matcher_, points_, candidates, r->predicted, ukf_.pose_covariance(), config_.tracking_search);
    r->tracking_searched = t.searched;
    r->tracking_found = t.accepted;
    stats_.tracking_searches += t.searched;
    stats_.tracking_hits += r->tracking_found;
    if (r->tracking_found) fuse(t.match, max_sigma_m, r);
  }
  if (probation_left_ == 0) return;
  if (r->fused && r->inlier_ratio >= config_.recovery.min_inlier_ratio) {
    if (--probation_left_ == 0) ++stats_.jumps_confirmed, restart_search(), initial_probation_ = false;
    return;
  }
  if (++probation_misses_ <= config_.probation_max_misses) return;
  r->fused = r->matched = false;
  r->observed_dimensions = 0;
  r->probation_failed = true;
  if (initial_probation_) return back_to_heading_search();
  // Not confirmed: back to the dead-reckoned estimate, and the search goes on.
  ++stats_.jumps_rejected;
  probation_left_ = 0;
  ukf_ = fallback_;
  searching_ = true;
}

// A re-acquisition hit: the scan's match fields.
void Localizer::record(const MapMatch& m, ScanResult* r) {
  r->outside_map = false;
  r->recovered = r->matched = r->fused = true;
  r->frame_id = static_cast<int>(m.frame_id);
  r->frames_tried = m.frames_tried;
  r->icp_inliers = m.inliers;
  r->icp_correspondences = m.icp.correspondences;
  r->icp_trust_failures = m.icp.trust_failures;
  r->icp_iterations = m.icp.iterations;
  r->inlier_ratio = m.icp.inlier_ratio;
  r->map_match_pose = m.pose;
  r->map_match_valid = true;
  map_covariance_ = m.frame_covariance;
}

void Localizer::search_heading(const Pose2& odometry, ScanResult* r) {
  r->searching = r->heading_search = true;
  const HeadingSearchStep s = heading_search_.step(*matcher_, cloud_, &grid_, points_, odometry);
  r->searched = s.searched;
  r->search_window_m = s.window_m;
  r->search_score = s.found ? s.search.score : 0.0;
  r->frames_fused = s.match.frames_fused;
  stats_.searches += s.searched;
  if (!s.recovered) return;
  // A hit: the filter restarts there (calibration too), on probation.
  ++stats_.heading_hits;
  const Eigen::Matrix3d noise = measurement_noise(s.match, config_);
  record(s.match, r);
  ukf_.reset(s.match.pose, noise);
  scan_observed_ = ukf_.observe(s.match.pose, noise);
  r->observed_dimensions = scan_observed_.dimensions;
  heading_unknown_ = false;
  initial_probation_ = true;
  searching_ = false;
  probation_left_ = std::max(1, config_.confirm_scans);
  probation_misses_ = 0;
}

void Localizer::restart_search() {
  recovery_.reset();
  map_wide_.reset();
  map_wide_turns_ = 0;
}

// Once the recovery about the prediction has failed its widest window
// after_widest_rounds times, the searching scans are shared: scan_share of them (half)
// for the map-wide search, the rest, first, for the recovery (a hit of its verified
// first). A vehicle coasting through an unmapped stretch is found about its prediction
// at that much less speed; a kidnapped or long lost one anywhere in the map.
bool Localizer::map_wide_due() {
  if (!map_wide_.enabled() || recovery_.pending() || recovery_.widest_rounds() < config_.map_wide.after_widest_rounds)
    return false;
  return share_turn(&map_wide_turns_, config_.map_wide.scan_share);  // spread over the searching scans
}

RecoveryAttempt Localizer::map_wide_piece(ScanResult* r) {
  const MapWideStep s = map_wide_.step(*matcher_, cloud_, &map_wide_grid_, points_, ukf_.pose());
  r->map_wide = true;
  stats_.map_wide_searches += s.piece.searched;
  RecoveryAttempt a;
  a.built_grid = s.piece.built_grid;
  a.searched = s.piece.searched;
  a.found = s.piece.found;
  a.verified_hit = s.piece.verified_hit;
  a.recovered = s.piece.recovered;
  a.window.window.translation_m = s.piece.window_m;
  a.window.round = -1;
  a.search = s.piece.search;
  a.match = s.piece.match;
  return a;
}

void Localizer::search(ScanResult* r) {
  r->searching = true;
  const RecoveryAttempt a =
      map_wide_due()
          ? map_wide_piece(r)
          : recovery_.step(*matcher_, cloud_, &grid_, points_, matcher_->prior(ukf_.pose(), ukf_.pose_covariance()));
  r->searched = a.searched;
  r->search_window_m = a.window.window.translation_m;
  r->search_score = a.search.found ? a.search.score : 0.0;
  r->frames_fused = a.match.frames_fused;
  stats_.searches += a.searched;
  if (!a.recovered) {
    if (!r->outside_map) {
      r->outside_map = !matcher_->in_map(r->predicted) && matcher_->candidates(points_, r->predicted).empty();
      stats_.outside_map += r->outside_map;
    }
    return;
  }
  ++stats_.recoveries;
  stats_.map_wide_recoveries += r->map_wide;
  const Eigen::Matrix3d noise = measurement_noise(a.match, config_);
  record(a.match, r);
  searching_ = false;
  // Explained by the prediction's uncertainty: an ordinary update. Else a jump. A
  // map-wide hit beyond the recovery's widest window about the prediction is always a
  // jump, on the longer probation: it was not looked for about the prediction, whose
  // gate (wide after a long coast) says nothing of it. Inside that window it is what the
  // recovery could have found, and is taken as the recovery's hits are.
  const bool beyond_recovery =
      r->map_wide && translation_distance(a.match.pose, ukf_.pose()) > config_.recovery.max_translation_m;
  if (!beyond_recovery) {
    const filter::CalibratedUpdateResult u = ukf_.update(a.match.pose, noise);
    r->mahalanobis2 = u.mahalanobis2;
    r->observed_dimensions = u.observed.dimensions;
    if (u.accepted) {
      scan_observed_ = u.observed;
      restart_search();
      return;
    }
  }
  // A jump: the pose restarts at the match, the odometry calibration is kept.
  fallback_ = ukf_;
  ukf_.reset_pose(a.match.pose, noise);
  scan_observed_ = ukf_.observe(a.match.pose, noise);
  r->observed_dimensions = scan_observed_.dimensions;
  probation_left_ = std::max(1, beyond_recovery ? config_.map_wide.confirm_scans : config_.confirm_scans);
  probation_misses_ = 0;
}

void Localizer::finish(const Pose2& odometry, ScanResult* r) {
  since_accepted_ = r->fused ? 0 : since_accepted_ + 1;
  if (!heading_unknown_) finish_tracking(r);
  if (heading_unknown_) {  // no heading yet (or a hit just undone): the anchor's position
    r->pose = heading_search_.estimate(odometry);
    r->covariance = heading_search_.covariance(odometry);
    r->calibration = ukf_.calibration();
    r->constrained_sigma_m = std::sqrt(r->covariance(0, 0));
    r->observed_dimensions = 0;
    r->fused = r->matched = false;
    r->on_probation = false;
    r->status = LocalizationStatus::kInitializing;
  }
  stats_.matched += r->status == LocalizationStatus::kMatched;
  stats_.odometry += r->status == LocalizationStatus::kOdometry;
  stats_.lost += r->status == LocalizationStatus::kLost;
  stats_.initializing += r->status == LocalizationStatus::kInitializing;
  stats_.gated += r->gated;
  last_ = *r;
}

void Localizer::finish_tracking(ScanResult* r) {
  // The position sigma without the directions this scan's fused match left unconstrained
  // (all of it when nothing was fused).
  const double sigma =
      filter::observed_position_sigma(ukf_.pose_covariance(), r->fused ? scan_observed_ : filter::ObservedPose{});
  const bool lost =
      r->outside_map || since_accepted_ >= config_.lost_after_scans || !(sigma <= config_.lost_sigma_m);
  if (lost && !searching_ && initial_probation_) {  // lost before a heading hit was confirmed
    r->probation_failed = true;
    return back_to_heading_search();
  }
  if (lost && !searching_) {
    searching_ = true;
    if (probation_left_ > 0) {  // lost while a jump was still unconfirmed: undo the jump
      ukf_ = fallback_;
      probation_left_ = 0;
      ++stats_.jumps_rejected;
      r->probation_failed = true;
      r->fused = r->matched = false;
    }
    restart_search();
  }
  r->on_probation = probation_left_ > 0;
  r->pose = ukf_.pose();
  // The filter's covariance is relative to the map; the map frame's own error adds.
  r->covariance = ukf_.pose_covariance() + map_covariance_;
  r->calibration = ukf_.calibration();
  r->constrained_sigma_m = sigma;
  if (!r->fused) r->observed_dimensions = 0;
  const bool matched = r->fused && !r->on_probation;
  verified_once_ = verified_once_ || matched;
  r->status = matched             ? LocalizationStatus::kMatched
              : initial_probation_ ? LocalizationStatus::kInitializing
              : lost               ? LocalizationStatus::kLost
                                   : LocalizationStatus::kOdometry;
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
  if (heading_unknown_) last_odometry_ = odometry;  // nothing to predict without a heading
  else predict(odometry);
  r.predicted = r.map_match_pose = heading_unknown_ ? heading_search_.estimate(odometry) : ukf_.pose();

  const scan::PreprocessResult pre = scan::preprocess(scan, mounting_, config_.scan);
  points_ = pre.points;
  points_usable_ = usable(pre);
  r.scan_points = static_cast<int>(points_.size());
  if (!points_usable_) {
    r.scan_skipped = true;
    ++stats_.skipped;
  } else if (heading_unknown_) {
    search_heading(odometry, &r);
  } else if (searching_) {
    // Tracking ICP first, fused only where the prediction is good enough for its prior:
    // the filter's sigma across the directions the match constrains within lost_sigma_m.
    if (verified_once_) {
      track(config_.lost_sigma_m, &r);
      if (r.fused) searching_ = false, restart_search();
    }
    if (!r.fused) search(&r);
  } else {
    track(std::numeric_limits<double>::infinity(), &r);
  }
  finish(odometry, &r);
  return r;
}

}  // namespace umbra::localization
