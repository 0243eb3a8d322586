#include "mapping/keyframes.hpp"

#include <cmath>

namespace umbra::mapping {

bool FrameSelector::accept(const Pose2& odometry, std::size_t points) {
  if (static_cast<int>(points) < config_.min_points) return false;
  if (has_last_) {
    const bool travelled = translation_distance(last_, odometry) >= config_.min_travel_m;
    const bool turned = heading_distance(last_, odometry) >= deg_to_rad(config_.min_turn_deg);
    if (!travelled && !turned) return false;
  }
  has_last_ = true;
  last_ = odometry;
  return true;
}

}  // namespace umbra::mapping
