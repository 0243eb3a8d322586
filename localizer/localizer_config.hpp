#pragma once
// Every parameter of the localizer, in one struct, bound to keys for --config / --set.
#include "config/bindings.hpp"
#include "config/bindings_localization.hpp"
#include "config/param_set.hpp"
#include "geo/gps_filter.hpp"
#include "localization/comparison.hpp"
#include "localization/initialization.hpp"
#include "localization/localizer.hpp"

namespace umbra::localizer {

struct LocalizerProgramConfig {
  config::MountingConfig mounting;
  localization::LocalizerConfig localizer;
  geo::GpsFilterConfig gps_filter;
  localization::GpsInitConfig gps_init;
  localization::InitialPoseConfig initial_pose;
  localization::MapMatchingOnlyConfig compare;
  double max_odometry_gap_s = 5.0;  ///< scans farther in time from any odometry are dropped
};

/// Binds every field; the registry points into `config`, which must outlive it.
config::ParamSet bind(LocalizerProgramConfig& config);

}  // namespace umbra::localizer
