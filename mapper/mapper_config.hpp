#pragma once
// Every parameter of the mapper, in one struct, bound to keys for --config / --set.
#include "config/bindings.hpp"
#include "config/param_set.hpp"
#include "geo/gps_filter.hpp"
#include "mapping/keyframes.hpp"
#include "mapping/map_builder.hpp"
#include "mapper/update_config.hpp"
#include "mapping/self_check.hpp"
#include "scan/preprocess.hpp"

namespace umbra::mapper {

struct MapperConfig {
  MapperConfig() {
    // The network's many overlapping links and its outlier pruning use weak-but-real
    // registration along corridors well; capping each link by the probe cost accuracy
    // (simulated street 0.116 -> 0.163 m RMS, freiburg-campus 0.386 -> 0.408 m), so the
    // mapper keeps the linearised information. The localizer, which fuses single
    // matches, keeps the probe on.
    mapping.icp.probe_step_m = 0.0;
    // What the map claims keeps the probe's measure of the weakest direction (the frames'
    // covariances only, mapping/covariance_calibration.hpp, part 3).
    mapping.icp.claim_probe_step_m = 0.3;
  }
  config::MountingConfig mounting;
  scan::PreprocessConfig scan;
  mapping::FrameSelectionConfig frames;
  geo::GpsFilterConfig gps_filter;
  mapping::MappingConfig mapping;
  mapping::SelfCheckConfig self_check;  ///< the check of the map written (no ground truth)
  /// mapper --update: how the old map's frames are held. Not bound to --set: a new key would
  /// change the parameters every map records, and maps of one drive stay byte for byte.
  UpdateConfig update;
  double max_odometry_gap_s = 5.0;  ///< scans farther in time from any odometry are dropped
  int picture_width_px = 1600;      ///< 0: no picture
};

/// Binds every field; the registry points into `config`, which must outlive it.
config::ParamSet bind(MapperConfig& config);

}  // namespace umbra::mapper
