#include "localization/recovery.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::localization {

std::vector<RecoveryWindow> recovery_schedule(const RecoveryConfig& c) {
  std::vector<RecoveryWindow> out;
  const double growth = std::max(1.0 + 1e-9, c.growth);
  double t = std::max(1e-3, std::min(c.start_translation_m, c.max_translation_m));
  double r = std::max(1e-4, std::min(c.start_rotation_rad, c.max_rotation_rad));
  const double part_max = std::max(1e-4, c.max_rotation_per_search_rad);
  for (int round = 0; round < 64; ++round) {
    // [-r, r] in `parts` equal parts of half-width r / parts, nearest the prediction first.
    const int parts = std::max(1, static_cast<int>(std::ceil(r / part_max - 1e-9)));
    const double half = r / parts;
    std::vector<double> centres;
    for (int i = 0; i < parts; ++i) centres.push_back(-r + (2.0 * i + 1.0) * half);
    std::stable_sort(centres.begin(), centres.end(),
                     [](double a, double b) { return std::abs(a) < std::abs(b); });
    for (double centre : centres) out.push_back({{t, half}, centre, round});
    if (t >= c.max_translation_m && r >= c.max_rotation_rad) break;
    t = std::min(c.max_translation_m, t * growth);
    r = std::min(c.max_rotation_rad, r * growth);
  }
  return out;
}

Recovery::Recovery(const RecoveryConfig& config) : config_(config), schedule_(recovery_schedule(config)) {
  const int last = schedule_.back().round;
  while (last_round_begin_ < schedule_.size() && schedule_[last_round_begin_].round != last) ++last_round_begin_;
}

Pose2 search_centre(const Pose2& anchor, const Pose2& predicted, double offset_rad) {
  const Pose2 turned(anchor.x, anchor.y, wrap_angle(anchor.heading + offset_rad));
  return turned.compose(anchor.between(predicted));
}

namespace {

// Constrained in every direction (a corridor leaves the position along it open).
bool constrained(const MapMatch& m, const RecoveryConfig& c) {
  const Eigen::Matrix3d& cov = m.covariance;
  return !m.icp.degenerate && std::sqrt(std::max(cov(0, 0), cov(1, 1))) <= c.max_sigma_translation_m &&
         std::sqrt(cov(2, 2)) <= c.max_sigma_rotation_rad;
}

}  // namespace

// ICP against the frames nearest the hit, and the re-acquisition tests.
MapMatch verify_hit(const MapMatcher& matcher, const ScanPoints& scan, const Pose2& guess, const RecoveryConfig& c,
                    bool* recovered, bool bounded_covariance) {
  registration::IcpPrior prior;
  prior.guess = guess;
  prior.sigma_translation_m = c.refine_sigma_translation_m;
  prior.sigma_rotation_rad = c.refine_sigma_rotation_rad;
  return verify_hit(matcher, scan, prior, c, recovered, bounded_covariance);
}

MapMatch verify_hit(const MapMatcher& matcher, const ScanPoints& scan, const registration::IcpPrior& prior,
                    const RecoveryConfig& c, bool* recovered, bool bounded_covariance) {
  const std::vector<FrameCandidate> candidates = matcher.candidates(scan, prior.guess);
  MapMatch m = matcher.match(scan, candidates, prior, c.min_inlier_ratio,
                             std::max(matcher.config().fuse_frames, c.min_agreeing_frames));
  const int needed = std::min<int>(c.min_agreeing_frames, static_cast<int>(candidates.size()));
  *recovered = m.verified && m.frames_fused >= needed && !m.icp.degenerate && (!bounded_covariance || constrained(m, c));
  return m;
}

RecoveryAttempt Recovery::step(const MapMatcher& matcher, const MapCloud& cloud, SearchGrid* grid,
                               const ScanPoints& scan, const registration::IcpPrior& prediction) {
  const Pose2& predicted = prediction.guess;
  RecoveryAttempt a;
  if (scan.empty()) return a;
  if (pending_) {  // last scan's hit, moved by the odometry (the prediction) since, verified with this scan
    pending_ = false;
    a.window = pending_window_;
    a.search = pending_search_;
    a.found = a.verified_hit = true;
    a.match = verify_hit(matcher, scan, pending_search_.pose.compose(pending_predicted_.between(predicted)), config_,
                         &a.recovered);
    return a;
  }
  if (!has_anchor_ || translation_distance(anchor_, predicted) > config_.reanchor_distance_m)
    anchor_ = predicted, has_anchor_ = true;
  if (!probed_ && config_.probe_prediction) {  // a new search: the prediction itself first
    probed_ = true;
    a.found = a.verified_hit = true;
    a.search.pose = predicted;
    a.match = verify_hit(matcher, scan, prediction, config_, &a.recovered);
    return a;
  }
  a.window = schedule_[next_];
  const double lever = translation_distance(anchor_, predicted);
  a.window.window.translation_m =
      std::min(config_.max_window_m, a.window.window.translation_m + lever * a.window.window.rotation_rad);
  // The map around the prediction: as far as the source reaches, plus the window; its
  // grid is this scan's work when the kept one does not cover it.
  const double reach = config_.correlative.max_source_range_m + a.window.window.translation_m + 1.0;
  const Pose2 centre = search_centre(anchor_, predicted, a.window.heading_offset_rad);
  const double kept_reach = std::min(reach, config_.grid_min_source_reach_m + a.window.window.translation_m + 1.0);
  const bool build = !grid->covers(centre.translation(), kept_reach);
  if (build) grid->build(cloud, centre.translation(), reach, config_.grid_margin_m, config_.correlative);
  a.built_grid = build;
  const bool searchable = static_cast<int>(grid->points()) >= config_.min_reference_points;
  if (build && searchable) return a;  // searched on the next scan
  if (++next_ >= schedule_.size()) next_ = last_round_begin_, ++widest_rounds_;
  if (!searchable) return a;
  a.searched = true;
  a.search = registration::correlative_match(grid->grid(), scan, centre, a.window.window, config_.correlative);
  if (!a.search.found) return a;
  a.found = true;
  if (a.search.evaluated <= static_cast<long>(config_.verify_at_once_max_evaluations)) {  // a cheap search: verified at once
    a.verified_hit = true;
    a.match = verify_hit(matcher, scan, a.search.pose, config_, &a.recovered);
    return a;
  }
  // The hit is refined and verified on the next scan (this one has done its search).
  pending_ = true;
  pending_search_ = a.search;
  pending_predicted_ = predicted;
  pending_window_ = a.window;
  return a;
}

}  // namespace umbra::localization
