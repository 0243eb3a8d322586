#include "eval/rigid_fit.hpp"

#include <cmath>

namespace umbra::eval {
namespace {

Eigen::Vector2d centroid(const std::vector<Eigen::Vector2d>& p) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& v : p) sum += v;
  return sum / static_cast<double>(p.size());
}

/// Sums of the centred cross terms: cos_sum = sum(s . t), sin_sum = sum(s x t).
struct CrossSums {
  double cos_sum = 0.0, sin_sum = 0.0;
  double spread_source = 0.0, spread_target = 0.0;  ///< sum |s - s_mean|^2, sum |t - t_mean|^2
};

CrossSums cross_sums(const std::vector<Eigen::Vector2d>& source, const std::vector<Eigen::Vector2d>& target,
                     const Eigen::Vector2d& cs, const Eigen::Vector2d& ct) {
  CrossSums c;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector2d s = source[i] - cs, t = target[i] - ct;
    c.cos_sum += s.dot(t);
    c.sin_sum += s.x() * t.y() - s.y() * t.x();
    c.spread_source += s.squaredNorm();
    c.spread_target += t.squaredNorm();
  }
  return c;
}

}  // namespace

const char* to_string(RigidFitStatus status) {
  switch (status) {
    case RigidFitStatus::kOk: return "ok";
    case RigidFitStatus::kEmpty: return "no points";
    case RigidFitStatus::kSizeMismatch: return "source and target differ in size";
    case RigidFitStatus::kDegenerate: return "rotation undetermined (points coincide)";
  }
  return "unknown";
}

double rms_residual(const std::vector<Eigen::Vector2d>& source, const std::vector<Eigen::Vector2d>& target,
                    const Pose2& transform) {
  if (source.empty() || source.size() != target.size()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < source.size(); ++i) sum += (target[i] - transform.transform(source[i])).squaredNorm();
  return std::sqrt(sum / static_cast<double>(source.size()));
}

RigidFitResult fit_rigid_2d(const std::vector<Eigen::Vector2d>& source, const std::vector<Eigen::Vector2d>& target,
                            const RigidFitConfig& config) {
  RigidFitResult r;
  if (source.size() != target.size()) {
    r.status = RigidFitStatus::kSizeMismatch;
    return r;
  }
  if (source.empty()) return r;
  r.count = source.size();
  r.rms_before_m = rms_residual(source, target, Pose2());

  const Eigen::Vector2d cs = centroid(source), ct = centroid(target);
  const CrossSums c = cross_sums(source, target, cs, ct);
  // Scale of the problem, so the test is independent of units and of the offset.
  const double scale = cs.squaredNorm() + ct.squaredNorm() + c.spread_source + c.spread_target;
  const double tiny = config.degenerate_tolerance;
  const bool degenerate = c.spread_source <= tiny * scale || c.spread_target <= tiny * scale ||
                          std::hypot(c.cos_sum, c.sin_sum) <= tiny * std::sqrt(c.spread_source * c.spread_target);
  // Maximising sum(t . R s) over theta gives tan(theta) = sin_sum / cos_sum.
  const double theta = degenerate ? 0.0 : std::atan2(c.sin_sum, c.cos_sum);
  const Pose2 rotation(0.0, 0.0, theta);
  const Eigen::Vector2d t = ct - rotation.rotate(cs);
  r.transform = Pose2(t.x(), t.y(), wrap_angle(theta));
  r.status = degenerate ? RigidFitStatus::kDegenerate : RigidFitStatus::kOk;
  r.ok = !degenerate;
  r.rms_after_m = rms_residual(source, target, r.transform);
  r.rms_after_scaled_m = r.rms_after_m;
  if (!degenerate) {  // scale = sum(t . R s) / sum |s|^2 over the centred points
    r.scale = std::hypot(c.cos_sum, c.sin_sum) / c.spread_source;
    double sum = 0.0;
    for (std::size_t i = 0; i < source.size(); ++i)
      sum += (target[i] - ct - r.scale * rotation.rotate(source[i] - cs)).squaredNorm();
    r.rms_after_scaled_m = std::sqrt(sum / static_cast<double>(source.size()));
  }
  return r;
}

}  // namespace umbra::eval
