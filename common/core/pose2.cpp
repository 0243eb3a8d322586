#include "core/pose2.hpp"

#include <cmath>

namespace umbra {

Eigen::Matrix2d Pose2::rotation() const {
  const double c = std::cos(heading), s = std::sin(heading);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Eigen::Vector2d Pose2::rotate(const Eigen::Vector2d& d) const {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

Eigen::Vector2d Pose2::transform(const Eigen::Vector2d& p) const {
  return rotate(p) + Eigen::Vector2d(x, y);
}

Pose2 Pose2::compose(const Pose2& b) const {
  const Eigen::Vector2d t = transform(b.translation());
  return {t.x(), t.y(), wrap_angle(heading + b.heading)};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(heading), s = std::sin(heading);
  return {-(c * x + s * y), -(-s * x + c * y), wrap_angle(-heading)};
}

Pose2 Pose2::between(const Pose2& b) const { return inverse().compose(b); }

double translation_distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

double heading_distance(const Pose2& a, const Pose2& b) { return std::abs(angle_diff(a.heading, b.heading)); }

Pose2 interpolate(const Pose2& a, const Pose2& b, double s) {
  const Pose2 d = a.between(b);
  return a.compose({s * d.x, s * d.y, s * d.heading});
}

}  // namespace umbra
