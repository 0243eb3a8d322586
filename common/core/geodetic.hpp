#pragma once

namespace umbra {

/// A WGS84 position.
struct GeodeticPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;  ///< height above the WGS84 ellipsoid
};

}  // namespace umbra
