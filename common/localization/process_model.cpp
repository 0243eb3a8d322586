#include "localization/process_model.hpp"

namespace umbra::localization {

const char* to_string(ProcessModel model) { return model == ProcessModel::kArc ? "arc" : "relative_pose"; }

bool parse_process_model(const std::string& text, ProcessModel* model) {
  if (text == "arc") return *model = ProcessModel::kArc, true;
  if (text == "relative_pose") return *model = ProcessModel::kRelativePose, true;
  return false;
}

Pose2 predict_pose(ProcessModel model, const Pose2& pose, const Pose2& from, const Pose2& to) {
  if (model == ProcessModel::kArc) return filter::predict(pose, filter::increment_between(from, to));  // eq. (5)
  return pose.compose(from.between(to));
}

OdometryStep odometry_step(ProcessModel model, const Pose2& from, const Pose2& to,
                           const filter::MotionNoiseConfig& noise) {
  const filter::OdometryIncrement u = filter::increment_between(from, to);
  // eq. (5) is the pose composed with the arc's relative motion.
  const Pose2 motion = model == ProcessModel::kArc ? filter::relative_motion(u) : from.between(to);
  return {motion, u.ds_m, filter::increment_covariance(u, noise)};
}

filter::CalibratedPredictResult predict_filter(ProcessModel model, filter::CalibratedUkf* filter, const Pose2& from,
                                               const Pose2& to, const filter::MotionNoiseConfig& noise) {
  const OdometryStep step = odometry_step(model, from, to, noise);
  return filter->predict(step.motion, step.distance_m, step.covariance);  // eq. (7)
}

}  // namespace umbra::localization
