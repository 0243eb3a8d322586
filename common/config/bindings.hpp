#pragma once
// Every module's config struct bound into a ParamSet under a key prefix, with units,
// ranges and help. Programs compose these; config/<program>.yaml is the result.
#include <Eigen/Core>
#include <string>

#include "config/param_set.hpp"
#include "core/sensor_data.hpp"
#include "filter/motion_model.hpp"
#include "geo/gps_filter.hpp"
#include "mapping/map_builder.hpp"
#include "registration/icp.hpp"
#include "scan/preprocess.hpp"

namespace umbra::config {

/// Two numbers "[a, b]" bound to a Vector2d.
void add_vector2(ParamSet& p, const std::string& key, Eigen::Vector2d* v, Range range, const std::string& unit,
                 const std::string& help);

void bind(ParamSet& p, const std::string& prefix, scan::PreprocessConfig& c);
void bind(ParamSet& p, const std::string& prefix, registration::IcpConfig& c);
void bind(ParamSet& p, const std::string& prefix, registration::CorrelativeConfig& c);
void bind(ParamSet& p, const std::string& prefix, filter::MotionNoiseConfig& c);
void bind(ParamSet& p, const std::string& prefix, geo::GpsFilterConfig& c);
void bind(ParamSet& p, const std::string& prefix, mapping::GpsAnchorConfig& c);
void bind(ParamSet& p, const std::string& prefix, mapping::FrameSelectionConfig& c);
void bind(ParamSet& p, const std::string& prefix, optimization::OptimizerConfig& c);
/// The mapping pipeline (sequential, loops, dense, scales) without its nested modules.
void bind_network(ParamSet& p, const std::string& prefix, mapping::MappingConfig& c);

/// Laser mounting (x forward, y left, rad). A log that says where its laser sits (CARMEN
/// PARAM lines, a bag's /tf_static) wins unless `source` is "config": then these values
/// hold for every log, a correction of a log that declares its mounting wrongly.
struct MountingConfig {
  double laser_x_m = 0.0;
  double laser_y_m = 0.0;
  double laser_heading_rad = 0.0;
  std::string source = "log";  ///< "log": the log's mounting when it has one; "config": always these values
  SensorMounting mounting() const { return {Pose2(laser_x_m, laser_y_m, laser_heading_rad)}; }
  /// The mounting once the log has declared `from_log`.
  SensorMounting with_log(const SensorMounting& from_log) const { return source == "config" ? mounting() : from_log; }
  /// What the user should hear when the log's mounting and these values differ: which of
  /// the two is used, and how to choose the other; empty when they agree.
  std::string log_note(const SensorMounting& from_log) const;
};
void bind(ParamSet& p, const std::string& prefix, MountingConfig& c);

}  // namespace umbra::config
