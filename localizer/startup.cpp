#include "localizer/startup.hpp"

#include "app/options.hpp"
#include "core/angles.hpp"

namespace umbra::localizer {

std::optional<Pose2> explicit_start(const std::string& initial_pose, const std::string& initial_pose_xy,
                                    const Map& map) {
  if (!initial_pose.empty() && !initial_pose_xy.empty())
    throw app::UsageError("give --initial-pose or --initial-pose-xy, not both");
  if (!initial_pose_xy.empty()) {
    const std::vector<double> v = app::parse_number_list("initial-pose-xy", initial_pose_xy, 3);
    return Pose2(v[0], v[1], wrap_angle(v[2]));
  }
  if (initial_pose.empty()) return std::nullopt;
  const std::vector<double> v = app::parse_number_list("initial-pose", initial_pose, 3);
  if (!map.georeferenced)
    throw app::UsageError("--initial-pose needs a georeferenced map; use --initial-pose-xy X,Y,HEADING_RAD");
  if (v[0] < -90.0 || v[0] > 90.0 || v[1] < -180.0 || v[1] > 180.0)
    throw app::UsageError("option --initial-pose: latitude/longitude out of range");
  const geo::LocalFrame frame(map.origin);
  const Eigen::Vector3d enu = frame.to_enu({v[0], v[1], map.origin.altitude_m});
  return Pose2(enu.x(), enu.y(), wrap_angle(deg_to_rad(v[2])));
}

GpsStart::GpsStart(const Map& map, const geo::GpsFilterConfig& filter, const localization::GpsInitConfig& config)
    : filter_(filter), init_(config) {
  if (map.georeferenced) frame_ = std::make_unique<geo::LocalFrame>(map.origin);
}

bool GpsStart::offer(const GpsFix& fix, const Pose2& odometry) {
  ++offered_;
  if (!frame_ || !geo::accept_fix(fix, filter_)) return false;
  const Eigen::Vector3d enu = frame_->to_enu({fix.latitude_deg, fix.longitude_deg, fix.altitude_m});
  init_.add(enu.head<2>(), geo::fix_covariance_en(fix, filter_), odometry);
  result_ = init_.result();
  return result_.ready;
}

}  // namespace umbra::localizer
