#pragma once
#include <vector>

#include "core/pose2.hpp"

namespace umbra {

struct TimedPose {
  double timestamp_s = 0.0;
  Pose2 pose;
};

using Trajectory = std::vector<TimedPose>;

}  // namespace umbra
