#include "geo/local_frame.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <stdexcept>

namespace umbra::geo {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian cartesian;
  explicit Impl(const GeodeticPoint& o)
      : cartesian(o.latitude_deg, o.longitude_deg, o.altitude_m, GeographicLib::Geocentric::WGS84()) {}
};

namespace {
void check_origin(const GeodeticPoint& o) {
  if (!std::isfinite(o.latitude_deg) || !std::isfinite(o.longitude_deg) || !std::isfinite(o.altitude_m) ||
      std::abs(o.latitude_deg) > 90.0 || std::abs(o.longitude_deg) > 180.0)
    throw std::invalid_argument("LocalFrame: origin must be finite with |latitude| <= 90 and |longitude| <= 180");
}
}  // namespace

LocalFrame::LocalFrame(const GeodeticPoint& origin) : origin_(origin) {
  check_origin(origin);
  impl_ = std::make_unique<Impl>(origin);
}

LocalFrame::~LocalFrame() = default;

LocalFrame::LocalFrame(const LocalFrame& other) : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}

LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}

Eigen::Vector3d LocalFrame::to_enu(const GeodeticPoint& p) const {
  Eigen::Vector3d enu;
  impl_->cartesian.Forward(p.latitude_deg, p.longitude_deg, p.altitude_m, enu.x(), enu.y(), enu.z());
  return enu;
}

GeodeticPoint LocalFrame::to_geodetic(const Eigen::Vector3d& enu_m) const {
  GeodeticPoint p;
  impl_->cartesian.Reverse(enu_m.x(), enu_m.y(), enu_m.z(), p.latitude_deg, p.longitude_deg, p.altitude_m);
  return p;
}

// The point with these east/north coordinates that lies at the origin's altitude:
// the tangent plane (up = 0) rises above that surface by about d^2 / (2 R), so the
// up coordinate is corrected until the height matches (dh/dup = cos(d / R), which
// is 1 to 1e-8 within 1 km: two steps reach numerical precision, four are plenty).
GeodeticPoint LocalFrame::to_geodetic(const Eigen::Vector2d& en_m) const {
  Eigen::Vector3d enu(en_m.x(), en_m.y(), 0.0);
  GeodeticPoint p = to_geodetic(enu);
  for (int k = 0; k < 4; ++k) {
    enu.z() -= p.altitude_m - origin_.altitude_m;
    p = to_geodetic(enu);
  }
  p.altitude_m = origin_.altitude_m;
  return p;
}

}  // namespace umbra::geo
