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

RecoveryAttempt Recovery::step(const MapMatcher& matcher, const ScanPoints& scan, const Pose2& predicted,
                               const std::vector<FrameCandidate>& candidates) {
  RecoveryAttempt a;
  if (candidates.empty() || scan.empty()) return a;
  a.window = schedule_[next_];
  next_ = next_ + 1 < schedule_.size() ? next_ + 1 : last_round_begin_;
  const int frame = candidates.front().index;
  const Pose2& ref = matcher.frame_pose(frame);
  const Pose2 centre(predicted.x, predicted.y, wrap_angle(predicted.heading + a.window.heading_offset_rad));
  a.searched = true;
  a.search = registration::correlative_match(matcher.reference(frame).scan(), scan, ref.between(centre),
                                             a.window.window, config_.correlative);
  if (!a.search.found) return a;
  a.found = true;
  registration::IcpPrior prior;
  prior.guess = ref.compose(a.search.pose);
  prior.sigma_translation_m = config_.refine_sigma_translation_m;
  prior.sigma_rotation_rad = config_.refine_sigma_rotation_rad;
  a.match = matcher.match_frame(frame, scan, prior, config_.min_inlier_ratio);
  a.recovered = a.match.verified;
  if (a.recovered) reset();
  return a;
}

}  // namespace umbra::localization
