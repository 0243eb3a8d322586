#pragma once
// Every parameter of the mapper, in one struct, bound to keys for --config / --set.
#include "config/bindings.hpp"
#include "config/param_set.hpp"
#include "geo/gps_filter.hpp"
#include "mapping/keyframes.hpp"
#include "mapping/map_builder.hpp"
#include "scan/preprocess.hpp"

namespace umbra::mapper {

struct MapperConfig {
  config::MountingConfig mounting;
  scan::PreprocessConfig scan;
  mapping::FrameSelectionConfig frames;
  geo::GpsFilterConfig gps_filter;
  mapping::MappingConfig mapping;
  double max_odometry_gap_s = 5.0;  ///< scans farther in time from any odometry are dropped
  int picture_width_px = 1600;      ///< 0: no picture
};

/// Binds every field; the registry points into `config`, which must outlive it.
config::ParamSet bind(MapperConfig& config);

}  // namespace umbra::mapper
