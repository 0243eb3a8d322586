#include "mapper/mapper_config.hpp"

namespace umbra::mapper {

config::ParamSet bind(MapperConfig& c) {
  config::ParamSet p;
  config::bind(p, "mounting", c.mounting);
  config::bind(p, "", c.scan);
  config::bind(p, "frames", c.frames);
  config::bind(p, "odometry", c.mapping.odometry_noise);
  p.add("odometry.max_gap_s", &c.max_odometry_gap_s, {0.0, 3600.0}, "s",
        "scans and fixes farther in time from any odometry message are dropped");
  config::bind(p, "icp", c.mapping.icp);
  config::bind_network(p, "network", c.mapping);
  config::bind(p, "gps", c.gps_filter);
  config::bind(p, "gps", c.mapping.gps);
  config::bind(p, "optimizer", c.mapping.optimizer);
  p.add("output.picture_width_px", &c.picture_width_px, {0, 20000}, "px", "width of the map picture (0: none)");
  return p;
}

}  // namespace umbra::mapper
