#pragma once
// The localizer's process model, Yang et al. 2011, eqs. (5) and (7), on the odometry
// between the readings of two consecutive scans:
//  - kArc: eq. (5) literally, from the distance ds and turn dr between the readings;
//  - kRelativePose (default): the odometry's own relative pose between the readings.
//    It is eq. (5) whenever that motion is an arc (wheel odometry integrates eq. (5)
//    over short steps), and stays exact when scans are far apart and the motion between
//    them is not one arc (a turn on the spot followed by a straight run: on intel-loc,
//    2 s between scans, eq. (5) then misplaces the prediction by up to 0.4 m).
// Both take their noise from the increment (filter/motion_model.hpp), and the filter
// corrects either by its estimate of the odometry's scale and heading bias
// (filter/odometry_calibration.hpp).
#include <Eigen/Core>
#include <string>

#include "core/pose2.hpp"
#include "filter/calibrated_ukf.hpp"
#include "filter/motion_model.hpp"

namespace umbra::localization {

enum class ProcessModel { kRelativePose, kArc };

/// "relative_pose" / "arc".
const char* to_string(ProcessModel model);
/// False when `text` names no model.
bool parse_process_model(const std::string& text, ProcessModel* model);

/// The pose after moving from odometry reading `from` to `to` (uncorrected odometry).
Pose2 predict_pose(ProcessModel model, const Pose2& pose, const Pose2& from, const Pose2& to);

/// One step between two odometry readings as the filter takes it.
struct OdometryStep {
  Pose2 motion;         ///< relative motion in the vehicle frame at `from`
  double distance_m = 0.0;  ///< signed distance (negative reversing)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< of motion, same frame
};
OdometryStep odometry_step(ProcessModel model, const Pose2& from, const Pose2& to,
                           const filter::MotionNoiseConfig& noise);

/// The UKF prediction for the same motion (eq. (7)), corrected by the filter's
/// calibration states, with its noise from the increment.
filter::CalibratedPredictResult predict_filter(ProcessModel model, filter::CalibratedUkf* filter, const Pose2& from,
                                               const Pose2& to, const filter::MotionNoiseConfig& noise);

}  // namespace umbra::localization
