#pragma once
// GPS as in the benchmark drives: a GGA fix at a fixed rate; RTK-like fixes while the
// vehicle is inside the entry window (the first entry_m of path) or the exit window
// (the last exit_m), "no fix" lines in between, as in a tunnel or an urban canyon
// (Yang et al. 2011, sections 3.4 and 5). The antenna is at the robot origin.
#include <Eigen/Core>

#include "core/sensor_data.hpp"
#include "geo/local_frame.hpp"
#include "sim/noise.hpp"

namespace umbra::sim {

/// What the receiver reports in one state (next issue: float fixes, multipath jumps).
struct GpsFixModel {
  int quality = 4;     ///< 4 RTK fixed
  int satellites = 12;
  double hdop = 0.8;
};

struct GpsConfig {
  double rate_hz = 1.0;
  double sigma_horizontal_m = 0.02;  ///< per axis (east, north)
  double sigma_vertical_m = 0.03;
  GpsFixModel fix{4, 12, 0.8};       ///< inside a window
  GpsFixModel blocked{0, 2, 99.9};   ///< outside: written with latitude/longitude 0
  int minute_decimals = 5;           ///< of the written ddmm.mmmmm
};

/// Where along the path the sky is open.
struct GpsWindows {
  double entry_m = 15.0;  ///< 0: none
  double exit_m = 15.0;   ///< 0: none
};

bool gps_window_open(double s_m, double path_length_m, const GpsWindows& windows);

/// One GGA fix at the true east/north position (map frame) of the robot. Draws three
/// normals (east, north, up) whether or not the window is open.
GpsFix make_gps_fix(double timestamp_s, const Eigen::Vector2d& true_east_north_m, bool window_open,
                    const GpsConfig& config, const geo::LocalFrame& frame, NoiseStream& noise);

}  // namespace umbra::sim
