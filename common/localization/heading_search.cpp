#include "localization/heading_search.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace umbra::localization {

HeadingSearch::HeadingSearch(const HeadingSearchConfig& config, const RecoveryConfig& recovery)
    : config_(config), recovery_(recovery) {
  const double half = std::max(1e-3, config_.part_half_width_rad);
  parts_ = std::max(1, static_cast<int>(std::ceil(kPi / half - 1e-9)));
}

void HeadingSearch::set_anchor(const Eigen::Vector2d& position, double sigma_m, const Pose2& odometry) {
  position_ = position;
  sigma_m_ = sigma_m;
  odometry_ = odometry;
}

double HeadingSearch::part_heading(int k) const {
  const double half = kPi / parts_;
  return wrap_angle(-kPi + (2.0 * k + 1.0) * half);
}

HeadingSearchStep HeadingSearch::step(const MapMatcher& matcher, const MapCloud& cloud, SearchGrid* grid,
                                      const ScanPoints& scan, const Pose2& odometry) {
  HeadingSearchStep s;
  if (scan.empty()) return s;
  if (pending_) {  // last scan's hit, moved by the odometry since, verified with this scan
    pending_ = false;
    s.part = pending_part_;
    s.window_m = pending_window_m_;
    s.search = pending_search_;
    s.found = s.verified_hit = true;
    const Pose2 guess = pending_search_.pose.compose(pending_odometry_.between(odometry));
    s.match = verify_hit(matcher, scan, guess, recovery_, &s.recovered, config_.bounded_covariance);
    return s;
  }
  // The next slice of the part (a part whose search would score more top-level
  // candidates than max_candidates_per_scan is searched in slices on successive scans).
  const Pose2 since = odometry_.between(odometry);
  const double lever = std::hypot(since.x, since.y);
  if (slice_ == 0) part_slices_ = slices(lever);
  const double part_half = kPi / parts_;
  const double half = part_half / part_slices_;
  const double heading = part_heading(next_) - part_half + (2.0 * slice_ + 1.0) * half;
  // The robot at the anchor with the slice's heading, moved by the odometry since.
  const Pose2 centre = Pose2(position_.x(), position_.y(), wrap_angle(heading)).compose(since);
  s.window_m = window_m(lever, half);
  // The map the search needs: as far as the source reaches about the robot, plus the
  // window; its grid is this scan's work when the kept one does not cover it (near the
  // anchor one grid serves every part).
  const double reach = recovery_.correlative.max_source_range_m + s.window_m + 1.0;
  const double kept_reach = std::min(reach, recovery_.grid_min_source_reach_m + s.window_m + 1.0);
  const bool build = !grid->covers(centre.translation(), kept_reach);
  if (build) grid->build(cloud, centre.translation(), reach, config_.grid_margin_m, recovery_.correlative);
  s.built_grid = build;
  const bool searchable = static_cast<int>(grid->points()) >= recovery_.min_reference_points;
  if (build && searchable) return s;  // searched on the next scan
  s.part = next_;
  const bool last_slice = ++slice_ >= part_slices_;
  if (last_slice) slice_ = 0, next_ = (next_ + 1) % parts_, ++parts_done_;
  if (!searchable) return s;
  s.searched = true;
  s.search = registration::correlative_match(grid->grid(), scan, centre, {s.window_m, half}, recovery_.correlative);
  if (config_.best_of_part) {  // the part's best slice, verified after its last slice
    // Every slice's best (an ambiguous one's too) and runner-up are the part's
    // candidates; the best of those that are no match of their own is the part's.
    if (s.search.found || s.search.ambiguous) part_candidates_.push_back({s.search.score, s.search.pose, odometry});
    if (s.search.ambiguous) part_candidates_.push_back({s.search.runner_up_score, s.search.runner_up, odometry});
    if (s.search.found && (!part_best_.found || s.search.score > part_best_.score))
      part_best_ = s.search, part_best_odometry_ = odometry, part_best_window_m_ = s.window_m;
    s.found = part_best_.found;
    if (!last_slice || !part_best_.found) {
      if (last_slice) part_candidates_.clear();
      return s;
    }
    const bool ambiguous = part_ambiguous();
    if (!ambiguous) hold(part_best_, part_best_odometry_, s.part, part_best_window_m_);
    s.found = !ambiguous;
    s.search.ambiguous = s.search.ambiguous || ambiguous;
    part_best_ = {};
    part_candidates_.clear();
    return s;
  }
  if (!s.search.found) return s;
  s.found = true;
  if (s.search.evaluated <= static_cast<long>(recovery_.verify_at_once_max_evaluations)) {  // a cheap search: verified at once
    s.verified_hit = true;
    s.match = verify_hit(matcher, scan, s.search.pose, recovery_, &s.recovered, config_.bounded_covariance);
    return s;
  }
  // The hit is refined and verified on the next scan (this one has done its search).
  hold(s.search, odometry, s.part, s.window_m);
  return s;
}

