#include "filter/odometry_calibration.hpp"

#include <cmath>
#include <string>

namespace umbra::filter {

const char* to_string(CalibrationStates states) {
  switch (states) {
    case CalibrationStates::kNone: return "none";
    case CalibrationStates::kScale: return "scale";
    case CalibrationStates::kScaleAndHeadingBias: return "scale_and_heading_bias";
  }
  return "none";
}

bool parse_calibration_states(const std::string& text, CalibrationStates* states) {
  for (const CalibrationStates s :
       {CalibrationStates::kNone, CalibrationStates::kScale, CalibrationStates::kScaleAndHeadingBias})
    if (text == to_string(s)) return *states = s, true;
  return false;
}

int state_dimension(CalibrationStates states) {
  return states == CalibrationStates::kNone ? 3 : states == CalibrationStates::kScale ? 4 : 5;
}

Pose2 corrected_motion(const Pose2& motion, double distance_m, double scale, double heading_bias_rad_per_m) {
  const double turn = heading_bias_rad_per_m * distance_m;
  const double c = std::cos(0.5 * turn), s = std::sin(0.5 * turn);
  const double k = 1.0 + scale;
  return {k * (c * motion.x - s * motion.y), k * (s * motion.x + c * motion.y), wrap_angle(motion.heading + turn)};
}

}  // namespace umbra::filter
