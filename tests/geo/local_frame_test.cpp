#include "geo/local_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace umbra::geo {
namespace {

constexpr double kA = 6378137.0;            // WGS84 semi-major axis, m
constexpr double kF = 1.0 / 298.257223563;  // WGS84 flattening
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Metres per degree of longitude at height h above the WGS84 ellipsoid:
// (N(lat) + h) cos(lat) * pi / 180, N the prime vertical radius of curvature.
double metres_per_degree_east(double lat_deg, double h_m = 0.0) {
  const double e2 = kF * (2.0 - kF), s = std::sin(lat_deg * kDeg);
  return (kA / std::sqrt(1.0 - e2 * s * s) + h_m) * std::cos(lat_deg * kDeg) * kDeg;
}

TEST(LocalFrame, MatchesGeographicLibCartConvertExample) {
  // GeographicLib's CartConvert(1) manual, EXAMPLES
  // (https://geographiclib.sourceforge.io/C++/doc/CartConvert.1.html):
  //   echo 33.3 44.4 6000 | CartConvert -l 33 44 20   =>   37288.97 33374.29 5783.64
  // printed to 0.01 m, hence 6 mm on east and north. GeographicLib 2.1 gives
  // up = 5783.6466 here, which rounds to 5783.65: the manual's last digit is off by
  // one (PyGeodesy's tests note the same, "5783.65  # 5783.64"), so up gets 1 cm.
  const LocalFrame frame({33.0, 44.0, 20.0});
  const Eigen::Vector3d enu = frame.to_enu({33.3, 44.4, 6000.0});
  EXPECT_NEAR(enu.x(), 37288.97, 0.006);
  EXPECT_NEAR(enu.y(), 33374.29, 0.006);
  EXPECT_NEAR(enu.z(), 5783.64, 0.01);
  const GeodeticPoint back = frame.to_geodetic(Eigen::Vector3d(37288.97, 33374.29, 5783.64));
  EXPECT_NEAR(back.latitude_deg, 33.3, 1e-7);  // 6 mm of input rounding ~ 5e-8 degrees
  EXPECT_NEAR(back.longitude_deg, 44.4, 1e-7);
  EXPECT_NEAR(back.altitude_m, 6000.0, 0.01);
}

TEST(LocalFrame, OriginMapsToZero) {
  const GeodeticPoint o{45.35620, -118.57588, 40.0};
  const LocalFrame frame(o);
  EXPECT_LT(frame.to_enu(o).norm(), 1e-9);
  EXPECT_NEAR(frame.origin().latitude_deg, o.latitude_deg, 1e-15);
}

TEST(LocalFrame, SmallEastStepAtTheEquatorIsTheEllipsoidDegreeLength) {
  // 0.001 degree of longitude at the equator: 111.319491 m along the parallel
  // (a * pi / 180 / 1000); the chord is shorter by (pi/180000)^2/24 relative, and the
  // tangent plane leaves the sphere by d^2 / (2 a).
  const LocalFrame frame({0.0, 10.0, 0.0});
  const Eigen::Vector3d enu = frame.to_enu({0.0, 10.001, 0.0});
  EXPECT_NEAR(enu.x(), kA * kDeg / 1000.0, 1e-5);
  EXPECT_NEAR(enu.y(), 0.0, 1e-9);
  EXPECT_NEAR(enu.z(), -enu.x() * enu.x() / (2.0 * kA), 1e-6);
}

TEST(LocalFrame, EastStepScalesWithThePrimeVerticalAtLatitude) {
  for (double lat : {-60.0, 12.0, 45.3562, 70.0}) {
    const LocalFrame frame({lat, 7.8, 100.0});
    const Eigen::Vector3d enu = frame.to_enu({lat, 7.8001, 100.0});
    EXPECT_NEAR(enu.x(), metres_per_degree_east(lat, 100.0) * 1e-4, 1e-6) << lat;
  }
}

TEST(LocalFrame, GeodeticEnuGeodeticRoundTripIsSubMillimetre) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> offset(-0.03, 0.03), height(-50.0, 300.0);
  for (double lat0 : {-89.9, -60.0, -33.9, 0.0, 12.0, 45.3562, 51.0407, 70.0, 89.9}) {
    for (double lon0 : {-179.99, -118.57588, 0.0, 6.2503, 179.99}) {
      const LocalFrame frame({lat0, lon0, 40.0});
      for (int k = 0; k < 20; ++k) {
        GeodeticPoint p{std::clamp(lat0 + offset(rng), -90.0, 90.0), lon0 + offset(rng), height(rng)};
        if (p.longitude_deg > 180.0) p.longitude_deg -= 360.0;  // across the antimeridian
        if (p.longitude_deg < -180.0) p.longitude_deg += 360.0;
        const Eigen::Vector3d enu = frame.to_enu(p);
        const GeodeticPoint q = frame.to_geodetic(enu);
        const double dlon = std::remainder(q.longitude_deg - p.longitude_deg, 360.0);
        EXPECT_LT(std::abs(q.latitude_deg - p.latitude_deg) * 111e3, 1e-4) << lat0 << " " << lon0;
        EXPECT_LT(std::abs(dlon) * metres_per_degree_east(p.latitude_deg), 1e-4) << lat0 << " " << lon0;
        EXPECT_LT(std::abs(q.altitude_m - p.altitude_m), 1e-4);
        // and back into the frame
        EXPECT_LT((frame.to_enu(q) - enu).norm(), 1e-4);
      }
    }
  }
}