bool HeadingSearch::part_ambiguous() const {
  const registration::CorrelativeConfig& c = recovery_.correlative;
  if (!(c.distinct_ratio > 0.0)) return false;
  for (const PartCandidate& k : part_candidates_) {
    if (k.score < c.distinct_ratio * part_best_.score) continue;
    // Moved to the best's scan by the odometry between (the slices are searched on
    // successive scans); the same place seen by two slices (their edges overlap) is no rival.
    const Pose2 at = k.pose.compose(k.odometry.between(part_best_odometry_));
    if (translation_distance(at, part_best_.pose) > c.distinct_m || heading_distance(at, part_best_.pose) > c.distinct_rad)
      return true;
  }
  return false;
}

void HeadingSearch::hold(const registration::CorrelativeResult& search, const Pose2& odometry, int part,
                         double window_m) {
  pending_ = true;
  pending_search_ = search;
  pending_odometry_ = odometry;
  pending_part_ = part;
  pending_window_m_ = window_m;
}

void HeadingSearch::prepare(const MapCloud& cloud, SearchGrid* grid) const {
  const double reach = recovery_.correlative.max_source_range_m + window_m(0.0, kPi / parts_) + 1.0;
  if (!grid->covers(position_, reach))
    grid->build(cloud, position_, reach, config_.grid_margin_m, recovery_.correlative);
}

double HeadingSearch::window_m(double lever_m, double half_rad) const {
  return std::clamp(config_.position_sigmas * sigma_m_ + lever_m * half_rad, config_.min_translation_m,
                    config_.max_translation_m);
}

double HeadingSearch::top_candidates(double lever_m, double half_rad) const {
  // The search's rotation step (registration/correlative_matcher.cpp) at the source's
  // farthest reach, its top-level block of cells.
  const registration::CorrelativeConfig& c = recovery_.correlative;
  const double r = std::max(c.max_source_range_m, 2.0 * c.resolution_m);
  const double step = std::acos(std::clamp(1.0 - 0.5 * c.resolution_m * c.resolution_m / (r * r), -1.0, 1.0));
  const double block = static_cast<double>(1 << std::max(0, c.levels - 1));
  const double cells = std::ceil(window_m(lever_m, half_rad) / c.resolution_m);
  const double per_rotation = std::pow(std::floor(2.0 * cells / block) + 1.0, 2);
  return (2.0 * std::ceil(half_rad / step) + 1.0) * per_rotation;
}

int HeadingSearch::slices(double lever_m) const {
  const double part_half = kPi / parts_;
  int n = 1;
  while (n < 64 && top_candidates(lever_m, part_half / n) > config_.max_candidates_per_scan) ++n;
  return n;
}

void HeadingSearch::set_heading_guess(double offset_rad) {
  if (!has_guess_) {  // the part holding the guessed heading at the anchor goes first
    const double at_anchor = wrap_angle(odometry_.heading + offset_rad);
    next_ = std::clamp(static_cast<int>(std::floor((at_anchor + kPi) / (2.0 * kPi / parts_))), 0, parts_ - 1);
    slice_ = 0;
  }
  has_guess_ = true;
  guess_offset_rad_ = offset_rad;
}

Pose2 HeadingSearch::estimate(const Pose2& odometry) const {
  if (!has_guess_) return Pose2(position_.x(), position_.y(), odometry.heading);
  // With a guess, the anchor with the guessed heading moved by the odometry since.
  const Pose2 anchor(position_.x(), position_.y(), wrap_angle(odometry_.heading + guess_offset_rad_));
  return anchor.compose(odometry_.between(odometry));
}

Eigen::Matrix3d HeadingSearch::covariance(const Pose2& odometry) const {
  const Pose2 since = odometry_.between(odometry);
  const double sigma = sigma_m_ + std::hypot(since.x, since.y);
  const double h = config_.unknown_heading_sigma_rad;
  return Eigen::Vector3d(sigma * sigma, sigma * sigma, h * h).asDiagonal();
}

}  // namespace umbra::localization
