#include "eval/association.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace umbra::eval {
namespace {

/// Finite-time reference poses sorted by time (stable, so duplicates keep file order).
Trajectory sorted_reference(const Trajectory& reference) {
  Trajectory out;
  out.reserve(reference.size());
  for (const auto& p : reference)
    if (std::isfinite(p.timestamp_s)) out.push_back(p);
  std::stable_sort(out.begin(), out.end(),
                   [](const TimedPose& a, const TimedPose& b) { return a.timestamp_s < b.timestamp_s; });
  return out;
}

enum class Outcome { kExact, kInterpolated, kOutside, kGap };

struct Lookup {
  Outcome outcome = Outcome::kOutside;
  Pose2 reference;
};

/// The nearer of the poses just before and at/after `t` (index hi), if within tolerance.
std::optional<Pose2> exact_match(const Trajectory& ref, std::size_t hi, double t, double tolerance_s) {
  double best = tolerance_s;
  std::optional<Pose2> found;
  const auto consider = [&](std::size_t k) {
    const double dt = std::abs(ref[k].timestamp_s - t);
    if (dt <= best) best = dt, found = ref[k].pose;
  };
  if (hi > 0) consider(hi - 1);
  if (hi < ref.size()) consider(hi);
  return found;
}

Lookup look_up(const Trajectory& ref, double t, const AssociationConfig& config) {
  if (!std::isfinite(t) || ref.empty()) return {};
  const auto it = std::lower_bound(ref.begin(), ref.end(), t,
                                   [](const TimedPose& p, double time) { return p.timestamp_s < time; });
  const auto hi = static_cast<std::size_t>(it - ref.begin());
  if (const auto pose = exact_match(ref, hi, t, config.time_tolerance_s)) return {Outcome::kExact, *pose};
  if (hi == 0 || hi == ref.size()) return {};
  const TimedPose& a = ref[hi - 1];
  const TimedPose& b = ref[hi];
  const double gap = b.timestamp_s - a.timestamp_s;
  if (gap > config.max_gap_s) return {Outcome::kGap, {}};
  // Linear in position, wrapped-linear in heading (core interpolate()).
  return {Outcome::kInterpolated, interpolate(a.pose, b.pose, (t - a.timestamp_s) / gap)};
}

}  // namespace

AssociationResult associate(const Trajectory& reference, const Trajectory& estimate,
                            const AssociationConfig& config) {
  const Trajectory ref = sorted_reference(reference);
  AssociationResult result;
  result.estimates = estimate.size();
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const TimedPose& e = estimate[i];
    const Lookup found = look_up(ref, e.timestamp_s, config);
    switch (found.outcome) {
      case Outcome::kOutside:
        ++result.skipped_outside_span;
        result.skipped_indices.push_back(i);
        continue;
      case Outcome::kGap:
        ++result.skipped_in_gap;
        result.skipped_indices.push_back(i);
        continue;
      case Outcome::kExact: ++result.exact; break;
      case Outcome::kInterpolated: ++result.interpolated; break;
    }
    const MatchKind kind = found.outcome == Outcome::kExact ? MatchKind::kExact : MatchKind::kInterpolated;
    result.pairs.push_back({e.timestamp_s, e.pose, found.reference, i, kind});
  }
  std::stable_sort(result.pairs.begin(), result.pairs.end(),
                   [](const AssociatedPose& a, const AssociatedPose& b) { return a.timestamp_s < b.timestamp_s; });
  return result;
}

}  // namespace umbra::eval
