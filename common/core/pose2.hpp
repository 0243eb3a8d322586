#pragma once
// SE(2) pose: position in metres, heading in radians counter-clockwise from the
// frame's x axis (east in the map frame).
#include <Eigen/Core>

#include "core/angles.hpp"

namespace umbra {

struct Pose2 {
  double x = 0.0;        ///< m
  double y = 0.0;        ///< m
  double heading = 0.0;  ///< rad, kept in (-pi, pi] by the operations below

  Pose2() = default;
  Pose2(double x_m, double y_m, double heading_rad) : x(x_m), y(y_m), heading(heading_rad) {}

  static Pose2 from_vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), wrap_angle(v.z())}; }
  Eigen::Vector3d vector() const { return {x, y, heading}; }
  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const;

  /// Maps a point from this pose's frame into the parent frame (eq. (1) of Yang et al.).
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const;
  /// Rotates a direction (no translation).
  Eigen::Vector2d rotate(const Eigen::Vector2d& d) const;
  /// this (+) b: b expressed in this frame, returned in the parent frame.
  Pose2 compose(const Pose2& b) const;
  Pose2 inverse() const;
  /// this^-1 (+) b: the pose of b seen from this.
  Pose2 between(const Pose2& b) const;
};

inline Pose2 operator*(const Pose2& a, const Pose2& b) { return a.compose(b); }

/// Euclidean distance between the positions of two poses, m.
double translation_distance(const Pose2& a, const Pose2& b);
/// |wrapped heading difference|, rad.
double heading_distance(const Pose2& a, const Pose2& b);
/// Interpolates between a (s=0) and b (s=1) along the relative motion (heading wrapped).
Pose2 interpolate(const Pose2& a, const Pose2& b, double s);

}  // namespace umbra
