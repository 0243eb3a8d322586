#include "mapping/frame_budget.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace umbra::mapping {

namespace {

// The map frame of the first closure placing frame k within the budget's radius and
// heading of it, -1 when none.
int revisiting_closure(const std::vector<Link>& closures, const FrameBudgetConfig& config) {
  const double max_heading_rad = deg_to_rad(config.heading_deg);
  for (const auto& l : closures)
    if (std::hypot(l.measurement.x, l.measurement.y) <= config.radius_m &&
        std::abs(wrap_angle(l.measurement.heading)) <= max_heading_rad)
      return l.from;
  return -1;
}

}  // namespace

bool is_revisit(const std::vector<Link>& closures, const FrameBudgetConfig& config) {
  return config.enabled && revisiting_closure(closures, config) >= 0;
}

int revisited_place(const Network& network, const PlaceGrid& grid, int k, const std::vector<Link>& closures,
                    bool on_map, int last_frame, const FrameBudgetConfig& config) {
  if (!config.enabled || last_frame < 0) return -1;
  Pose2 pose = network.pose(k);
  const bool placed = pose_from_closures(network, closures, &pose);
  if (!placed && !on_map) return -1;
  if (config.by_place) {
    const int near = grid.nearest(pose, config.radius_m, deg_to_rad(config.heading_deg), network.poses(), last_frame);
    if (near >= 0) return near;
  }
  return revisiting_closure(closures, config);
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
