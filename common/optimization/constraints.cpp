// Residuals and exact Jacobians of the map optimisation constraints (Yang et al. 2011,
// section 3.4: eq. (2) linearised, eq. (3)-(4); Lu & Milios 1997).
#include "optimization/constraints.hpp"

#include <cmath>

namespace umbra::optimization {

Pose2 apply_update(const Pose2& pose, const Eigen::Vector3d& update) {
  return {pose.x + update.x(), pose.y + update.y(), wrap_angle(pose.heading + update.z())};
}

Eigen::Vector3d residual(const RelativePoseConstraint& c, const Pose2& from, const Pose2& to) {
  return linearize(c, from, to).residual;
}

Eigen::Vector3d residual(const PosePrior& c, const Pose2& pose) { return linearize(c, pose).residual; }

Eigen::Vector2d residual(const PositionConstraint& c, const Pose2& pose) { return linearize(c, pose).residual; }

// eq. (3): g(X_i, X_j) = (tx, ty, tr), tx = (x_j - x_i) cos r_i + (y_j - y_i) sin r_i,
// ty = -(x_j - x_i) sin r_i + (y_j - y_i) cos r_i, tr = r_j - r_i; eq. (4): r = g - Z.
RelativeLinearization linearize(const RelativePoseConstraint& c, const Pose2& from, const Pose2& to) {
  const double co = std::cos(from.heading), si = std::sin(from.heading);
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double gx = co * dx + si * dy;
  const double gy = -si * dx + co * dy;
  RelativeLinearization out;
  out.residual << gx - c.measurement.x, gy - c.measurement.y,
      angle_diff(angle_diff(to.heading, from.heading), c.measurement.heading);
  // d g_xy / d heading_i = (gy, -gx).
  out.jacobian_from << -co, -si, gy,  //
      si, -co, -gx,                   //
      0.0, 0.0, -1.0;
  out.jacobian_to << co, si, 0.0,  //
      -si, co, 0.0,                //
      0.0, 0.0, 1.0;
  return out;
}

PriorLinearization linearize(const PosePrior& c, const Pose2& pose) {
  PriorLinearization out;
  out.residual << pose.x - c.measurement.x, pose.y - c.measurement.y, angle_diff(pose.heading, c.measurement.heading);
  return out;
}

PositionLinearization linearize(const PositionConstraint& c, const Pose2& pose) {
  const double co = std::cos(pose.heading), si = std::sin(pose.heading);
  const Eigen::Vector2d& o = c.offset_in_robot_m;
  PositionLinearization out;
  out.residual << co * o.x() - si * o.y() + pose.x - c.position_m.x(),
      si * o.x() + co * o.y() + pose.y - c.position_m.y();
  // d (R(h) o) / d h = (-sin h o_x - cos h o_y, cos h o_x - sin h o_y).
  out.jacobian << 1.0, 0.0, -si * o.x() - co * o.y(),  //
      0.0, 1.0, co * o.x() - si * o.y();
  return out;
}

}  // namespace umbra::optimization
