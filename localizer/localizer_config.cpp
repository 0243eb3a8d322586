#include "localizer/localizer_config.hpp"

namespace umbra::localizer {

config::ParamSet bind(LocalizerProgramConfig& c) {
  config::ParamSet p;
  config::bind(p, "mounting", c.mounting);
  config::bind(p, "", c.localizer.scan);
  config::bind(p, "odometry", c.localizer.motion);
  p.add("odometry.max_gap_s", &c.max_odometry_gap_s, {0.0, 3600.0}, "s",
        "scans and fixes farther in time from any odometry message are dropped");
  config::bind(p, "icp", c.localizer.matcher.icp);
  config::bind(p, "matching", c.localizer.matcher);
  config::bind(p, "ukf", c.localizer.ukf);
  config::bind(p, "odometry_calibration", c.localizer.calibration);
  config::bind_fusion(p, "fusion", c.localizer);
  config::bind(p, "recovery", c.localizer.recovery);
  config::bind(p, "map_wide", c.localizer.map_wide);
  config::bind(p, "tracking_search", c.localizer.tracking_search);
  config::bind(p, "heading_search", c.localizer.heading_search);
  config::bind(p, "gps", c.gps_filter);
  config::bind(p, "gps_init", c.gps_init);
  config::bind(p, "initial_pose", c.initial_pose);
  config::bind(p, "compare", c.compare);
  return p;
}

}  // namespace umbra::localizer
