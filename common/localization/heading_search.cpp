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
  const double half = kPi / parts_;
  // The robot at the anchor with the part's heading, moved by the odometry since.
  const Pose2 since = odometry_.between(odometry);
  const Pose2 centre = Pose2(position_.x(), position_.y(), part_heading(next_)).compose(since);
  const double lever = std::hypot(since.x, since.y);
  s.window_m = std::clamp(config_.position_sigmas * sigma_m_ + lever * half, config_.min_translation_m,
                          config_.max_translation_m);
  // The map the search needs: as far as the source reaches about the robot, plus the
  // window; its grid is this scan's work when the kept one does not cover it (near the
  // anchor one grid serves every part).
  const double reach = recovery_.correlative.max_source_range_m + s.window_m + 1.0;
  const bool build = !grid->covers(centre.translation(), reach);
  if (build) grid->build(cloud, centre.translation(), reach, config_.grid_margin_m, recovery_.correlative);
  s.built_grid = build;
  const bool searchable = static_cast<int>(grid->points()) >= recovery_.min_reference_points;
  if (build && searchable) return s;  // searched on the next scan
  s.part = next_;
  next_ = (next_ + 1) % parts_;
  if (!searchable) return s;
  s.searched = true;
  s.search = registration::correlative_match(grid->grid(), scan, centre, {s.window_m, half}, recovery_.correlative);
  if (!s.search.found) return s;
  // The hit is refined and verified on the next scan (this one has done its search),
  // always: over the whole circle a place that looks alike is likelier than about a
  // prediction, and a second scan, moved by the odometry, rarely fits it as well.
  s.found = pending_ = true;
  pending_search_ = s.search;
  pending_odometry_ = odometry;
  pending_part_ = s.part;
  pending_window_m_ = s.window_m;
  return s;
}

void HeadingSearch::set_heading_guess(double offset_rad) {
  if (!has_guess_) {  // the part holding the guessed heading at the anchor goes first
    const double at_anchor = wrap_angle(odometry_.heading + offset_rad);
    next_ = std::clamp(static_cast<int>(std::floor((at_anchor + kPi) / (2.0 * kPi / parts_))), 0, parts_ - 1);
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
