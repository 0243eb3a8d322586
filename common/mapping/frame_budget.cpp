#include "mapping/frame_budget.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace umbra::mapping {

bool is_revisit(const std::vector<Link>& closures, const FrameBudgetConfig& config) {
  if (!config.enabled) return false;
  const double max_heading_rad = deg_to_rad(config.heading_deg);
  for (const auto& l : closures) {
    const double d = std::hypot(l.measurement.x, l.measurement.y);
    if (d <= config.radius_m && std::abs(wrap_angle(l.measurement.heading)) <= max_heading_rad) return true;
  }
  return false;
}

bool pose_from_closures(const Network& network, const std::vector<Link>& closures, Pose2* pose) {
  const Link* best = nullptr;
  for (const auto& l : closures)
    if (!best || l.covariance.trace() < best->covariance.trace()) best = &l;
  if (!best) return false;
  *pose = network.pose(best->from) * best->measurement;
  return true;
}

}  // namespace umbra::mapping
