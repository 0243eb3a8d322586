#include "sim/odometry_model.hpp"

#include <cmath>

namespace umbra::sim {

Pose2 apply_increment(const Pose2& pose, const OdometryIncrement& inc) {
  const double mid = pose.heading + 0.5 * inc.dr_rad;
  return {pose.x + inc.ds_m * std::cos(mid), pose.y + inc.ds_m * std::sin(mid), wrap_angle(pose.heading + inc.dr_rad)};
}

OdometryIncrement true_increment(const Pose2& a, const Pose2& b) {
  OdometryIncrement inc;
  inc.dr_rad = angle_diff(b.heading, a.heading);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double mid = a.heading + 0.5 * inc.dr_rad;
  const double chord = std::hypot(dx, dy);
  inc.ds_m = (dx * std::cos(mid) + dy * std::sin(mid)) < 0.0 ? -chord : chord;
  return inc;
}

OdometryIncrement measure_increment(const OdometryIncrement& truth, const OdometryConfig& c, NoiseStream& noise) {
  const double ads = std::abs(truth.ds_m), adr = std::abs(truth.dr_rad);
  const double sigma_ds = std::sqrt(c.ds_variance_m2_per_m * ads + c.ds_variance_m2_per_rad * adr);
  const double sigma_dr = std::sqrt(c.dr_variance_rad2_per_m * ads + c.dr_variance_rad2_per_rad * adr);
  OdometryIncrement m;
  m.ds_m = (1.0 + c.scale_error) * truth.ds_m + noise.gaussian(sigma_ds);
  m.dr_rad = truth.dr_rad + c.turn_bias_rad_per_m * ads + noise.gaussian(sigma_dr);
  return m;
}

Odometer::Odometer(const OdometryConfig& config, NoiseStream noise, const Pose2& start_truth)
    : config_(config), noise_(std::move(noise)), last_truth_(start_truth) {}

void Odometer::move_to(const Pose2& truth) {
  const OdometryIncrement m = measure_increment(true_increment(last_truth_, truth), config_, noise_);
  pose_ = apply_increment(pose_, m);
  distance_m_ += std::abs(m.ds_m);
  last_truth_ = truth;
}

}  // namespace umbra::sim
