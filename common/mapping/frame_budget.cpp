#include "mapping/frame_budget.hpp"

#include <algorithm>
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

int pass_share(double sigma_m, int sigma_passes, const FrameBudgetConfig& config) {
  int share = std::max(0, config.visits_per_frame);
  if (!(sigma_m > 0.0) || config.thin_max_passes <= share) return share;
  // n passes of equal information: sigma_n^2 = sigma_m^2 (1 + sigma_passes) / (1 + n).
  const double variance_pass_m2 = sigma_m * sigma_m * (1.0 + std::max(0, sigma_passes));  // one pass alone
  const double level_m2 = config.thin_sigma_m * config.thin_sigma_m;
  while (share < config.thin_max_passes && variance_pass_m2 > level_m2 * (1.0 + share)) ++share;
  return share;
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
