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

filter::UkfPredictResult predict_filter(ProcessModel model, filter::Ukf* ukf, const Pose2& from, const Pose2& to,
                                        const filter::MotionNoiseConfig& noise) {
  const filter::OdometryIncrement u = filter::increment_between(from, to);
  if (model == ProcessModel::kArc) return ukf->predict(u, noise);  // eq. (7) with eq. (5)
  return ukf->predict(from.between(to), filter::increment_covariance(u, noise));
}

}  // namespace umbra::localization
