#pragma once
// The odometry's systematic errors, estimated online by the localizer's UKF
// (filter/calibrated_ukf.hpp) beside the pose. Wheel odometry is off by a scale (tyre
// radius, load, pressure: typically 0.5-3 %) and drifts in heading by a bias per metre
// (unequal wheel radii); both are nearly constant over a drive. A random-walk process
// noise per step (motion_model.hpp) cannot describe them: over a distance d it grows
// the position sigma with sqrt(d), while a scale error grows the error with d. With
// scale s and heading bias b as states the true relative motion of one step is
//   translation: the odometry's, turned by b ds / 2 and scaled by (1 + s);
//   turn:        the odometry's + b ds,
// (ds the signed distance of the step; for one arc of eq. (5) this is eq. (5) with
// ds (1 + s) and dr + b ds), and s, b follow slow random walks per distance travelled.
// While map matches constrain the pose, s and b are observable and estimated; where the
// map leaves a direction unconstrained (a tunnel) their uncertainty makes the position
// sigma along it grow with the distance, as the error does.
#include <string>

#include "core/pose2.hpp"

namespace umbra::filter {

/// Which systematic odometry errors the filter estimates beside the pose.
enum class CalibrationStates {
  kNone,                 ///< (x, y, heading): the pose alone
  kScale,                ///< (x, y, heading, s)
  kScaleAndHeadingBias,  ///< (x, y, heading, s, b)
};

/// "none" / "scale" / "scale_and_heading_bias".
const char* to_string(CalibrationStates states);
/// False when `text` names none of them.
bool parse_calibration_states(const std::string& text, CalibrationStates* states);
/// State dimension: 3, 4 or 5.
int state_dimension(CalibrationStates states);

struct OdometryCalibrationConfig {
  CalibrationStates states = CalibrationStates::kScaleAndHeadingBias;
  /// The prior: the odometry's calibration as the user knows it, and its 1-sigma.
  double initial_scale = 0.0;  ///< s: true distance = odometry distance (1 + s)
  double scale_sigma = 0.03;   ///< 1-sigma of s at the start (0.03 = 3 %)
  double initial_heading_bias_rad_per_m = 0.0;  ///< b: true turn = odometry turn + b ds
  double heading_bias_sigma_rad_per_m = 0.002;  ///< 1-sigma of b at the start
  /// Random walks per distance travelled: the sigma of s (b) grows by this over 1 km,
  /// with the square root of the distance.
  double scale_random_walk_per_sqrt_km = 0.002;
  double heading_bias_random_walk_rad_per_m_per_sqrt_km = 2e-4;
};

/// The odometry's relative motion of one step corrected by scale `scale` and heading
/// bias `heading_bias_rad_per_m`; `distance_m` is the step's signed distance.
Pose2 corrected_motion(const Pose2& motion, double distance_m, double scale, double heading_bias_rad_per_m);

/// The estimated calibration and its 1-sigma (zero for states not estimated).
struct OdometryCalibration {
  double scale = 0.0;
  double scale_sigma = 0.0;
  double heading_bias_rad_per_m = 0.0;
  double heading_bias_sigma_rad_per_m = 0.0;
};

}  // namespace umbra::filter
