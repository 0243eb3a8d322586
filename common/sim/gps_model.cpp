#include "sim/gps_model.hpp"

#include <cmath>

namespace umbra::sim {

bool gps_window_open(double s_m, double path_length_m, const GpsWindows& w) {
  return (w.entry_m > 0.0 && s_m <= w.entry_m) || (w.exit_m > 0.0 && s_m >= path_length_m - w.exit_m);
}

GpsFix make_gps_fix(double timestamp_s, const Eigen::Vector2d& true_en, bool window_open, const GpsConfig& config,
                    const geo::LocalFrame& frame, NoiseStream& noise) {
  const Eigen::Vector3d error(noise.gaussian(config.sigma_horizontal_m), noise.gaussian(config.sigma_horizontal_m),
                              noise.gaussian(config.sigma_vertical_m));
  GpsFix fix;
  fix.timestamp_s = timestamp_s;
  fix.utc_s = std::fmod(timestamp_s, 86400.0);
  const double resolution_deg = std::pow(10.0, -config.minute_decimals) / 60.0;
  fix.latitude_resolution_deg = resolution_deg;
  fix.longitude_resolution_deg = resolution_deg;
  const GpsFixModel& model = window_open ? config.fix : config.blocked;
  fix.quality = model.quality;
  fix.satellites = model.satellites;
  fix.hdop = model.hdop;
  if (!window_open) return fix;  // no position: latitude, longitude, altitude 0
  const Eigen::Vector3d enu = Eigen::Vector3d(true_en.x(), true_en.y(), 0.0) + error;
  const GeodeticPoint p = frame.to_geodetic(enu);
  fix.latitude_deg = p.latitude_deg;
  fix.longitude_deg = p.longitude_deg;
  fix.altitude_m = p.altitude_m;
  return fix;
}

}  // namespace umbra::sim
