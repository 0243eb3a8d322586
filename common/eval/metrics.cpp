#include "eval/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::eval {
namespace {

struct PerPose {
  std::vector<double> position_m, heading_deg;  // heading signed
};

PerPose per_pose_errors(const std::vector<AssociatedPose>& pairs, const Pose2& transform) {
  PerPose e;
  e.position_m.reserve(pairs.size());
  e.heading_deg.reserve(pairs.size());
  for (const auto& p : pairs) {
    const Pose2 est = apply_transform(transform, p.estimate);
    e.position_m.push_back(translation_distance(est, p.reference));
    e.heading_deg.push_back(rad_to_deg(angle_diff(est.heading, p.reference.heading)));
  }
  return e;
}

// |x| of every known value: a pose without a heading (NaN: e.g. a localizer still
// searching for it) counts for position only.
std::vector<double> absolute_values(const std::vector<double>& v) {
  std::vector<double> out;
  out.reserve(v.size());
  for (double x : v)
    if (std::isfinite(x)) out.push_back(std::abs(x));
  return out;
}

PoseErrors summarise(const PerPose& e) {
  return {error_stats(e.position_m), error_stats(absolute_values(e.heading_deg))};
}

RelativeErrors relative_errors(const std::vector<AssociatedPose>& pairs) {
  RelativeErrors r;
  if (pairs.size() < 2) return r;
  std::vector<double> translation, rotation;
  for (std::size_t k = 1; k < pairs.size(); ++k) {
    // The motion from a pose without a heading is unknown.
    if (!std::isfinite(pairs[k - 1].estimate.heading) || !std::isfinite(pairs[k].estimate.heading)) continue;
    const Pose2 d_est = pairs[k - 1].estimate.between(pairs[k].estimate);
    const Pose2 d_gt = pairs[k - 1].reference.between(pairs[k].reference);
    translation.push_back(translation_distance(d_est, d_gt));
    rotation.push_back(std::abs(rad_to_deg(angle_diff(d_est.heading, d_gt.heading))));
  }
  r.pairs = translation.size();
  r.translation_m = error_stats(translation);
  r.rotation_deg = error_stats(rotation);
  return r;
}

}  // namespace

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double f = rank - static_cast<double>(lo);
  return values[lo] + f * (values[hi] - values[lo]);
}

ErrorStats error_stats(const std::vector<double>& values) {
  ErrorStats s;
  s.count = values.size();
  if (values.empty()) return s;
  double sum = 0.0, sum_sq = 0.0;
  for (double v : values) sum += v, sum_sq += v * v, s.max = std::max(s.max, v);
  const auto n = static_cast<double>(values.size());
  s.mean = sum / n;
  s.rmse = std::sqrt(sum_sq / n);
  s.median = percentile(values, 0.5);
  s.p95 = percentile(values, 0.95);
  return s;
}

Pose2 apply_transform(const Pose2& transform, const Pose2& pose) { return transform.compose(pose); }

TrajectoryScores score_trajectory(const std::vector<AssociatedPose>& pairs, const RigidFitConfig& fit) {
  TrajectoryScores s;
  s.count = pairs.size();
  std::vector<Eigen::Vector2d> source, target;
  for (const auto& p : pairs) {
    source.push_back(p.estimate.translation());
    target.push_back(p.reference.translation());
    s.timestamps_s.push_back(p.timestamp_s);
  }
  s.alignment = fit_rigid_2d(source, target, fit);

  const PerPose absolute = per_pose_errors(pairs, Pose2());
  const PerPose aligned = per_pose_errors(pairs, s.alignment.transform);
  s.absolute = summarise(absolute);
  s.aligned = summarise(aligned);
  s.position_error_m = absolute.position_m;
  s.heading_error_deg = absolute.heading_deg;
  s.aligned_position_error_m = aligned.position_m;
  s.aligned_heading_error_deg = aligned.heading_deg;
  s.relative = relative_errors(pairs);
  return s;
}

}  // namespace umbra::eval