TEST(LocalFrame, TwoDimensionalPointLiesAtTheOriginAltitude) {
  const LocalFrame frame({51.04068, 6.25033, 280.0});
  const Eigen::Vector2d en(800.0, -600.0);  // 1 km from the origin
  const GeodeticPoint p = frame.to_geodetic(en);
  EXPECT_NEAR(p.altitude_m, 280.0, 1e-12);
  const Eigen::Vector3d enu = frame.to_enu(p);
  EXPECT_LT((enu.head<2>() - en).norm(), 1e-6);
  // The ellipsoid surface at the origin's height falls below the tangent plane by
  // about d^2 / (2 R): 1e6 / (2 * 6.37e6) m = 7.8 cm.
  EXPECT_NEAR(enu.z(), -1e6 / (2.0 * 6.371e6), 0.002);
}

TEST(LocalFrame, AcceptsEigenExpressions) {
  const LocalFrame frame({51.04068, 6.25033, 280.0});
  const Eigen::Vector3d a(10.0, 20.0, 0.0), b(1.0, 2.0, 0.0);
  const GeodeticPoint p = frame.to_geodetic(a + b);  // 3 rows: up included
  EXPECT_LT((frame.to_enu(p) - Eigen::Vector3d(11.0, 22.0, 0.0)).norm(), 1e-6);
  const Eigen::Vector2d c(5.0, 5.0);
  const GeodeticPoint q = frame.to_geodetic(c * 2.0);  // 2 rows: at the origin's altitude
  EXPECT_NEAR(q.altitude_m, 280.0, 1e-12);
}

TEST(LocalFrame, CopiesAreIndependentAndEqual) {
  const LocalFrame a({45.35620, -118.57588, 40.0});
  LocalFrame b({0.0, 0.0, 0.0});
  const LocalFrame c(a);
  b = a;
  const GeodeticPoint p{45.357, -118.574, 41.0};
  EXPECT_LT((b.to_enu(p) - a.to_enu(p)).norm(), 1e-12);
  EXPECT_LT((c.to_enu(p) - a.to_enu(p)).norm(), 1e-12);
  EXPECT_NEAR(b.origin().longitude_deg, -118.57588, 1e-15);
}

TEST(LocalFrame, RejectsAnInvalidOrigin) {
  EXPECT_THROW(LocalFrame({91.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalFrame({0.0, 181.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalFrame({std::nan(""), 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace umbra::geo
